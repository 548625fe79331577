#include "mesher/ball_normals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "mesher/ball_topology.h"
#include "psc/geometry.h"

namespace delpsc::mesher {
namespace {

std::optional<Point3> unit_normal(const Point3& a, const Point3& b, const Point3& c) {
  const Point3 n = triangle_normal(a, b, c);
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0)) return std::nullopt;
  return Point3{n[0] / len, n[1] / len, n[2] / len};
}

double angle_between(const Point3& m, const Point3& n, bool oriented) {
  double d = m[0] * n[0] + m[1] * n[1] + m[2] * n[2];
  if (!oriented) d = std::abs(d);
  return std::acos(std::clamp(d, -1.0, 1.0));
}

}  // namespace

double patch_normal_variation(const Psc& psc, int patch, const Point3& c, double R, const PatchBoxes* boxes) {
  const Patch& p = psc.patches[patch];
  const auto& V = psc.vertices;
  const bool oriented = p.volumes[0] >= 0 || p.volumes[1] >= 0;
  // c comes from arc length along a polyline, so it lies on the triangles
  // at c up to rounding; the ball's own radius sets the scale.
  const double tolerance = 1e-9 * R;
  struct Met {
    Point3 normal;
    const std::array<int, 3>* tri;
  };
  std::vector<Met> met;
  std::vector<int> at_c;  // the vertices of the triangles at c
  double nearest = std::numeric_limits<double>::infinity();
  const std::array<int, 3>* nearest_tri = nullptr;
  std::vector<int> near;
  if (boxes) {
    boxes->near(patch, c, R, near);
  } else {
    near.resize(p.triangles.size());
    for (size_t t = 0; t < near.size(); ++t) near[t] = static_cast<int>(t);
  }
  for (int i : near) {
    const auto& t = p.triangles[i];
    const double d = point_triangle_distance(c, V[t[0]], V[t[1]], V[t[2]]);
    if (!(d < R)) continue;
    if (d <= tolerance) at_c.insert(at_c.end(), t.begin(), t.end());
    if (d < nearest) nearest = d, nearest_tri = &t;
    if (const auto n = unit_normal(V[t[0]], V[t[1]], V[t[2]])) met.push_back({*n, &t});
  }
  if (met.empty()) return 0;
  if (at_c.empty()) at_c.assign(nearest_tri->begin(), nearest_tri->end());
  std::sort(at_c.begin(), at_c.end());
  std::vector<Point3> star;
  for (const Met& m : met)
    if (std::any_of(m.tri->begin(), m.tri->end(), [&](int v) { return std::binary_search(at_c.begin(), at_c.end(), v); }))
      star.push_back(m.normal);
  if (star.empty()) return 0;  // only degenerate triangles at c
  double worst = 0;
  for (const Met& m : met) {
    double best = std::numeric_limits<double>::infinity();
    for (const Point3& s : star) best = std::min(best, angle_between(m.normal, s, oriented));
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace delpsc::mesher
