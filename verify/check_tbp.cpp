// Check `tbp`: the topological ball property (P1, P2 of the seed's section 6)
// of the weighted Voronoi diagram of the mesh's own vertices against the
// piecewise-linear input, and "the mesh is the restricted Delaunay complex of
// its vertices". The diagram is CGAL's Regular_triangulation_3 (Epick
// predicates, robust orthocenters).
//
// The intersections are built as complexes from three kinds of crossing:
//  b: an input edge crosses a Voronoi facet. Every input edge (of a patch
//     triangle or a curve) is walked through the power diagram with exact
//     signs (power_predicates.cpp), so its cells and crossings are exact;
//  c: a Voronoi edge crosses an input triangle, decided exactly on the sites
//     (power_predicates.cpp) for the triangles the rounded edge (between
//     CGAL's rounded orthocenters) meets in the AABB tree and their neighbours;
//  and the volume of each Voronoi vertex, walked in from the rays' far ends
//  (outside every volume) through the exact crossings of Voronoi edges.
// A Voronoi facet F meets an input triangle T in a segment whose two ends are
// b or c crossings (F n T is convex); a piece whose ends do not come in a
// pair (a degenerate position: a crossing on an input edge, counted in
// boundary_crossings and walk_ties) leaves what it touches undecided.
//
// Decided, per Voronoi face of dimension k and element of dimension j:
//  (1,2) a Voronoi edge meets a patch at most once;
//  (1,3) a Voronoi edge meets a volume in at most one segment;
//  (2,1) a Voronoi facet meets a curve at most once;
//  (2,2) a Voronoi facet meets a patch in one arc: the F n T segments form a
//        connected graph without a cycle;
//  (2,3) a Voronoi facet meets a volume in a disk: the boundary of F n V
//        (pieces of F's edges inside V, and F n bd V) is one loop;
//  (3,1) a Voronoi cell meets a curve in one arc (a closed curve inside one
//        cell is a loop);
//  (3,2) a Voronoi cell meets a patch in a disk: the 2-complex Vp n sigma
//        (cells: input vertices in Vp, b and c crossings; input-edge pieces
//        and F n T segments; T n Vp) is connected, has Euler characteristic
//        1 and one boundary loop;
//  (3,3) a Voronoi cell meets a volume in a 3-ball: the surface
//        S = (Vp n bd V) u (bd Vp n V) is connected with Euler characteristic
//        2 (a 2-sphere, which bounds a ball in R^3); chi(S) = chi(Vp n bd V)
//        + chi(bd Vp n V) - chi(bd Vp n bd V), the middle term by
//        inclusion-exclusion over Vp's facets (each a disk by (2,3)), edges
//        and vertices inside V;
//  P2    every face meets a unique lowest-dimensional element and otherwise
//        only elements having it on their boundary.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Robust_weighted_circumcenter_filtered_traits_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "verify/context.h"
#include "verify/power_predicates.h"
#include "verify/simplices.h"

namespace delpsc {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Gt = CGAL::Robust_weighted_circumcenter_filtered_traits_3<K>;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, Gt, CGAL::Regular_triangulation_vertex_base_3<Gt>>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<int, Gt, CGAL::Regular_triangulation_cell_base_3<Gt>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Rt = CGAL::Regular_triangulation_3<Gt, Tds>;
using WP = Rt::Weighted_point;
using BP = Rt::Bare_point;
using VH = Rt::Vertex_handle;
using CH = Rt::Cell_handle;


// Element of the PSC: (dimension, id).
using Elem = std::pair<int, int>;

std::string elem_name(const Elem& e) { return element_name(static_cast<Stratum>(e.first), e.second); }

// Closure incidences: does `low` lie on the boundary (closure) of `high`?
struct Closure {
  const Psc& psc;
  const Incidences& inc;
  std::vector<std::set<int>> volume_corners, volume_curves;
  Closure(const Psc& p, const Incidences& i) : psc(p), inc(i) {
    volume_corners.resize(p.volumes.size());
    volume_curves.resize(p.volumes.size());
    for (size_t v = 0; v < p.volumes.size(); ++v)
      for (int pa : i.volume_patches[v]) {
        volume_corners[v].insert(i.patch_corners[pa].begin(), i.patch_corners[pa].end());
        volume_curves[v].insert(i.patch_touching_curves[pa].begin(), i.patch_touching_curves[pa].end());
      }
  }
  static bool has(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }
  bool contains(const Elem& high, const Elem& low) const {
    if (high == low) return true;
    if (low.first >= high.first) return false;
    if (low.first == 0) {
      if (high.first == 1) return inc.curve_corners[high.second][0] == low.second || inc.curve_corners[high.second][1] == low.second;
      if (high.first == 2) return has(inc.patch_corners[high.second], low.second);
      return volume_corners[high.second].count(low.second) > 0;
    }
    if (low.first == 1) {
      if (high.first == 2) return has(inc.patch_touching_curves[high.second], low.second);
      return volume_curves[high.second].count(low.second) > 0;
    }
    return has(inc.volume_patches[high.second], low.second);
  }
};

struct Tally {
  std::map<std::string, int> by_kj;  // "k1_j2" -> violations
  void add(int k, int j) { by_kj["violations_k" + std::to_string(k) + "_j" + std::to_string(j)]++; }
};

// Union-find over local ids gathered from arbitrary node ids.
struct NodeGraph {
  std::vector<int> nodes;
  std::vector<std::array<int, 2>> arcs;
  // Components among the nodes that arcs use.
  int components() {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    auto idx = [&](int n) { return static_cast<int>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin()); };
    UnionFind uf(static_cast<int>(nodes.size()));
    for (const auto& a : arcs) uf.unite(idx(a[0]), idx(a[1]));
    return uf.components(static_cast<int>(nodes.size()));
  }
  void add(int a, int b) {
    nodes.push_back(a);
    nodes.push_back(b);
    arcs.push_back({a, b});
  }
};

}  // namespace

CheckResult check_tbp(const VerifyContext& ctx) { return run_tbp(ctx, nullptr); }

CheckResult run_tbp(const VerifyContext& ctx, RestrictedSets* out) {
  CheckResult r;
  const auto& m = ctx.mesh;
  const auto& psc = ctx.psc;
  const auto& g = ctx.geometry;
  if (!m.has_weights) {
    r.status = CheckStatus::NotApplicable;
    r.notes.push_back("not applicable: the mesh carries no weights (a Medit file), so its weighted Voronoi diagram "
                      "cannot be rebuilt");
    return r;
  }
  const Closure closure(psc, ctx.inc);
  const int nvol = static_cast<int>(psc.volumes.size());
  Tally tally;

  // The weighted Delaunay triangulation of every mesh point.
  Rt rt;
  {
    std::vector<std::pair<WP, int>> pts;
    for (size_t i = 0; i < m.points.size(); ++i) {
      const double w = m.weights[i];
      pts.push_back({WP(BP(m.points[i][0], m.points[i][1], m.points[i][2]), w * w), static_cast<int>(i)});
    }
    rt.insert(pts.begin(), pts.end());
  }
  if (rt.dimension() < 3) {
    add_finding(r, ctx, "degenerate-vertex-set", "mesh", {},
                "the mesh's points span dimension " + std::to_string(rt.dimension()) + ": no Voronoi diagram to judge");
    return r;
  }
  std::vector<VH> vh(m.points.size());
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) vh[v->info()] = v;
  {
    std::vector<char> used(m.points.size(), 0);
    for (const auto& e : m.edges) for (int v : e.v) used[v] = 1;
    for (const auto& t : m.triangles) for (int v : t.v) used[v] = 1;
    for (const auto& t : m.tets) for (int v : t.v) used[v] = 1;
    for (size_t v = 0; v < used.size(); ++v)
      if (used[v] && vh[v] == VH())
        add_finding(r, ctx, "hidden-vertex", "mesh", {static_cast<int>(v)},
                    "vertex " + std::to_string(v) + " has an empty Voronoi cell (hidden by the weights of others)");
  }

  // Cells (Voronoi vertices): an index each, the orthocenter and its volume.
  int ncells = 0;
  for (auto c = rt.all_cells_begin(); c != rt.all_cells_end(); ++c) c->info() = ncells++;
  std::vector<Point3> ortho(ncells, Point3{0, 0, 0});
  std::vector<CH> cell_of(ncells);
  for (auto c = rt.all_cells_begin(); c != rt.all_cells_end(); ++c) cell_of[c->info()] = c;
  std::map<std::array<int, 4>, int> restricted_tets;  // sorted tet -> volume
  auto site = [](VH v) {
    const auto& p = v->point();
    return PowerSite{p.point().x(), p.point().y(), p.point().z(), p.weight()};
  };
  // Orthocenters certified to within rounding (CGAL's rt.dual(c) may be far
  // off on a sliver): the rounded Voronoi edges propose the exact tests.
  for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c) {
    const auto o = power_orthocenter(site(c->vertex(0)), site(c->vertex(1)), site(c->vertex(2)), site(c->vertex(3)));
    ortho[c->info()] = {o[0], o[1], o[2]};
  }

  // The input as a complex: triangles (global ids), edges (with the
  // triangles using them; curve edges too), vertices.
  std::vector<int> tri_offset(psc.patches.size() + 1, 0);
  for (size_t p = 0; p < psc.patches.size(); ++p)
    tri_offset[p + 1] = tri_offset[p] + static_cast<int>(psc.patches[p].triangles.size());
  const int ntris = tri_offset.back();
  std::vector<int> tri_patch(ntris);
  std::vector<std::array<int, 3>> tri_verts(ntris);
  std::vector<char> tri_proper(ntris, 0);
  std::vector<std::pair<std::array<int, 2>, int>> edge_items;
  for (size_t p = 0; p < psc.patches.size(); ++p)
    for (size_t i = 0; i < psc.patches[p].triangles.size(); ++i) {
      const int t = tri_offset[p] + static_cast<int>(i);
      const auto& tv = psc.patches[p].triangles[i];
      tri_patch[t] = static_cast<int>(p);
      tri_verts[t] = tv;
      auto P = [&](int k) { const auto& x = psc.vertices[tv[k]]; return K::Point_3(x[0], x[1], x[2]); };
      tri_proper[t] = !CGAL::collinear(P(0), P(1), P(2));
      if (!tri_proper[t]) continue;  // the AABB tree leaves it out too
      for (int k = 0; k < 3; ++k) edge_items.push_back({edge_key(tv[k], tv[(k + 1) % 3]), t});
    }
  for (const Curve& curve : psc.curves) {
    const int n = static_cast<int>(curve.vertices.size());
    for (int s = 0; s < curve.edge_count(); ++s)
      edge_items.push_back({edge_key(curve.vertices[s], curve.vertices[(s + 1) % n]), -1});
  }
  const KeyGroups<2> edges = group_keys(std::move(edge_items));
  const int nedges = static_cast<int>(edges.keys.size());
  std::vector<std::vector<int>> edge_tris(nedges);
  for (int e = 0; e < nedges; ++e)
    for (int t : edges.owners[e])
      if (t >= 0) edge_tris[e].push_back(t);
  auto find_edge = [&](int a, int b) {
    const auto k = edge_key(a, b);
    return static_cast<int>(std::lower_bound(edges.keys.begin(), edges.keys.end(), k) - edges.keys.begin());
  };
  const int npv = static_cast<int>(psc.vertices.size());

  // The cell of every input vertex used by an edge (exact power comparisons).
  std::vector<VH> vcell(npv);
  {
    CH hint;
    for (int e = 0; e < nedges; ++e)
      for (int v : edges.keys[e])
        if (vcell[v] == VH()) {
          const Point3& x = psc.vertices[v];
          vcell[v] = rt.nearest_power_vertex(BP(x[0], x[1], x[2]), hint);
          hint = vcell[v]->cell();
        }
  }

  // b crossings: walk every input edge from its lower to its higher vertex.
  // walk_cells[walk_off[e] .. walk_off[e+1]) are the mesh vertices whose
  // cells it visits; crossing k (between cells k and k+1) is b-node
  // bnode_first[e] + k.
  std::vector<int> walk_off(nedges + 1, 0), walk_cells;
  int walk_ties = 0, walk_stalls = 0;
  {
    std::vector<VH> adj;
    std::vector<PowerSite> sites;
    for (int e = 0; e < nedges; ++e) {
      const Point3& a = psc.vertices[edges.keys[e][0]];
      const Point3& b = psc.vertices[edges.keys[e][1]];
      VH cur = vcell[edges.keys[e][0]];
      walk_cells.push_back(cur->info());
      for (int guard = 0;; ++guard) {
        if (guard > 100000) {
          ++walk_stalls;
          break;
        }
        adj.clear();
        rt.finite_adjacent_vertices(cur, std::back_inserter(adj));
        sites.clear();
        for (VH u : adj) sites.push_back(site(u));
        const int next = power_walk_step(site(cur), sites, a, b, &walk_ties);
        if (next < 0) break;
        cur = adj[next];
        walk_cells.push_back(cur->info());
      }
      walk_off[e + 1] = static_cast<int>(walk_cells.size());
    }
  }
  // Node ids: input vertex v is v; b-nodes follow, then c-nodes, then Voronoi vertices.
  std::vector<int> bnode_first(nedges + 1, npv);
  for (int e = 0; e < nedges; ++e) bnode_first[e + 1] = bnode_first[e] + (walk_off[e + 1] - walk_off[e] - 1);
  const int cnode_base = bnode_first[nedges];

  // c crossings: Voronoi edges (one per finite Delaunay triangle) against
  // the input triangles; (1,2), (1,3) and P2 of the edge, restricted triangles.
  struct VFacet {
    std::array<int, 3> key;
    int c0, c1;  // cell indices at its ends (c0 finite; c1 the infinite cell for a ray)
    std::vector<std::pair<int, double>> hits;  // (global triangle, t: position along the edge from c0 to c1), by t
    int cnode_first;
    double merge;  // crossings of one patch closer than this in t are one (through a shared edge or vertex)
  };
  std::vector<VFacet> vfacets;
  std::vector<std::vector<int>> vertex_tris(npv);  // proper input triangles at each input vertex
  for (int t = 0; t < ntris; ++t)
    if (tri_proper[t])
      for (int v : tri_verts[t]) vertex_tris[v].push_back(t);
  int boundary_crossings = 0;
  std::vector<int> facet_of(static_cast<size_t>(ncells) * 4, -1);  // (cell, i) -> vfacet
  std::vector<std::set<std::array<int, 3>>> restricted_tris(psc.patches.size());
  std::vector<std::vector<std::pair<int, int>>> facet_patch_hits;  // per Voronoi edge: (patch, crossings)
  int next_cnode = cnode_base;
  const Box3 box = bounding_box(psc.vertices);
  const Point3 domain_mid{0.5 * (box.min[0] + box.max[0]), 0.5 * (box.min[1] + box.max[1]), 0.5 * (box.min[2] + box.max[2])};
  for (auto f = rt.finite_facets_begin(); f != rt.finite_facets_end(); ++f) {
    CH c = f->first;
    int i = f->second;
    if (rt.is_infinite(c)) {
      const CH nb = c->neighbor(i);
      i = nb->index(c);
      c = nb;
    }
    const CH nb = c->neighbor(i);
    VFacet vf;
    for (int j = 0, k = 0; j < 4; ++j)
      if (j != i) vf.key[k++] = c->vertex(j)->info();
    vf.key = sorted_key(vf.key);
    vf.c0 = c->info();
    vf.c1 = nb->info();
    PowerSite sp[3];
    for (int j = 0, k = 0; j < 4; ++j)
      if (j != i) sp[k++] = site(c->vertex(j));
    const PowerSite s0 = site(c->vertex(i));
    PowerSite s1v{};
    const PowerSite* s1 = nullptr;
    if (!rt.is_infinite(nb)) {
      s1v = site(nb->vertex(nb->index(c)));
      s1 = &s1v;
    }
    // The rounded edge proposes triangles; the exact test decides, on them and
    // on every triangle sharing a vertex with them (where rounding may have
    // moved the crossing to a neighbour). The edge lies on the line of equal
    // power to its three sites, along the facet's normal n (oriented away
    // from the apex s0): {C + t n : t0 <= t <= t1}, with C the line's point
    // nearest the domain's centre. Near-flat cells have their orthocenters
    // (the ends t0, t1) astronomically far away, where a rounded segment
    // between them, or a ray from there, misses the domain entirely: the
    // proposal is the line's piece within a diagonal of the centre.
    const auto C = voronoi_line_point(sp[0], sp[1], sp[2], domain_mid);
    Point3 dir;
    {
      const K::Vector_3 e1(sp[1].x - sp[0].x, sp[1].y - sp[0].y, sp[1].z - sp[0].z);
      const K::Vector_3 e2(sp[2].x - sp[0].x, sp[2].y - sp[0].y, sp[2].z - sp[0].z);
      K::Vector_3 n = CGAL::cross_product(e1, e2);
      if (n * K::Vector_3(s0.x - sp[0].x, s0.y - sp[0].y, s0.z - sp[0].z) > 0) n = -n;
      const double len = std::sqrt(n.squared_length());
      dir = {n.x() / len, n.y() / len, n.z() / len};
    }
    auto along = [&](const std::array<double, 3>& x) {
      return (x[0] - C[0]) * dir[0] + (x[1] - C[1]) * dir[1] + (x[2] - C[2]) * dir[2];
    };
    // Rounding may move the ends past each other on a very short edge: the
    // proposal is widened a little; the exact test only confirms.
    const double reach = g.diagonal(), slack = 1e-9 * reach;
    double t0 = along(ortho[vf.c0]);
    double t1 = rt.is_infinite(nb) ? std::numeric_limits<double>::infinity() : along(ortho[vf.c1]);
    if (t0 > t1) std::swap(t0, t1);  // a segment only: a ray's t1 is infinite
    t0 = std::max(t0 - slack, -reach);
    t1 = std::min(t1 + slack, reach);
    std::vector<TriangleHit> th;
    if (t0 <= t1) {
      auto at = [&](double t) { return Point3{C[0] + t * dir[0], C[1] + t * dir[1], C[2] + t * dir[2]}; };
      th = g.segment_triangle_hits(at(t0), at(t1));
    }
    // The rounded hits are tested first; where one is not confirmed as a hit
    // inside its triangle, every triangle sharing a vertex with it is tested.
    std::vector<int> cand;
    for (const auto& h : th) cand.push_back(tri_offset[h.patch] + h.triangle);
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    std::vector<int> more;
    std::vector<std::pair<int, EdgeTriangleCrossing>> tested;
    auto test = [&](int t) {
      const auto& tv = tri_verts[t];
      tested.push_back({t, voronoi_edge_meets_triangle(sp[0], sp[1], sp[2], s0, s1, psc.vertices[tv[0]],
                                                       psc.vertices[tv[1]], psc.vertices[tv[2]])});
      return tested.back().second.kind;
    };
    for (int t : cand)
      if (test(t) != EdgeTriangleCrossing::Hit)
        for (int v : tri_verts[t]) more.insert(more.end(), vertex_tris[v].begin(), vertex_tris[v].end());
    std::sort(more.begin(), more.end());
    more.erase(std::unique(more.begin(), more.end()), more.end());
    for (int t : more)
      if (!std::binary_search(cand.begin(), cand.end(), t)) test(t);
    th.clear();
    for (const auto& [t, x] : tested) {
      if (x.kind == EdgeTriangleCrossing::Miss) continue;
      if (x.kind == EdgeTriangleCrossing::Boundary) ++boundary_crossings;
      th.push_back({tri_patch[t], t - tri_offset[tri_patch[t]], along(x.x)});
    }
    std::sort(th.begin(), th.end(), [](const TriangleHit& a, const TriangleHit& b) {
      return a.t != b.t ? a.t < b.t : (a.patch != b.patch ? a.patch < b.patch : a.triangle < b.triangle);
    });
    vf.cnode_first = next_cnode;
    for (const auto& h : th) vf.hits.push_back({tri_offset[h.patch] + h.triangle, h.t});
    next_cnode += static_cast<int>(vf.hits.size());
    const int id = static_cast<int>(vfacets.size());
    facet_of[static_cast<size_t>(c->info()) * 4 + i] = id;
    facet_of[static_cast<size_t>(nb->info()) * 4 + nb->index(c)] = id;

    vf.merge = 1e-12 * g.diagonal();
    vfacets.push_back(std::move(vf));
  }

  // The volume of each Voronoi vertex, exactly: every volume is bounded, so a
  // ray's far end is outside all of them; walking a Voronoi edge, the volume
  // changes at each (exact) crossing of a patch from one of its sides to the
  // other. Rays label the cells they start from, and a breadth-first walk
  // over the Voronoi edges labels the rest. A cell reached with two labels
  // (a degenerate crossing) keeps the first, and the edge's pieces are then
  // undecided (its ends disagree with its crossings).
  std::vector<int> cell_volume(ncells, -1);
  int label_conflicts = 0;
  if (nvol > 0) {
    // The crossings of a Voronoi edge in order from c0, one per patch where several triangles meet.
    auto crossings = [&](const VFacet& vf) {
      std::vector<std::pair<double, int>> x;  // (t, patch)
      for (const auto& [t, tt] : vf.hits) x.push_back({tt, tri_patch[t]});
      std::sort(x.begin(), x.end());
      std::vector<std::pair<double, int>> out;
      for (const auto& h : x) {
        bool dup = false;
        for (auto it = out.rbegin(); it != out.rend() && h.first - it->first <= vf.merge; ++it) dup = dup || it->second == h.second;
        if (!dup) out.push_back(h);
      }
      return out;
    };
    auto across = [&](int label, int patch) {
      const auto& sides = psc.patches[patch].volumes;
      return label == sides[0] ? sides[1] : label == sides[1] ? sides[0] : label;
    };
    std::vector<char> known(ncells, 0);
    std::vector<int> queue;
    auto assign = [&](int cell, int label) {
      if (known[cell]) {
        label_conflicts += cell_volume[cell] != label;
        return;
      }
      known[cell] = 1;
      cell_volume[cell] = label;
      queue.push_back(cell);
    };
    for (const auto& vf : vfacets)
      if (rt.is_infinite(cell_of[vf.c1])) {
        const auto x = crossings(vf);
        int label = -1;
        for (auto it = x.rbegin(); it != x.rend(); ++it) label = across(label, it->second);
        assign(vf.c0, label);
      }
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const int cell = queue[qi];
      for (int i = 0; i < 4; ++i) {
        const int f = facet_of[static_cast<size_t>(cell) * 4 + i];
        if (f < 0) continue;
        const VFacet& vf = vfacets[f];
        const int other = vf.c0 == cell ? vf.c1 : vf.c0;
        if (rt.is_infinite(cell_of[other])) continue;
        const auto x = crossings(vf);
        int label = cell_volume[cell];
        if (vf.c0 == cell)
          for (const auto& h : x) label = across(label, h.second);
        else
          for (auto it = x.rbegin(); it != x.rend(); ++it) label = across(label, it->second);
        assign(other, label);
      }
    }
    // Cells no walk reached (none when the diagram is connected): ray parity.
    for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c)
      if (!known[c->info()]) cell_volume[c->info()] = g.volume_containing(ortho[c->info()]);
  }
  for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c) {
    const int vol = cell_volume[c->info()];
    if (vol >= 0)
      restricted_tets[sorted_key(std::array<int, 4>{c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(),
                                                     c->vertex(3)->info()})] = vol;
  }

  facet_patch_hits.resize(vfacets.size());
  for (size_t fi = 0; fi < vfacets.size(); ++fi) {
    const VFacet& vf = vfacets[fi];
    // Without crossings an edge lies in one volume or none: nothing to judge.
    if (vf.hits.empty()) continue;
    // Crossings per patch, merged where the edge passes through a shared triangle edge or vertex.
    std::map<int, std::vector<double>> per_patch_t;
    for (const auto& [t, tt] : vf.hits) per_patch_t[tri_patch[t]].push_back(tt);
    const double merge = vf.merge;
    std::map<int, std::vector<double>> merged;
    for (auto& [p, ts] : per_patch_t) {
      std::sort(ts.begin(), ts.end());
      for (double t : ts)
        if (merged[p].empty() || t - merged[p].back() > merge) merged[p].push_back(t);
    }
    const auto& key = vf.key;
    std::vector<Elem> met;
    for (const auto& [p, ts] : merged) {
      restricted_tris[p].insert(key);
      met.push_back({2, p});
      facet_patch_hits[fi].push_back({p, static_cast<int>(ts.size())});
      if (ts.size() > 1) {
        tally.add(1, 2);
        add_finding(r, ctx, "edge-meets-patch-more-than-once", patch_name(p), {key.begin(), key.end()},
                    "the Voronoi edge dual to triangle " + simplex_text(key) + " meets " + patch_name(p) + " " +
                        std::to_string(ts.size()) + " times");
      }
    }
    // (1,3): pieces of the edge inside each volume, from its ends and its boundary crossings.
    const int end_a = cell_volume[vf.c0], end_b = cell_volume[vf.c1];
    for (int v = 0; v < nvol; ++v) {
      std::vector<double> ts;
      for (const auto& [p, pts] : merged) {
        const auto& sides = psc.patches[p].volumes;
        if ((sides[0] == v) != (sides[1] == v)) ts.insert(ts.end(), pts.begin(), pts.end());
      }
      std::sort(ts.begin(), ts.end());
      ts.erase(std::unique(ts.begin(), ts.end(), [&](double a, double b) { return std::abs(a - b) <= merge; }), ts.end());
      const int ends = (end_a == v) + (end_b == v);
      const int pieces = (ends + static_cast<int>(ts.size()) + 1) / 2;
      if (pieces > 0) met.push_back({3, v});
      if (pieces > 1) {
        tally.add(1, 3);
        add_finding(r, ctx, "edge-meets-volume-in-several-pieces", volume_name(v), {key.begin(), key.end()},
                    "the Voronoi edge dual to triangle " + simplex_text(key) + " meets " + volume_name(v) + " in " +
                        std::to_string(pieces) + " pieces");
      }
    }
    // P2 for the edge: at most one patch, and volumes only next to it.
    std::sort(met.begin(), met.end());
    if (!met.empty()) {
      const int low = met.front().first;
      bool ok = met.size() < 2 || met[1].first > low;
      for (size_t a = 1; a < met.size() && ok; ++a) ok = closure.contains(met[a], met.front());
      if (!ok) {
        tally.add(1, -1);
        std::string names;
        for (const auto& e : met) names += (names.empty() ? "" : ", ") + elem_name(e);
        add_finding(r, ctx, "face-meets-non-incident-elements", elem_name(met.front()), {key.begin(), key.end()},
                    "the Voronoi edge dual to triangle " + simplex_text(key) + " meets " + names +
                        ": no unique lowest element incident to the others (P2)");
      }
    }
  }
  const long edges_checked = static_cast<long>(vfacets.size());
  auto vnode = [&](int cell) { return next_cnode + cell; };

  // Segments F n T: (Delaunay edge, triangle) with the crossings at its ends.
  struct Seg {
    int p, q, t;
    int n0 = -1, n1 = -1;
    bool ok = false;
  };
  std::vector<Seg> segs;
  {
    std::vector<std::pair<std::array<int, 3>, int>> items;  // ((p, q, T), node)
    for (int e = 0; e < nedges; ++e)
      for (int k = walk_off[e]; k + 1 < walk_off[e + 1]; ++k) {
        const auto pq = edge_key(walk_cells[k], walk_cells[k + 1]);
        const int node = bnode_first[e] + (k - walk_off[e]);
        for (int t : edge_tris[e]) items.push_back({{pq[0], pq[1], t}, node});
      }
    for (const auto& vf : vfacets)
      for (size_t h = 0; h < vf.hits.size(); ++h) {
        const int node = vf.cnode_first + static_cast<int>(h);
        const int t = vf.hits[h].first;
        const auto& k = vf.key;
        items.push_back({{k[0], k[1], t}, node});
        items.push_back({{k[0], k[2], t}, node});
        items.push_back({{k[1], k[2], t}, node});
      }
    const auto groups = group_keys(std::move(items));
    for (size_t i = 0; i < groups.keys.size(); ++i) {
      Seg s{groups.keys[i][0], groups.keys[i][1], groups.keys[i][2]};
      s.ok = groups.owners[i].size() == 2;
      s.n0 = groups.owners[i][0];
      s.n1 = groups.owners[i].size() > 1 ? groups.owners[i][1] : -1;
      segs.push_back(s);
    }
  }
  auto segs_of_edge = [&](int p, int q) {
    const auto k = edge_key(p, q);
    auto lo = std::lower_bound(segs.begin(), segs.end(), k, [](const Seg& s, const std::array<int, 2>& x) {
      return s.p != x[0] ? s.p < x[0] : s.q < x[1];
    });
    auto hi = lo;
    while (hi != segs.end() && hi->p == k[0] && hi->q == k[1]) ++hi;
    return std::make_pair(lo, hi);
  };

  // What each Voronoi cell meets: triangles, edge pieces (edge, position in
  // its walk), c-nodes (triangle, node), segments.
  const int npts = static_cast<int>(m.points.size());
  std::vector<std::vector<int>> cell_tris(npts), cell_segs(npts);
  std::vector<std::vector<std::pair<int, int>>> cell_edges(npts), cell_cnodes(npts);
  for (int e = 0; e < nedges; ++e)
    for (int k = walk_off[e]; k < walk_off[e + 1]; ++k) {
      const int p = walk_cells[k];
      cell_edges[p].push_back({e, k - walk_off[e]});
      for (int t : edge_tris[e]) cell_tris[p].push_back(t);
    }
  for (const auto& vf : vfacets)
    for (size_t h = 0; h < vf.hits.size(); ++h)
      for (int p : vf.key) {
        cell_tris[p].push_back(vf.hits[h].first);
        cell_cnodes[p].push_back({vf.hits[h].first, vf.cnode_first + static_cast<int>(h)});
      }
  for (size_t s = 0; s < segs.size(); ++s) {
    cell_segs[segs[s].p].push_back(static_cast<int>(s));
    cell_segs[segs[s].q].push_back(static_cast<int>(s));
  }
  for (auto& v : cell_tris) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  // Vp n (a set of input triangles) as a 2-complex.
  struct Piece {
    std::vector<int> tris;  // sorted
    int nv = 0, ne = 0, nb = 0, nc = 0, nseg = 0, components = 0, loops = 0;
    bool ok = true;
    std::vector<std::array<int, 2>> unions;  // local triangle pairs joined through an edge or vertex
    int chi() const { return nv + nb + nc - ne - nseg + static_cast<int>(tris.size()); }
  };
  auto piece = [&](int p, const auto& in_group) {
    Piece pc;
    for (int t : cell_tris[p])
      if (in_group(t)) pc.tris.push_back(t);
    if (pc.tris.empty()) return pc;
    auto local = [&](int t) { return static_cast<int>(std::lower_bound(pc.tris.begin(), pc.tris.end(), t) - pc.tris.begin()); };
    NodeGraph boundary;
    std::vector<int> verts;
    for (const auto& [e, k] : cell_edges[p]) {
      int first = -1, d = 0;
      for (int t : edge_tris[e])
        if (in_group(t)) {
          ++d;
          if (first < 0) first = t;
          else pc.unions.push_back({local(first), local(t)});
        }
      if (d == 0) continue;
      ++pc.ne;
      const int last = walk_off[e + 1] - walk_off[e] - 1;
      pc.nb += (k > 0) + (k < last);
      if (k == 0) verts.push_back(edges.keys[e][0]);
      if (k == last) verts.push_back(edges.keys[e][1]);
      if (d == 1)
        boundary.add(k == 0 ? edges.keys[e][0] : bnode_first[e] + k - 1, k == last ? edges.keys[e][1] : bnode_first[e] + k);
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    pc.nv = static_cast<int>(verts.size());
    {
      std::vector<std::pair<int, int>> at;  // (input vertex in Vp, local triangle)
      for (size_t i = 0; i < pc.tris.size(); ++i)
        for (int v : tri_verts[pc.tris[i]])
          if (vcell[v]->info() == p) at.push_back({v, static_cast<int>(i)});
      std::sort(at.begin(), at.end());
      for (size_t i = 1; i < at.size(); ++i)
        if (at[i].first == at[i - 1].first) pc.unions.push_back({at[i - 1].second, at[i].second});
    }
    for (const auto& [t, node] : cell_cnodes[p]) pc.nc += in_group(t) ? 1 : 0;
    for (int s : cell_segs[p])
      if (in_group(segs[s].t)) {
        ++pc.nseg;
        if (!segs[s].ok) pc.ok = false;
        else boundary.add(segs[s].n0, segs[s].n1);
      }
    UnionFind uf(static_cast<int>(pc.tris.size()));
    for (const auto& u : pc.unions) uf.unite(u[0], u[1]);
    pc.components = uf.components(static_cast<int>(pc.tris.size()));
    pc.loops = boundary.components();
    return pc;
  };
  auto on_boundary_of = [&](int t, int v) {
    const auto& sides = psc.patches[tri_patch[t]].volumes;
    return (sides[0] == v) != (sides[1] == v);
  };

  // Curves: their cells along the polyline (from the edge walks), (2,1), (3,1).
  std::map<std::pair<std::array<int, 2>, int>, int> facet_curve_crossings;  // ((u,v), curve) -> count
  std::vector<std::set<std::array<int, 2>>> restricted_edges(psc.curves.size());
  std::map<int, std::set<int>> cell_curves;  // vertex -> curves its cell meets
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    const Curve& curve = psc.curves[c];
    const int n = static_cast<int>(curve.vertices.size());
    if (n == 0) continue;
    std::vector<int> seq;
    if (curve.edge_count() <= 0) seq.push_back(vcell[curve.vertices[0]] == VH() ? -1 : vcell[curve.vertices[0]]->info());
    for (int s = 0; s < curve.edge_count(); ++s) {
      const int u = curve.vertices[s], w = curve.vertices[(s + 1) % n];
      const int e = find_edge(u, w);
      std::vector<int> part(walk_cells.begin() + walk_off[e], walk_cells.begin() + walk_off[e + 1]);
      if (u > w) std::reverse(part.begin(), part.end());
      for (int x : part)
        if (seq.empty() || seq.back() != x) seq.push_back(x);
    }
    if (!seq.empty() && seq[0] < 0) continue;
    for (size_t i = 1; i < seq.size(); ++i) {
      const auto key = edge_key(seq[i - 1], seq[i]);
      facet_curve_crossings[{key, static_cast<int>(c)}]++;
      restricted_edges[c].insert(key);
    }
    // Runs of each owner along the curve: the arcs of its cell on the curve.
    std::vector<int> runs = seq;
    if (curve.closed && runs.size() > 1 && runs.front() == runs.back()) runs.pop_back();
    if (curve.closed && runs.size() == 1) {
      tally.add(3, 1);
      add_finding(r, ctx, "cell-meets-curve-in-a-loop", curve_name(static_cast<int>(c)), {runs[0]},
                  "the Voronoi cell of vertex " + std::to_string(runs[0]) + " holds all of the closed " +
                      curve_name(static_cast<int>(c)) + ": a loop, not an arc");
    }
    std::map<int, int> arcs;
    for (int v : runs) arcs[v]++;
    for (const auto& [v, k] : arcs) {
      cell_curves[v].insert(static_cast<int>(c));
      if (k > 1) {
        tally.add(3, 1);
        add_finding(r, ctx, "cell-meets-curve-in-several-arcs", curve_name(static_cast<int>(c)), {v},
                    "the Voronoi cell of vertex " + std::to_string(v) + " meets " + curve_name(static_cast<int>(c)) + " in " +
                        std::to_string(k) + " arcs");
      }
    }
  }
  for (const auto& [kc, k] : facet_curve_crossings)
    if (k > 1) {
      tally.add(2, 1);
      add_finding(r, ctx, "facet-meets-curve-more-than-once", curve_name(kc.second), {kc.first[0], kc.first[1]},
                  "the Voronoi facet dual to edge " + simplex_text(kc.first) + " meets " + curve_name(kc.second) + " " +
                      std::to_string(k) + " times");
    }
  std::map<std::array<int, 2>, std::vector<int>> edge_curves;
  for (const auto& [kc, k] : facet_curve_crossings) edge_curves[kc.first].push_back(kc.second);

  // Pieces of each Voronoi edge inside each volume, as arcs between nodes
  // (Voronoi vertices and c-nodes on the volume's boundary).
  struct EdgeInVolume {
    int volume;
    bool ok;
    std::vector<std::array<int, 2>> arcs;
  };
  std::vector<std::vector<EdgeInVolume>> facet_volumes(vfacets.size());
  for (size_t f = 0; f < vfacets.size(); ++f) {
    const auto& vf = vfacets[f];
    for (int v = 0; v < nvol; ++v) {
      const bool a_in = cell_volume[vf.c0] == v, b_in = cell_volume[vf.c1] == v;
      bool any = a_in || b_in;
      for (const auto& h : vf.hits) any = any || on_boundary_of(h.first, v);
      if (!any) continue;
      EdgeInVolume ev{v, true, {}};
      bool inside = a_in;
      int prev = vnode(vf.c0);
      for (size_t h = 0; h < vf.hits.size(); ++h) {
        if (!on_boundary_of(vf.hits[h].first, v)) continue;
        const int node = vf.cnode_first + static_cast<int>(h);
        if (inside) ev.arcs.push_back({prev, node});
        inside = !inside;
        prev = node;
      }
      if (inside != b_in) ev.ok = false;  // rounding or a degenerate position: the ends disagree with the crossings
      if (inside && b_in) ev.arcs.push_back({prev, vnode(vf.c1)});
      facet_volumes[f].push_back(std::move(ev));
    }
  }
  auto edge_in_volume = [&](int f, int v) -> const EdgeInVolume* {
    for (const auto& ev : facet_volumes[f])
      if (ev.volume == v) return &ev;
    return nullptr;
  };

  // Per Voronoi cell: (2,2), (2,3) and P2 of its facets (each reported from
  // its lower vertex), then (3,2), (3,3) and P2 of the cell.
  int undecided_22 = 0, undecided_23 = 0, undecided_32 = 0, undecided_33 = 0;
  long facets_checked = 0;
  std::map<int, std::vector<Elem>> cell_met;
  for (size_t k = 0; k < psc.corners.size(); ++k)
    if (vcell[psc.corners[k]] != VH()) cell_met[vcell[psc.corners[k]]->info()].push_back({0, static_cast<int>(k)});
    else {
      const Point3& q = psc.vertices[psc.corners[k]];
      cell_met[rt.nearest_power_vertex(BP(q[0], q[1], q[2]))->info()].push_back({0, static_cast<int>(k)});
    }
  struct FacetVol {
    bool met = false, disk = true, ok = true;
  };
  // Buffers reused from cell to cell.
  std::vector<Rt::Edge> inc_edges;
  std::vector<Rt::Facet> inc_facets;
  std::vector<CH> inc_cells;
  std::vector<int> qs, around;
  std::vector<FacetVol> fvol_flat;
  for (int p = 0; p < npts; ++p) {
    if (vh[p] == VH()) continue;
    inc_edges.clear();
    inc_facets.clear();
    inc_cells.clear();
    rt.finite_incident_edges(vh[p], std::back_inserter(inc_edges));
    rt.finite_incident_facets(vh[p], std::back_inserter(inc_facets));
    rt.finite_incident_cells(vh[p], std::back_inserter(inc_cells));
    // Facets of Vp by the other vertex q; per volume: nonempty, one loop, decided.
    qs.clear();
    for (const auto& e : inc_edges) {
      const int a = e.first->vertex(e.second)->info(), b = e.first->vertex(e.third)->info();
      qs.push_back(a == p ? b : a);
    }
    std::sort(qs.begin(), qs.end());
    fvol_flat.assign(qs.size() * static_cast<size_t>(nvol), FacetVol{});
    auto fvol_at = [&](size_t qi) { return fvol_flat.begin() + static_cast<long>(qi * static_cast<size_t>(nvol)); };
    for (const auto& e : inc_edges) {
      const int a = e.first->vertex(e.second)->info(), b = e.first->vertex(e.third)->info();
      const int q = a == p ? b : a;
      const int qi = static_cast<int>(std::lower_bound(qs.begin(), qs.end(), q) - qs.begin());
      const auto key = edge_key(p, q);
      const bool report = p < q;
      const auto [slo, shi] = segs_of_edge(p, q);
      // The Voronoi edges around the facet.
      around.clear();
      auto fc = rt.incident_facets(e), done = fc;
      do {
        if (!rt.is_infinite(*fc)) around.push_back(facet_of[static_cast<size_t>(fc->first->info()) * 4 + fc->second]);
        ++fc;
      } while (fc != done);
      if (report) ++facets_checked;
      // (2,2): the segments on each patch form one path.
      std::vector<Elem> met;
      if (report) {
        std::map<int, std::vector<const Seg*>> by_patch;  // empty (and cheap) without segments
        for (auto s = slo; s != shi; ++s) by_patch[tri_patch[s->t]].push_back(&*s);
        for (const auto& [pa, ss] : by_patch) {
          met.push_back({2, pa});
          bool ok = true;
          NodeGraph gr;
          for (const Seg* s : ss)
            if (!s->ok) ok = false;
            else gr.add(s->n0, s->n1);
          if (!ok) {
            ++undecided_22;
            continue;
          }
          const int arcs = static_cast<int>(gr.arcs.size());
          const int comps = gr.components();
          const int nodes = static_cast<int>(gr.nodes.size());
          if (comps > 1) {
            tally.add(2, 2);
            add_finding(r, ctx, "facet-meets-patch-in-several-arcs", patch_name(pa), {key[0], key[1]},
                        "the Voronoi facet dual to edge " + simplex_text(key) + " meets " + patch_name(pa) + " in " +
                            std::to_string(comps) + " pieces");
          } else if (arcs >= nodes) {
            tally.add(2, 2);
            add_finding(r, ctx, "facet-meets-patch-in-a-loop", patch_name(pa), {key[0], key[1]},
                        "the Voronoi facet dual to edge " + simplex_text(key) + " meets " + patch_name(pa) +
                            " in a closed loop, not an arc");
          }
        }
      }
      // A facet that meets no input (no segment, no crossing on its edges) lies
      // inside one volume or outside all: no graph to build.
      bool meets_input = slo != shi;
      for (int f : around) meets_input = meets_input || !vfacets[f].hits.empty();
      if (!meets_input) {
        int label = -2;
        bool bounded = true, uniform = true;
        auto fc2 = rt.incident_cells(e), done2 = fc2;
        do {
          if (rt.is_infinite(fc2)) bounded = false;
          const int l = cell_volume[fc2->info()];
          if (label == -2) label = l;
          uniform = uniform && l == label;
          ++fc2;
        } while (fc2 != done2);
        if (uniform) {
          if (bounded && label >= 0) {
            fvol_at(qi)[label].met = true;  // all of F: a disk
            if (report) met.push_back({3, label});
          }
          // Only a volume met: P2 holds unless a curve crosses the facet.
          if (edge_curves.find(key) == edge_curves.end()) continue;
        }
      }
      // (2,3): the boundary of F n V is one loop.
      for (int v = 0; v < nvol; ++v) {
        NodeGraph gr;
        bool ok = true;
        for (int f : around)
          if (const auto* ev = edge_in_volume(f, v)) {
            ok = ok && ev->ok;
            for (const auto& a : ev->arcs) gr.add(a[0], a[1]);
          }
        for (auto s = slo; s != shi; ++s)
          if (on_boundary_of(s->t, v)) {
            if (!s->ok) ok = false;
            else gr.add(s->n0, s->n1);
          }
        if (gr.arcs.empty()) {
          // Wholly inside or outside without a piece of edge: a bounded facet inside V has its edges inside.
          if (!ok) fvol_at(qi)[v].ok = false;
          continue;
        }
        auto& fv = fvol_at(qi)[v];
        fv.met = true;
        fv.ok = ok;
        const int loops = gr.components();
        fv.disk = loops == 1;
        if (report) met.push_back({3, v});
        if (!report) continue;
        if (!ok) {
          ++undecided_23;
        } else if (loops > 1) {
          tally.add(2, 3);
          add_finding(r, ctx, "facet-meets-volume-not-in-a-disk", volume_name(v), {key[0], key[1]},
                      "the Voronoi facet dual to edge " + simplex_text(key) + " meets " + volume_name(v) +
                          " in a region bounded by " + std::to_string(loops) + " loops, not a disk");
        }
      }
      // P2 of the facet: curves it crosses, patches it meets, volumes.
      if (report) {
        std::set<int> vols;
        for (int f : around) {
          for (int cell : {vfacets[f].c0, vfacets[f].c1})
            if (cell_volume[cell] >= 0) vols.insert(cell_volume[cell]);
          for (const auto& [pa, cnt] : facet_patch_hits[f]) met.push_back({2, pa});
        }
        const auto ec = edge_curves.find(key);
        if (ec != edge_curves.end())
          for (int c : ec->second) {
            met.push_back({1, c});
            for (int pa : ctx.inc.curve_patches[c])
              if (Closure::has(ctx.inc.patch_curves[pa], c)) met.push_back({2, pa});
          }
        for (const auto& x : met)
          if (x.first == 2)
            for (int v : psc.patches[x.second].volumes)
              if (v >= 0) vols.insert(v);
        for (int v : vols) met.push_back({3, v});
        std::sort(met.begin(), met.end());
        met.erase(std::unique(met.begin(), met.end()), met.end());
        if (met.size() > 1) {
          bool ok = met[1].first > met[0].first;
          for (size_t a = 1; a < met.size() && ok; ++a) ok = closure.contains(met[a], met[0]);
          if (!ok) {
            tally.add(2, -1);
            std::string names;
            for (const auto& x : met) names += (names.empty() ? "" : ", ") + elem_name(x);
            add_finding(r, ctx, "face-meets-non-incident-elements", elem_name(met[0]), {key[0], key[1]},
                        "the Voronoi facet dual to edge " + simplex_text(key) + " meets " + names +
                            ": no unique lowest element incident to the others (P2)");
          }
        }
      }
    }

    // (3,2): Vp n sigma is a disk.
    std::vector<int> patches_met;
    for (int t : cell_tris[p]) patches_met.push_back(tri_patch[t]);
    patches_met.erase(std::unique(patches_met.begin(), patches_met.end()), patches_met.end());  // tris sorted by patch
    for (int pa : patches_met) {
      cell_met[p].push_back({2, pa});
      const Piece pc = piece(p, [&](int t) { return tri_patch[t] == pa; });
      if (!pc.ok) {
        ++undecided_32;
        continue;
      }
      const int chi = pc.chi();
      if (pc.components != 1 || chi != 1 || pc.loops != 1) {
        tally.add(3, 2);
        add_finding(r, ctx, "cell-meets-patch-not-in-a-disk", patch_name(pa), {p},
                    "the Voronoi cell of vertex " + std::to_string(p) + " meets " + patch_name(pa) + " in " +
                        std::to_string(pc.components) + " component(s), Euler characteristic " + std::to_string(chi) +
                        ", " + std::to_string(pc.loops) + " boundary loop(s), not a disk");
      }
    }
    // (3,3): Vp n V is a ball: S = (Vp n bd V) u (bd Vp n V) is one sphere.
    for (int v = 0; v < nvol; ++v) {
      const Piece a = piece(p, [&](int t) { return on_boundary_of(t, v); });
      int nvv = 0;
      for (CH c : inc_cells) nvv += cell_volume[c->info()] == v;
      int nf = 0;
      bool decided = a.ok;
      for (size_t qi = 0; qi < qs.size(); ++qi) {
        const auto& fv = fvol_at(qi)[v];
        nf += fv.met;
        decided = decided && fv.ok && (!fv.met || fv.disk);
      }
      if (a.tris.empty() && nvv == 0 && nf == 0) continue;
      cell_met[p].push_back({3, v});
      if (!decided) {
        ++undecided_33;
        continue;
      }
      int ne = 0;
      const int nt = static_cast<int>(a.tris.size());
      UnionFind uf(nt + static_cast<int>(qs.size()));
      for (const auto& u : a.unions) uf.unite(u[0], u[1]);
      auto qindex = [&](int q) { return nt + static_cast<int>(std::lower_bound(qs.begin(), qs.end(), q) - qs.begin()); };
      for (const auto& fct : inc_facets) {
        const int f = facet_of[static_cast<size_t>(fct.first->info()) * 4 + fct.second];
        const auto* ev = edge_in_volume(f, v);
        if (!ev || ev->arcs.empty()) continue;
        ne += static_cast<int>(ev->arcs.size());
        std::vector<int> others;
        for (int x : vfacets[f].key)
          if (x != p) others.push_back(x);
        uf.unite(qindex(others[0]), qindex(others[1]));
      }
      for (int s : cell_segs[p])
        if (on_boundary_of(segs[s].t, v)) {
          const int q = segs[s].p == p ? segs[s].q : segs[s].p;
          uf.unite(static_cast<int>(std::lower_bound(a.tris.begin(), a.tris.end(), segs[s].t) - a.tris.begin()), qindex(q));
        }
      int comps = uf.components(nt);
      for (size_t qi = 0; qi < qs.size(); ++qi)
        if (fvol_at(qi)[v].met) comps += uf.find(nt + static_cast<int>(qi)) == nt + static_cast<int>(qi);
      // chi(A) - chi(A n B) = nv - ne + F; chi(B) = facets - edge pieces + vertices inside.
      const int chi = a.nv - a.ne + nt + nf - ne + nvv;
      if (comps != 1 || chi != 2) {
        tally.add(3, 3);
        add_finding(r, ctx, "cell-meets-volume-not-in-a-ball", volume_name(v), {p},
                    "the Voronoi cell of vertex " + std::to_string(p) + " meets " + volume_name(v) +
                        " in a region whose boundary has " + std::to_string(comps) +
                        " component(s) and Euler characteristic " + std::to_string(chi) + ", not a 2-sphere");
      }
    }
  }

  // P2 of the cells: corners, curves, patches and volumes they meet.
  for (const auto& [v, cs] : cell_curves)
    for (int c : cs) cell_met[v].push_back({1, c});
  for (size_t f = 0; f < vfacets.size(); ++f)
    for (int v : vfacets[f].key)
      for (const auto& [p, cnt] : facet_patch_hits[f]) cell_met[v].push_back({2, p});
  for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c) {
    const int vol = cell_volume[c->info()];
    if (vol >= 0)
      for (int j = 0; j < 4; ++j) cell_met[c->vertex(j)->info()].push_back({3, vol});
  }
  for (auto& [v, met] : cell_met) {
    for (size_t a = 0, n = met.size(); a < n; ++a) {
      if (met[a].first == 1)
        for (int p : ctx.inc.curve_patches[met[a].second]) met.push_back({2, p});
    }
    for (size_t a = 0, n = met.size(); a < n; ++a)
      if (met[a].first == 2)
        for (int vol : psc.patches[met[a].second].volumes)
          if (vol >= 0) met.push_back({3, vol});
    std::sort(met.begin(), met.end());
    met.erase(std::unique(met.begin(), met.end()), met.end());
    if (met.size() < 2) continue;
    bool ok = met[1].first > met[0].first;
    for (size_t a = 1; a < met.size() && ok; ++a) ok = closure.contains(met[a], met[0]);
    if (!ok) {
      tally.add(3, -1);
      std::string names;
      for (const auto& x : met) names += (names.empty() ? "" : ", ") + elem_name(x);
      add_finding(r, ctx, "face-meets-non-incident-elements", elem_name(met[0]), {v},
                  "the Voronoi cell of vertex " + std::to_string(v) + " meets " + names +
                      ": no unique lowest element incident to the others (P2)");
    }
  }

  if (out) {
    out->curve_edges = restricted_edges;
    out->patch_triangles = restricted_tris;
    out->volume_tets.assign(psc.volumes.size(), {});
    for (const auto& [k, vol] : restricted_tets) out->volume_tets[vol].insert(k);
  }

  // The mesh against the restricted Delaunay complex of its own vertices.
  int rdc_mismatches = 0;
  auto compare = [&](const std::string& element, const char* what, const auto& mesh_set, const auto& restricted) {
    for (const auto& s : mesh_set)
      if (!restricted.count(s)) {
        ++rdc_mismatches;
        add_finding(r, ctx, std::string(what) + "-not-restricted", element, {s.begin(), s.end()},
                    std::string(what) + " " + simplex_text(s) + " of the mesh of " + element +
                        " is not in the restricted Delaunay complex of the mesh's vertices");
      }
    for (const auto& s : restricted)
      if (!mesh_set.count(s)) {
        ++rdc_mismatches;
        add_finding(r, ctx, std::string("restricted-") + what + "-missing", element, {s.begin(), s.end()},
                    "restricted " + std::string(what) + " " + simplex_text(s) + " of " + element + " is missing from the mesh");
      }
  };
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    std::set<std::array<int, 2>> mine;
    for (int e : ctx.curve_edges[c]) mine.insert(edge_key(m.edges[e].v[0], m.edges[e].v[1]));
    compare(curve_name(static_cast<int>(c)), "edge", mine, restricted_edges[c]);
  }
  for (size_t p = 0; p < psc.patches.size(); ++p) {
    std::set<std::array<int, 3>> mine;
    for (int t : ctx.patch_triangles[p]) mine.insert(sorted_key(m.triangles[t].v));
    compare(patch_name(static_cast<int>(p)), "triangle", mine, restricted_tris[p]);
  }
  for (size_t v = 0; v < psc.volumes.size(); ++v) {
    std::set<std::array<int, 4>> mine, theirs;
    for (int t : ctx.volume_tets[v]) mine.insert(sorted_key(m.tets[t].v));
    for (const auto& [k, vol] : restricted_tets)
      if (vol == static_cast<int>(v)) theirs.insert(k);
    compare(volume_name(static_cast<int>(v)), "tet", mine, theirs);
  }

  r.figures = {{"voronoi_edges", static_cast<double>(edges_checked)},
               {"voronoi_facets", static_cast<double>(facets_checked)},
               {"voronoi_cells", static_cast<double>(rt.number_of_vertices())},
               {"restricted_delaunay_mismatches", static_cast<double>(rdc_mismatches)},
               {"input_edge_walks", static_cast<double>(nedges)},
               {"facet_triangle_segments", static_cast<double>(segs.size())},
               {"walk_ties", static_cast<double>(walk_ties)},
               {"boundary_crossings", static_cast<double>(boundary_crossings)},
               {"volume_label_conflicts", static_cast<double>(label_conflicts)},
               {"undecided_k2_j2", static_cast<double>(undecided_22)},
               {"undecided_k2_j3", static_cast<double>(undecided_23)},
               {"undecided_k3_j2", static_cast<double>(undecided_32)},
               {"undecided_k3_j3", static_cast<double>(undecided_33)}};
  for (const auto& [k, v] : tally.by_kj) {
    std::string name = k;
    const auto pos = name.find("_j-1");
    if (pos != std::string::npos) name = name.substr(0, pos) + "_p2";
    r.figures.push_back({name, static_cast<double>(v)});
  }
  if (walk_stalls > 0)
    mark_undecided(r, std::to_string(walk_stalls) + " input-edge walks stopped at their step budget");
  if (walk_ties > 0)
    mark_undecided(r, std::to_string(walk_ties) + " walk steps passed exactly through a Voronoi edge or vertex (ties "
                          "broken by vertex order, a rule that is not part of the definition)");
  if (boundary_crossings > 0)
    mark_undecided(r, std::to_string(boundary_crossings) + " Voronoi edges cross an input triangle exactly on its "
                          "boundary (an input edge or vertex)");
  if (label_conflicts > 0)
    mark_undecided(r, std::to_string(label_conflicts) + " Voronoi vertices were reached with two volume labels");
  const int undecided = undecided_22 + undecided_23 + undecided_32 + undecided_33;
  if (undecided > 0)
    mark_undecided(r, std::to_string(undecided) + " (face, element) pairs left undecided (figures undecided_kK_jJ): a "
                          "Voronoi facet's piece on an input triangle whose ends do not pair up, or a Voronoi edge whose "
                          "ends' volumes disagree with its crossings (a degenerate position: a Voronoi vertex on a patch, a "
                          "Voronoi edge in a patch's plane or through an input edge)");
  r.notes.push_back("decided: (1,2) (1,3) (2,1) (2,2) (2,3) (3,1) (3,2) (3,3) and P2, on complexes built from exact "
                    "walks of every input edge through the power diagram and exact crossings of Voronoi edges with input "
                    "triangles; each Voronoi vertex's volume is walked in from the rays through those crossings");
  return r;
}

}  // namespace delpsc
