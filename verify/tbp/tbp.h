// The stages of the tbp check, run in this order by check_tbp.cpp, and what
// each hands on to the next. Plain types only: CGAL stays in
// power_diagram.cpp (the regular triangulation) and input_geometry.cpp.
//  1. power_diagram.cpp  the weighted Voronoi diagram of the mesh's vertices
//  2. input_walks.cpp    the input as a complex; every input edge walked
//                        through the diagram (b crossings)
//  3. crossings.cpp      Voronoi edges against input triangles (c crossings),
//                        the volume of each Voronoi vertex, segments F n T
//  4. faces_*.cpp        the (k, j) pairs and P2, per Voronoi face dimension
//  5. compare.cpp        the mesh against the restricted Delaunay complex
#pragma once

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "verify/context.h"
#include "verify/power_predicates.h"
#include "verify/simplices.h"

namespace delpsc::tbp {

// ---- 1. The power diagram ------------------------------------------------

// The Voronoi edge dual to a finite Delaunay triangle.
struct VoronoiEdge {
  std::array<int, 3> key;  // the triangle's mesh vertices, sorted
  int c0, c1;              // cells at its ends: c0 finite; c1 infinite for a ray
  int apex0, apex1;        // mesh vertex of c0 (c1) opposite the triangle; -1 for a ray
};

struct PowerDiagram {
  int dimension = 0;
  std::vector<PowerSite> sites;             // per mesh vertex (weight = squared radius)
  std::vector<char> present;                // the vertex has a cell (is not hidden)
  std::vector<std::array<int, 4>> cells;    // Delaunay cells; -1 is the infinite vertex
  std::vector<std::array<double, 3>> ortho; // orthocenters (finite cells), certified rounding
  std::vector<VoronoiEdge> edges;           // in CGAL's finite-facet order
  std::vector<int> facet_edge;              // cell * 4 + i -> edge dual to the facet opposite vertex i
  std::vector<int> adj_off, adj;            // finite Delaunay neighbours of each vertex
  std::vector<int> star_off, star;          // finite cells of each vertex
  std::vector<int> located;                 // per PSC vertex: CGAL's nearest power vertex (a hint)

  bool finite(int cell) const { return cells[cell][3] >= 0 && cells[cell][0] >= 0 && cells[cell][1] >= 0 && cells[cell][2] >= 0; }
  int edge_of(int cell, int i) const { return facet_edge[static_cast<size_t>(cell) * 4 + i]; }
  int cell_count() const { return static_cast<int>(cells.size()); }
};

// The regular triangulation of the mesh's weighted points (CGAL, symbolic
// perturbation for co-orthospherical sites); queries located as hints.
PowerDiagram build_power_diagram(const StratifiedMesh& m, const std::vector<Point3>& queries);

// ---- 2. The input complex and the input-edge walks ---------------------

// Element of the PSC: (dimension, id).
using Elem = std::pair<int, int>;
std::string elem_name(const Elem& e);

// Closure incidences: does `low` lie on the boundary (closure) of `high`?
struct Closure {
  Closure(const Psc& p, const Incidences& i);
  bool contains(const Elem& high, const Elem& low) const;

  const Incidences& inc;
  std::vector<std::set<int>> volume_corners, volume_curves;
};

// Input triangles with global ids, the edges of patch triangles and curves
// (with the proper triangles using each), the proper triangles at each vertex.
struct InputComplex {
  std::vector<int> tri_offset;  // patch p's triangles start at tri_offset[p]
  std::vector<int> tri_patch;
  std::vector<std::array<int, 3>> tri_verts;
  std::vector<char> tri_proper;  // not collinear (the AABB tree leaves the others out too)
  KeyGroups<2> edges;
  std::vector<std::vector<int>> edge_tris;
  std::vector<std::vector<int>> vertex_tris;

  int triangle_count() const { return static_cast<int>(tri_patch.size()); }
  int edge_count() const { return static_cast<int>(edges.keys.size()); }
  int find_edge(int a, int b) const;
  // Does input triangle t lie on the boundary of volume v (one side only)?
  bool on_boundary_of(const Psc& psc, int t, int v) const {
    const auto& sides = psc.patches[tri_patch[t]].volumes;
    return (sides[0] == v) != (sides[1] == v);
  }
};
InputComplex build_input_complex(const Psc& psc);

// Each input edge walked from its lower to its higher vertex: the mesh
// vertices whose cells it visits are cells[off[e] .. off[e+1]); crossing k
// (between visits k and k+1) is b-node bnode_first[e] + k. Node ids: input
// vertex v is v; b-nodes follow, then c-nodes, then Voronoi vertices.
struct Walks {
  std::vector<int> vcell;  // per input vertex used by an edge: the mesh vertex whose cell holds it; -1 unused
  std::vector<int> corner_cells;  // the mesh vertex whose cell holds each corner
  std::vector<int> off, cells;
  std::vector<int> bnode_first;
  long ties = 0, perturbed = 0;  // residual ties; decisions the perturbation took
  int stalls = 0;
  int cnode_base() const { return bnode_first.back(); }
  int last(int e) const { return off[e + 1] - off[e] - 1; }
};
Walks walk_input_edges(const Psc& psc, const PowerDiagram& d, const InputComplex& in);
// The mesh vertex whose cell holds x (perturbed), walking from `start`.
int locate(const PowerDiagram& d, const Point3& x, int start, PredicateStats* stats);

// ---- 3. Crossings ---------------------------------------------------------

// Every Voronoi edge's crossings of input triangles (each a point inside one
// triangle of the moved input), ordered exactly from c0 to c1, stored flat:
// edge f's crossings are h = 0 .. count(f) - 1, crossing (f, h) is c-node
// cnode(f, h).
struct Crossings {
  std::vector<int> hit_off{0};   // per Voronoi edge f: its crossings start at hit_off[f]
  std::vector<int> hit_tri;      // the global input triangle of each crossing
  int cnode_base = 0;            // c-node of the first crossing
  int next_cnode = 0;            // first id after the c-nodes: Voronoi vertex c is next_cnode + c
  int boundary_crossings = 0;    // residual zeros the perturbation left (none for proper triangles)
  long perturbed = 0;            // decisions the perturbation took
  std::vector<int> cell_volume;  // per Delaunay cell: the volume of its Voronoi vertex, -1 outside
  int label_conflicts = 0;
  int unlabelled = 0;            // finite cells no walk from the rays reached
  int count(int f) const { return hit_off[f + 1] - hit_off[f]; }
  int tri(int f, int h) const { return hit_tri[hit_off[f] + h]; }
  int cnode(int f, int h) const { return cnode_base + hit_off[f] + h; }
  int vnode(int cell) const { return next_cnode + cell; }
};
Crossings cross_voronoi_edges(const VerifyContext& ctx, const PowerDiagram& d, const InputComplex& in, int cnode_base);
void label_voronoi_vertices(const VerifyContext& ctx, const PowerDiagram& d, const InputComplex& in, Crossings& x);

// A piece F n T of the Voronoi facet dual to (p, q) on input triangle t,
// between two b- or c-nodes; ok when exactly two ends pair up.
struct Seg {
  int p, q, t;
  int n0 = -1, n1 = -1;
  bool ok = false;
};
// Sorted by (p, q, t).
std::vector<Seg> facet_triangle_segments(const PowerDiagram& d, const InputComplex& in, const Walks& w,
                                         const Crossings& x);

// ---- 4. Faces by (k, j) ---------------------------------------------------

// Findings and counts shared by the judging stages.
struct Judge {
  CheckResult& r;
  const VerifyContext& ctx;
  const Closure& closure;
  std::map<std::string, int> violations;  // "violations_k1_j2" -> count ("_p2" for P2)
  int undecided_22 = 0, undecided_23 = 0, undecided_32 = 0, undecided_33 = 0;
  void violation(int k, int j, const std::string& kind, const std::string& element, std::vector<int> simplex,
                 const std::string& message);
  // P2 for a face of dimension k that meets the elements `met`: a unique
  // lowest element, incident to all the others. `face` names it in messages.
  void p2(int k, std::vector<Elem> met, std::vector<int> simplex, const std::string& face);
};

// What the restricted Delaunay complex Del S|D holds, and what each face met.
struct Restricted {
  std::vector<std::set<std::array<int, 2>>> curve_edges;
  std::vector<std::set<std::array<int, 3>>> patch_triangles;
  std::vector<std::pair<std::array<int, 4>, int>> tets;  // (sorted tet, volume), sorted
  std::map<std::array<int, 2>, std::vector<int>> facet_curves;    // Delaunay edge -> curves its facet crosses
  std::map<int, std::set<int>> cell_curves;                       // mesh vertex -> curves its cell meets
};

// (1,2), (1,3) and P2 of every Voronoi edge; restricted triangles and tets.
void judge_voronoi_edges(Judge& j, const PowerDiagram& d, const InputComplex& in, const Crossings& x, Restricted& rs);
// (3,1) and (2,1) along every curve; restricted edges.
void judge_curves(Judge& j, const InputComplex& in, const Walks& w, Restricted& rs);
// (2,2), (2,3), P2 of every Voronoi facet; (3,2), (3,3), P2 of every cell.
struct FaceCounts {
  long facets = 0;
};
FaceCounts judge_facets_and_cells(Judge& j, const PowerDiagram& d, const InputComplex& in, const Walks& w,
                                  const Crossings& x, const std::vector<Seg>& segs, const Restricted& rs);

// ---- 5. The mesh against Del S|D -----------------------------------------

// Findings for every mesh simplex not restricted and every restricted one
// missing; returns their number.
int compare_with_mesh(Judge& j, const Restricted& rs);

}  // namespace delpsc::tbp
