// The oracle's complex as a mesh, and compared with another complex.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "psc/errors.h"
#include "verify/oracle/exact.h"
#include "verify/oracle/restricted_delaunay_oracle.h"

namespace delpsc {
namespace {

using Key = std::pair<std::string, std::vector<int>>;  // element, sorted simplex

template <size_t N>
std::vector<int> sorted(const std::array<int, N>& a) {
  std::vector<int> v(a.begin(), a.end());
  std::sort(v.begin(), v.end());
  return v;
}

std::set<Key> oracle_keys(const OracleComplex& o) {
  std::set<Key> keys;
  for (size_t c = 0; c < o.curve_edges.size(); ++c)
    for (const auto& e : o.curve_edges[c]) keys.insert({element_name(Stratum::Curve, static_cast<int>(c)), sorted(e)});
  for (size_t p = 0; p < o.patch_triangles.size(); ++p)
    for (const auto& t : o.patch_triangles[p]) keys.insert({element_name(Stratum::Patch, static_cast<int>(p)), sorted(t)});
  for (size_t v = 0; v < o.volume_tets.size(); ++v)
    for (const auto& t : o.volume_tets[v]) keys.insert({element_name(Stratum::Volume, static_cast<int>(v)), sorted(t)});
  return keys;
}

std::set<Key> mesh_keys(const StratifiedMesh& m) {
  std::set<Key> keys;
  for (const auto& e : m.edges) keys.insert({element_name(Stratum::Curve, e.curve), sorted(e.v)});
  for (const auto& t : m.triangles) keys.insert({element_name(Stratum::Patch, t.patch), sorted(t.v)});
  for (const auto& t : m.tets) keys.insert({element_name(Stratum::Volume, t.volume), sorted(t.v)});
  return keys;
}

}  // namespace

std::string OracleDisagreement::describe() const {
  static const char* names[] = {"", "", "edge", "triangle", "tetrahedron"};
  std::string s = simplex.size() < 5 ? names[simplex.size()] : "simplex";
  for (int v : simplex) s += " " + std::to_string(v);
  s += " on " + element + (in_oracle ? ": restricted by the oracle, missing from the other complex"
                                     : ": in the other complex, not restricted by the oracle");
  return s;
}

OracleComparison compare_with_oracle(const OracleComplex& oracle, const StratifiedMesh& other) {
  const std::set<Key> mine = oracle_keys(oracle), theirs = mesh_keys(other);
  std::set<Key> undecided;
  for (const auto& u : oracle.undecided) undecided.insert({u.element, u.simplex});
  OracleComparison cmp;
  for (const Key& k : theirs) {
    if (undecided.count(k)) {
      ++cmp.skipped_undecided;
      continue;
    }
    ++cmp.compared;
    if (mine.count(k)) ++cmp.agreed;
    else cmp.disagreements.push_back({k.second, k.first, false});
  }
  for (const Key& k : mine)
    if (!theirs.count(k)) {
      ++cmp.compared;
      cmp.disagreements.push_back({k.second, k.first, true});
    }
  return cmp;
}

namespace {

// t oriented like the input triangle of patch p whose centroid is nearest
// its own (exact sign of the normals' dot product), as the output contract
// (README) asks a mesher to write it.
std::array<int, 3> oriented_like_patch(const Psc& psc, int p, const std::vector<Point3>& points, std::array<int, 3> t) {
  const auto centroid = [](const Point3& a, const Point3& b, const Point3& c) {
    return Point3{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
  };
  const Point3 g = centroid(points[t[0]], points[t[1]], points[t[2]]);
  const auto& V = psc.vertices;
  const std::array<int, 3>* best = nullptr;
  double best_d = 0;
  for (const auto& in : psc.patches[p].triangles) {
    const Point3 h = centroid(V[in[0]], V[in[1]], V[in[2]]);
    const double d = (g[0] - h[0]) * (g[0] - h[0]) + (g[1] - h[1]) * (g[1] - h[1]) + (g[2] - h[2]) * (g[2] - h[2]);
    if (!best || d < best_d) best = &in, best_d = d;
  }
  if (!best) return t;
  using namespace oracle;
  Scale scale;
  for (const Point3* q : {&points[t[0]], &points[t[1]], &points[t[2]], &V[(*best)[0]], &V[(*best)[1]], &V[(*best)[2]]})
    for (double x : *q) scale.cover_coordinate(x);
  const ZVec a = scale.point(points[t[0]]), b = scale.point(points[t[1]]), c = scale.point(points[t[2]]);
  const ZVec d = scale.point(V[(*best)[0]]), e = scale.point(V[(*best)[1]]), f = scale.point(V[(*best)[2]]);
  if (sgn(dot(cross(b - a, c - a), cross(e - d, f - d))) < 0) std::swap(t[1], t[2]);
  return t;
}

}  // namespace

StratifiedMesh oracle_restricted_mesh(const Psc& psc, const std::vector<Point3>& points,
                                      const std::vector<double>& radii, double tolerance_rel) {
  const OracleComplex o = restricted_delaunay_oracle(psc, points, radii);
  if (!o.undecided.empty()) {
    const auto& u = o.undecided.front();
    std::string s;
    for (int v : u.simplex) s += " " + std::to_string(v);
    throw InputError("oracle-undecided", u.element,
                     std::to_string(o.undecided.size()) + " pairs undecided, e.g. simplex" + s + " on " + u.element +
                         ": " + u.reason);
  }
  StratifiedMesh mesh;
  mesh.points = points;
  mesh.weights = radii;
  mesh.point_dimension.assign(points.size(), -1);
  const double tol = tolerance_rel * bounding_box(psc.vertices).diagonal();
  for (size_t k = 0; k < psc.corners.size(); ++k) {
    const Point3& q = psc.vertices[psc.corners[k]];
    for (size_t v = 0; v < points.size(); ++v)
      if (std::hypot(points[v][0] - q[0], points[v][1] - q[1], points[v][2] - q[2]) <= tol) {
        mesh.corners.push_back({static_cast<int>(v), static_cast<int>(k)});
        break;
      }
  }
  for (size_t c = 0; c < o.curve_edges.size(); ++c)
    for (const auto& e : o.curve_edges[c]) mesh.edges.push_back({e, static_cast<int>(c)});
  for (size_t p = 0; p < o.patch_triangles.size(); ++p)
    for (const auto& t : o.patch_triangles[p])
      mesh.triangles.push_back({oriented_like_patch(psc, static_cast<int>(p), points, t), static_cast<int>(p)});
  for (size_t v = 0; v < o.volume_tets.size(); ++v)
    for (auto t : o.volume_tets[v]) {
      // Positively oriented (exactly), as a mesher writes them.
      using namespace oracle;
      Scale scale;
      for (int k : t)
        for (double x : points[k]) scale.cover_coordinate(x);
      const ZVec a = scale.point(points[t[0]]), b = scale.point(points[t[1]]), c = scale.point(points[t[2]]),
                 d = scale.point(points[t[3]]);
      if (sgn(dot(cross(b - a, c - a), d - a)) < 0) std::swap(t[2], t[3]);
      mesh.tets.push_back({t, static_cast<int>(v)});
    }
  return mesh;
}

}  // namespace delpsc
