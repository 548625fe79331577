// Check `quality` (informational): radius-edge ratio and dihedral angles of
// tetrahedra, angles of patch triangles (min / median / max and histograms),
// and the Hausdorff distance between each patch's mesh and the input patch.
// It fails only when the caller set a threshold that is exceeded.
#include <algorithm>
#include <cmath>
#include <limits>

#include "verify/context.h"
#include "verify/input_geometry.h"
#include "verify/simplices.h"

namespace delpsc {
namespace {

constexpr double kPi = 3.14159265358979323846;
using V = std::array<double, 3>;
V sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(const V& a) { return std::sqrt(dot(a, a)); }

double angle_deg(const V& a, const V& b) {
  const double na = norm(a), nb = norm(b);
  if (na == 0 || nb == 0) return 0;
  return std::acos(std::clamp(dot(a, b) / (na * nb), -1.0, 1.0)) * 180.0 / kPi;
}

// Circumradius of a tetrahedron (infinity when flat).
double circumradius(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const V u = sub(b, a), v = sub(c, a), w = sub(d, a);
  const double det = 2 * dot(u, cross(v, w));
  if (det == 0) return std::numeric_limits<double>::infinity();
  const V cvw = cross(v, w), cwu = cross(w, u), cuv = cross(u, v);
  V x{};
  for (int k = 0; k < 3; ++k) x[k] = (dot(u, u) * cvw[k] + dot(v, v) * cwu[k] + dot(w, w) * cuv[k]) / det;
  return norm(x);
}

struct Stats {
  std::vector<double> values;
  void add(double x) { values.push_back(x); }
  nlohmann::json summary(double lo, double hi, int bins) {
    nlohmann::json j = nlohmann::json::object();
    j["count"] = values.size();
    if (values.empty()) return j;
    std::sort(values.begin(), values.end());
    j["min"] = values.front();
    j["median"] = values[values.size() / 2];
    j["max"] = values.back();
    std::vector<long> h(bins, 0);
    for (double x : values) {
      int b = static_cast<int>((x - lo) / (hi - lo) * bins);
      h[std::clamp(b, 0, bins - 1)]++;
    }
    j["histogram"] = {{"from", lo}, {"to", hi}, {"counts", h}};
    return j;
  }
  double median() const {
    if (values.empty()) return std::nan("");
    std::vector<double> v = values;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }
  // The share of values strictly below x (0 when there are none).
  double share_below(double x) const {
    if (values.empty()) return 0;
    return static_cast<double>(std::count_if(values.begin(), values.end(), [x](double v) { return v < x; })) /
           values.size();
  }
  double min() const { return values.empty() ? std::nan("") : *std::min_element(values.begin(), values.end()); }
  double max() const { return values.empty() ? std::nan("") : *std::max_element(values.begin(), values.end()); }
};

}  // namespace

CheckResult check_quality(const VerifyContext& ctx) {
  CheckResult r;
  const auto& m = ctx.mesh;
  const auto& th = ctx.options.quality;
  Stats radius_edge, dihedral, tet_min_dihedral, tri_angle;

  for (size_t t = 0; t < m.tets.size(); ++t) {
    if (m.tets[t].volume < 0) continue;
    const auto& v = m.tets[t].v;
    const Point3* p[4] = {&m.points[v[0]], &m.points[v[1]], &m.points[v[2]], &m.points[v[3]]};
    double shortest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) shortest = std::min(shortest, norm(sub(*p[i], *p[j])));
    const double re = shortest > 0 ? circumradius(*p[0], *p[1], *p[2], *p[3]) / shortest : std::numeric_limits<double>::infinity();
    radius_edge.add(std::isfinite(re) ? re : 1e9);
    double min_dihedral = 180;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        // The two vertices off edge (i, j).
        int off[2], n = 0;
        for (int x = 0; x < 4; ++x)
          if (x != i && x != j) off[n++] = x;
        const V e = sub(*p[j], *p[i]);
        const V n1 = cross(e, sub(*p[off[0]], *p[i]));
        const V n2 = cross(e, sub(*p[off[1]], *p[i]));
        const double a = angle_deg(n1, n2);
        dihedral.add(a);
        min_dihedral = std::min(min_dihedral, a);
      }
    tet_min_dihedral.add(min_dihedral);
    if (th.max_radius_edge > 0 && re > th.max_radius_edge)
      add_finding(r, ctx, "radius-edge-above-threshold", volume_name(m.tets[t].volume), {v.begin(), v.end()},
                  "tetrahedron " + std::to_string(t) + " has radius-edge ratio " + std::to_string(re));
    if (th.min_dihedral_deg > 0 && min_dihedral < th.min_dihedral_deg)
      add_finding(r, ctx, "dihedral-below-threshold", volume_name(m.tets[t].volume), {v.begin(), v.end()},
                  "tetrahedron " + std::to_string(t) + " has a dihedral angle of " + std::to_string(min_dihedral) + " degrees");
  }
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (m.triangles[t].patch < 0) continue;
    const auto& v = m.triangles[t].v;
    double min_angle = 180;
    for (int i = 0; i < 3; ++i) {
      const double a = angle_deg(sub(m.points[v[(i + 1) % 3]], m.points[v[i]]), sub(m.points[v[(i + 2) % 3]], m.points[v[i]]));
      tri_angle.add(a);
      min_angle = std::min(min_angle, a);
    }
    if (th.min_triangle_angle_deg > 0 && min_angle < th.min_triangle_angle_deg)
      add_finding(r, ctx, "triangle-angle-below-threshold", patch_name(m.triangles[t].patch), {v.begin(), v.end()},
                  "triangle " + std::to_string(t) + " has an angle of " + std::to_string(min_angle) + " degrees");
  }

  // Hausdorff distance per patch, both ways, sampled at vertices, edge
  // midpoints and centroids (exact for the vertex-to-surface part).
  const double diag = ctx.geometry.diagonal() > 0 ? ctx.geometry.diagonal() : 1.0;
  double worst = 0;
  nlohmann::json per_patch = nlohmann::json::array();
  for (size_t p = 0; p < ctx.psc.patches.size(); ++p) {
    if (ctx.patch_triangles[p].empty()) continue;
    std::vector<std::array<int, 3>> tris;
    double mesh_to_input = 0, input_to_mesh = 0;
    for (int t : ctx.patch_triangles[p]) {
      const auto& v = m.triangles[t].v;
      tris.push_back(v);
      const Point3& a = m.points[v[0]];
      const Point3& b = m.points[v[1]];
      const Point3& c = m.points[v[2]];
      const Point3 samples[4] = {a, {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2},
                                 {(a[0] + c[0]) / 2, (a[1] + c[1]) / 2, (a[2] + c[2]) / 2},
                                 {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}};
      for (const auto& s : samples) mesh_to_input = std::max(mesh_to_input, ctx.geometry.patch_distance(static_cast<int>(p), s));
    }
    const TriangleSetDistance mesh_patch(m.points, tris);
    for (const auto& t : ctx.psc.patches[p].triangles) {
      const Point3& a = ctx.psc.vertices[t[0]];
      const Point3& b = ctx.psc.vertices[t[1]];
      const Point3& c = ctx.psc.vertices[t[2]];
      const Point3 samples[2] = {a, {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}};
      for (const auto& s : samples) input_to_mesh = std::max(input_to_mesh, mesh_patch.distance(s));
    }
    const double h = std::max(mesh_to_input, input_to_mesh) / diag;
    worst = std::max(worst, h);
    per_patch.push_back({{"element", patch_name(static_cast<int>(p))}, {"hausdorff_rel", h},
                         {"mesh_to_input_rel", mesh_to_input / diag}, {"input_to_mesh_rel", input_to_mesh / diag}});
    if (th.max_hausdorff_rel > 0 && h > th.max_hausdorff_rel)
      add_finding(r, ctx, "hausdorff-above-threshold", patch_name(static_cast<int>(p)), {},
                  "the mesh of " + patch_name(static_cast<int>(p)) + " is " + std::to_string(h) + " diagonals from the input patch");
  }

  r.figures = {{"tets", static_cast<double>(radius_edge.values.size())},
               {"max_radius_edge", radius_edge.max()},
               {"min_dihedral_deg", dihedral.min()},
               {"median_dihedral_deg", dihedral.median()},
               {"share_tets_below_5deg", tet_min_dihedral.share_below(5)},
               {"share_tets_below_10deg", tet_min_dihedral.share_below(10)},
               {"max_dihedral_deg", dihedral.max()},
               {"min_triangle_angle_deg", tri_angle.min()},
               {"max_hausdorff_rel", worst}};
  r.details["radius_edge"] = radius_edge.summary(0, 5, 20);
  r.details["dihedral_deg"] = dihedral.summary(0, 180, 18);
  // One-degree bins of each tetrahedron's smallest dihedral angle (at most
  // 70.53, the regular tetrahedron's): the sliver tail a solver cares about.
  r.details["tet_min_dihedral_deg"] = tet_min_dihedral.summary(0, 90, 90);
  r.details["triangle_angle_deg"] = tri_angle.summary(0, 180, 18);
  r.details["hausdorff"] = per_patch;
  r.notes.push_back("quality is informational: it fails only on thresholds the caller sets");
  return r;
}

}  // namespace delpsc
