// Internal toolkit shared by the generator families: vector arithmetic, a PSC
// builder that records ground truth next to each element, and construction
// helpers (planar triangulation, extrusion, convex-face complexes, marching
// tetrahedra). Plain types only; CGAL stays in triangulate_planar.cpp.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "generators/generators.h"
#include "generators/rng.h"
#include "psc/psc.h"

namespace delpsc::gen {

using Tri = std::array<int, 3>;
using P2 = std::array<double, 2>;

inline Point3 operator+(const Point3& a, const Point3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Point3 operator-(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Point3 operator*(double s, const Point3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Point3& a) { return std::sqrt(dot(a, a)); }
inline Point3 normalized(const Point3& a) { return (1.0 / norm(a)) * a; }

constexpr double kPi = 3.14159265358979323846;
inline double deg(double degrees) { return degrees * kPi / 180.0; }

// A rotation matrix drawn from the seed (uniform enough for our purposes:
// Euler angles from a portable uniform), applied as R * p.
struct Rotation {
  std::array<Point3, 3> rows{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Point3 apply(const Point3& p) const { return {dot(rows[0], p), dot(rows[1], p), dot(rows[2], p)}; }
  static Rotation random(Rng& rng);
};

// Parameter access for a family's generate function (values already checked).
class Params {
 public:
  explicit Params(ParamValues values) : values_(std::move(values)) {}
  double num(const std::string& key) const;
  int integer(const std::string& key) const { return static_cast<int>(std::lround(num(key))); }
  bool flag(const std::string& key) const { return integer(key) != 0; }

 private:
  ParamValues values_;
};

// Collects a PSC and, element by element, its ground truth.
class Builder {
 public:
  explicit Builder(std::string name);
  int vertex(const Point3& p);
  const Point3& point(int v) const { return psc_.vertices[v]; }
  // Marks vertex v as a corner (idempotent); returns the corner id.
  int corner(int v);
  int curve(std::vector<int> vertices, bool closed);
  int patch(std::vector<Tri> triangles, int front, int back, std::vector<int> betti, int boundary_loops,
            bool orientable = true);
  // A patch that is a topological disk (betti 1,0,0; one boundary loop).
  int disk_patch(std::vector<Tri> triangles, int front, int back) {
    return patch(std::move(triangles), front, back, {1, 0, 0}, 1);
  }
  int volume(std::string name, std::vector<int> betti);
  void complex_betti(std::vector<int> betti) { complex_betti_ = std::move(betti); }
  int vertex_count() const { return static_cast<int>(psc_.vertices.size()); }
  const std::vector<Point3>& points() const { return psc_.vertices; }
  // Applies p -> rotation(p) + shift to every vertex (orientation-preserving).
  void transform(const Rotation& rotation, const Point3& shift = {0, 0, 0});
  Psc finish();

 private:
  Psc psc_;
  Expected expected_;
  std::map<int, int> corner_of_vertex_;
  std::vector<int> complex_betti_;
};

// Triangulates the planar region bounded by `outer` and `holes` (vertex index
// loops into pts, either orientation, all in one plane with normal `normal`)
// without adding points. Optional `segments` are extra edges forced into the
// triangulation (their endpoints must be among `extra_points`, which are
// inserted too). Triangles have right-hand normal along `normal`. Throws
// std::logic_error if the result is not a proper triangulation of the region.
std::vector<Tri> triangulate_planar(const std::vector<Point3>& pts, const std::vector<int>& outer,
                                    const std::vector<std::vector<int>>& holes, const Point3& normal,
                                    const std::vector<int>& extra_points = {},
                                    const std::vector<std::array<int, 2>>& segments = {});

// A prism over a polygon with circular holes, z from z0 to z1: outer polygon
// vertices become corners, its edges straight curves and its sides planar
// quad patches; each hole is a smooth cylindrical wall (one annulus patch)
// between two closed curves. Caps are planar patches with holes. Triangles
// face outward, so every patch is [-1, volume]. Records all ground truth
// except the volume's (the caller creates the volume: betti {1, holes, 0, 0}).
struct ExtrudeSpec {
  std::vector<P2> outer;               // counter-clockwise, simple
  std::vector<std::vector<P2>> holes;  // each counter-clockwise, inside outer, disjoint
  double z0 = 0, z1 = 1;
  int wall_layers = 2;  // rings of vertices along each hole wall, minus one
  // Extra edges forced into the bottom cap (e.g. where a fin stands on it),
  // between existing vertices on the plane z0, inside the cap.
  std::vector<std::array<int, 2>> bottom_segments;
};
struct ExtrudeResult {
  std::vector<int> bottom, top;  // vertex ids of the outer polygon's corners
  std::vector<int> vertical;     // curve id of the vertical edge at outer[i]
  std::vector<int> side;         // patch id of the side from outer[i] to outer[i+1]
  int bottom_cap = -1, top_cap = -1;
};
ExtrudeResult extrude(Builder& b, const ExtrudeSpec& spec, int volume);

// A complex of planar convex faces: each face a vertex loop whose right-hand
// normal points to `front`. Every face vertex becomes a corner, every face
// edge a straight curve (shared by the faces using it), every face a disk
// patch triangulated as a fan.
struct ConvexFace {
  std::vector<int> loop;
  int front = -1, back = -1;
};
void add_convex_faces(Builder& b, const std::vector<ConvexFace>& faces);

// Marching tetrahedra (Kuhn subdivision of a regular grid of cell size h over
// [lo, hi]) of {f > 0}, which must stay inside the box. The surface is a
// closed, consistently oriented (normals toward f < 0) 2-manifold; crossing
// points stay off the grid nodes so no triangle degenerates.
struct SurfaceMesh {
  std::vector<Point3> points;
  std::vector<Tri> triangles;
};
SurfaceMesh marching_tetrahedra(const std::function<double(const Point3&)>& f, const Point3& lo,
                                const Point3& hi, double h);

// Connected components and Euler characteristic of a triangle set.
struct MeshTopology {
  int components = 0;
  int euler = 0;
};
MeshTopology mesh_topology(const std::vector<Tri>& triangles);

// Adds a surface's points to the builder, returning the triangles renumbered.
std::vector<Tri> add_surface(Builder& b, const SurfaceMesh& mesh);

// A regular polygon approximating a circle (counter-clockwise).
std::vector<P2> circle_polygon(const P2& center, double radius, int segments, double phase = 0);

// Triangles of a closed fan (center, ring[j], ring[j+1]) and of a closed strip
// between two rings (inner[j], outer[j], outer[j+1]) / (inner[j], outer[j+1],
// inner[j+1]); flip reverses every triangle. Open variants (closed = false)
// skip the wrap-around.
inline void fan(std::vector<Tri>& out, int center, const std::vector<int>& ring, bool flip, bool closed = true) {
  const int n = static_cast<int>(ring.size());
  for (int j = 0; j + 1 < n + (closed ? 1 : 0); ++j) {
    const int a = ring[j], c = ring[(j + 1) % n];
    out.push_back(flip ? Tri{center, c, a} : Tri{center, a, c});
  }
}
inline void strip(std::vector<Tri>& out, const std::vector<int>& inner, const std::vector<int>& outer, bool flip,
                  bool closed = true) {
  const int n = static_cast<int>(inner.size());
  for (int j = 0; j + 1 < n + (closed ? 1 : 0); ++j) {
    const int i0 = inner[j], i1 = inner[(j + 1) % n], o0 = outer[j], o1 = outer[(j + 1) % n];
    if (flip) {
      out.push_back({i0, o1, o0});
      out.push_back({i0, i1, o1});
    } else {
      out.push_back({i0, o0, o1});
      out.push_back({i0, o1, i1});
    }
  }
}

// Registration: each family file defines one of these.
using GenerateFn = std::function<Psc(Rng&, const Params&, const std::string& name)>;
struct FamilyEntry {
  FamilyInfo info;
  GenerateFn generate;
};
void register_small_angle_families(std::vector<FamilyEntry>& out);
void register_nonmanifold_families(std::vector<FamilyEntry>& out);
void register_smooth_families(std::vector<FamilyEntry>& out);
void register_polyhedral_families(std::vector<FamilyEntry>& out);
void register_composite_families(std::vector<FamilyEntry>& out);

}  // namespace delpsc::gen
