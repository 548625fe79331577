// Shape measures of tetrahedra and triangles for the mesher's own decisions
// (sliver exudation, --facet-angle): plain doubles, no CGAL. verify/check_quality.cpp measures the
// written mesh independently.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "psc/psc.h"

namespace delpsc::mesher {

// The smallest of the six dihedral angles of tetrahedron abcd, in degrees
// (0 for a flat one). At the edge shared by the faces opposite i and j it is
// pi minus the angle between their outward normals.
inline double min_dihedral_deg(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  using V = std::array<double, 3>;
  auto sub = [](const Point3& p, const Point3& q) { return V{p[0] - q[0], p[1] - q[1], p[2] - q[2]}; };
  auto cross = [](const V& u, const V& v) {
    return V{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  };
  auto dot = [](const V& u, const V& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const std::array<const Point3*, 4> p{&a, &b, &c, &d};
  // Normals of the faces opposite each vertex, all pointing away from it.
  std::array<V, 4> n;
  std::array<double, 4> len;
  for (int i = 0; i < 4; ++i) {
    const Point3& x = *p[(i + 1) & 3];
    const Point3& y = *p[(i + 2) & 3];
    const Point3& z = *p[(i + 3) & 3];
    V m = cross(sub(y, x), sub(z, x));
    const double side = dot(m, sub(*p[i], x));
    if (side == 0) return 0;
    if (side > 0) m = {-m[0], -m[1], -m[2]};
    n[i] = m;
    len[i] = std::sqrt(dot(m, m));
  }
  // The smallest angle is at the smallest cosine between outward normals:
  // one acos, not six.
  double cosine = 1;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) cosine = std::min(cosine, dot(n[i], n[j]) / (len[i] * len[j]));
  return 180.0 - std::acos(std::max(cosine, -1.0)) * 180.0 / 3.14159265358979323846;
}

// Six times the signed volume of tetrahedron abcd (positive when d is on
// the side of abc that a right-handed turn a, b, c points to), in doubles:
// for the mesher's guesses only, never for a combinatorial decision.
inline double signed_volume6(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
  return ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
}

// The smallest angle of triangle abc, in degrees (0 for a degenerate one).
inline double min_triangle_angle_deg(const Point3& a, const Point3& b, const Point3& c) {
  auto len2 = [](const Point3& p, const Point3& q) {
    return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
  };
  std::array<double, 3> e{len2(a, b), len2(b, c), len2(c, a)};
  std::sort(e.begin(), e.end());
  // The smallest angle is opposite the shortest edge (law of cosines).
  if (!(e[0] > 0)) return 0;
  const double cosine = std::clamp((e[1] + e[2] - e[0]) / (2 * std::sqrt(e[1] * e[2])), -1.0, 1.0);
  return std::acos(cosine) * 180.0 / 3.14159265358979323846;
}

}  // namespace delpsc::mesher
