// Hand-made PSCs for the mesher's tests (the generators come later).
#pragma once

#include <cmath>
#include <map>
#include <vector>

#include "psc/psc.h"

namespace delpsc::testing {

// A closed polyhedron: every (convex, outward counter-clockwise) face is a
// patch, every edge a curve, every vertex a corner; one volume inside.
inline Psc polyhedron_psc(const std::vector<Point3>& vertices,
                          const std::vector<std::vector<int>>& faces, const std::string& name) {
  Psc psc;
  psc.name = name;
  psc.vertices = vertices;
  for (size_t i = 0; i < vertices.size(); ++i) psc.corners.push_back(static_cast<int>(i));
  std::map<std::pair<int, int>, int> curve_of;
  for (const auto& f : faces) {
    Patch p;
    for (size_t i = 1; i + 1 < f.size(); ++i) p.triangles.push_back({f[0], f[i], f[i + 1]});
    p.volumes = {-1, 0};
    psc.patches.push_back(p);
    for (size_t i = 0; i < f.size(); ++i) {
      int a = f[i], b = f[(i + 1) % f.size()];
      if (a > b) std::swap(a, b);
      if (!curve_of.count({a, b})) {
        curve_of[{a, b}] = static_cast<int>(psc.curves.size());
        psc.curves.push_back(Curve{{a, b}, false});
      }
    }
  }
  psc.volumes.push_back(Volume{"solid"});
  return psc;
}

inline Psc unit_cube() {
  return polyhedron_psc({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                        {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}},
                        "unit-cube");
}

inline Psc tetrahedron() {
  return polyhedron_psc({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                        {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, "tetrahedron");
}

// A prism whose cross-section is an isosceles triangle with apex angle
// `degrees` at the edge along z: two patches meet there at that angle.
inline Psc wedge(double degrees) {
  const double a = degrees * M_PI / 180.0;
  const double h = 0.5 * a;
  const Point3 p0{0, 0, 0}, p1{std::cos(h), std::sin(h), 0}, p2{std::cos(h), -std::sin(h), 0};
  std::vector<Point3> v{p0, p1, p2, {0, 0, 0.5}, {p1[0], p1[1], 0.5}, {p2[0], p2[1], 0.5}};
  return polyhedron_psc(v, {{0, 1, 2}, {3, 5, 4}, {0, 2, 5, 3}, {2, 1, 4, 5}, {1, 0, 3, 4}},
                        "wedge-" + std::to_string(degrees));
}

}  // namespace delpsc::testing
