// Hand-made PSCs for the mesher's tests (the generators come later).
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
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

// A face of face_psc: a planar convex polygon, the volumes on its two sides,
// and a point inside the back volume (the polygon is oriented away from it).
struct Face {
  std::vector<int> polygon;
  int front = -1, back = -1;
  Point3 back_point{0, 0, 0};
};

// Every face a patch, every polygon edge a curve, every vertex a corner.
inline Psc face_psc(const std::vector<Point3>& v, const std::vector<Face>& faces, int volumes,
                    const std::string& name) {
  Psc psc;
  psc.name = name;
  psc.vertices = v;
  for (size_t i = 0; i < v.size(); ++i) psc.corners.push_back(static_cast<int>(i));
  std::map<std::pair<int, int>, int> curve_of;
  for (const Face& f : faces) {
    std::vector<int> poly = f.polygon;
    const Point3 &a = v[poly[0]], &b = v[poly[1]], &c = v[poly[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double d[3] = {a[0] - f.back_point[0], a[1] - f.back_point[1], a[2] - f.back_point[2]};
    if (f.back >= 0 && n[0] * d[0] + n[1] * d[1] + n[2] * d[2] < 0) std::reverse(poly.begin(), poly.end());
    Patch p;
    for (size_t i = 1; i + 1 < poly.size(); ++i) p.triangles.push_back({poly[0], poly[i], poly[i + 1]});
    p.volumes = {f.front, f.back};
    psc.patches.push_back(p);
    for (size_t i = 0; i < poly.size(); ++i) {
      int x = poly[i], y = poly[(i + 1) % poly.size()];
      if (x > y) std::swap(x, y);
      if (!curve_of.count({x, y})) {
        curve_of[{x, y}] = static_cast<int>(psc.curves.size());
        psc.curves.push_back(Curve{{x, y}, false});
      }
    }
  }
  for (int i = 0; i < volumes; ++i) psc.volumes.push_back(Volume{"volume" + std::to_string(i)});
  return psc;
}

// Two unit cubes side by side sharing the wall x = 1: two volumes, one
// patch between them.
inline Psc two_cubes() {
  std::vector<Point3> v;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) v.push_back({double(x), double(y), double(z)});
  auto id = [](int x, int y, int z) { return x * 4 + y * 2 + z; };
  std::vector<Face> f;
  for (int c = 0; c < 2; ++c) {
    const Point3 in{c + 0.5, 0.5, 0.5};
    f.push_back({{id(c, 0, 0), id(c + 1, 0, 0), id(c + 1, 1, 0), id(c, 1, 0)}, -1, c, in});  // z = 0
    f.push_back({{id(c, 0, 1), id(c + 1, 0, 1), id(c + 1, 1, 1), id(c, 1, 1)}, -1, c, in});  // z = 1
    f.push_back({{id(c, 0, 0), id(c + 1, 0, 0), id(c + 1, 0, 1), id(c, 0, 1)}, -1, c, in});  // y = 0
    f.push_back({{id(c, 1, 0), id(c + 1, 1, 0), id(c + 1, 1, 1), id(c, 1, 1)}, -1, c, in});  // y = 1
  }
  f.push_back({{id(0, 0, 0), id(0, 1, 0), id(0, 1, 1), id(0, 0, 1)}, -1, 0, {0.5, 0.5, 0.5}});
  f.push_back({{id(2, 0, 0), id(2, 1, 0), id(2, 1, 1), id(2, 0, 1)}, -1, 1, {1.5, 0.5, 0.5}});
  f.push_back({{id(1, 0, 0), id(1, 1, 0), id(1, 1, 1), id(1, 0, 1)}, 1, 0, {0.5, 0.5, 0.5}});  // the wall
  return face_psc(v, f, 2, "two-cubes");
}

// Three square pages on one spine (a non-manifold curve), no volume.
inline Psc book() {
  std::vector<Point3> v{{0, 0, 0}, {0, 0, 1}};
  std::vector<Face> f;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * M_PI * k / 3 + 0.3;
    v.push_back({std::cos(a), std::sin(a), 0});
    v.push_back({std::cos(a), std::sin(a), 1});
    const int b = 2 + 2 * k;
    f.push_back({{0, b, b + 1, 1}, -1, -1, {0, 0, 0}});
  }
  return face_psc(v, f, 0, "book");
}

// A torus (radii R, r) as one patch without boundary around one volume.
inline Psc torus(double R = 1.0, double r = 0.35, int nu = 32, int nv = 16) {
  Psc psc;
  psc.name = "torus";
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      psc.vertices.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  Patch p;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      // d/du x d/dv points outward.
      p.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      p.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  p.volumes = {-1, 0};
  psc.patches.push_back(p);
  psc.volumes.push_back(Volume{"solid torus"});
  return psc;
}

}  // namespace delpsc::testing
