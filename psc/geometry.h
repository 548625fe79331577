// Small floating-point geometry on Point3 shared by the modules (no CGAL:
// where a decision must be exact, use CGAL's predicates instead).
#pragma once

#include <cmath>

#include "psc/psc.h"

namespace delpsc {

// Six times the signed volume of tetrahedron (a, b, c, d): positive when d
// lies on the side of plane (a, b, c) that its right-hand normal points to.
inline double orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// The right-hand normal of triangle (a, b, c), twice its area long.
inline Point3 triangle_normal(const Point3& a, const Point3& b, const Point3& c) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

// Area of triangle (a, b, c).
inline double triangle_area(const Point3& a, const Point3& b, const Point3& c) {
  const Point3 n = triangle_normal(a, b, c);
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

}  // namespace delpsc
