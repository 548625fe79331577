#include "psc/geometry.h"
#include "fixtures.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace delpsc::testing {
namespace {

}  // namespace

int cube_vertex(const Psc& cube, int n, int i, int j, int k) {
  for (size_t v = 0; v < cube.vertices.size(); ++v) {
    const auto& p = cube.vertices[v];
    if (std::lround(p[0] * n) == i && std::lround(p[1] * n) == j && std::lround(p[2] * n) == k) return static_cast<int>(v);
  }
  return -1;
}

Case make_cube(int n) {
  Case c;
  Psc& psc = c.psc;
  psc.name = "cube";
  std::map<std::array<int, 3>, int> index;
  auto vid = [&](int i, int j, int k) {
    const std::array<int, 3> key{i, j, k};
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const int id = static_cast<int>(psc.vertices.size());
    psc.vertices.push_back({static_cast<double>(i) / n, static_cast<double>(j) / n, static_cast<double>(k) / n});
    index[key] = id;
    return id;
  };
  // Corners first, in binary order.
  for (int b = 0; b < 8; ++b) psc.corners.push_back(vid((b & 1) * n, ((b >> 1) & 1) * n, ((b >> 2) & 1) * n));
  // Curves: the 12 cube edges, from the lower corner to the upper one.
  for (int axis = 0; axis < 3; ++axis)
    for (int s = 0; s < 2; ++s)
      for (int t = 0; t < 2; ++t) {
        Curve curve;
        for (int x = 0; x <= n; ++x) {
          std::array<int, 3> g{};
          g[axis] = x;
          g[(axis + 1) % 3] = s * n;
          g[(axis + 2) % 3] = t * n;
          curve.vertices.push_back(vid(g[0], g[1], g[2]));
        }
        psc.curves.push_back(curve);
      }
  // Patches: faces x=0, x=1, y=0, y=1, z=0, z=1, outward oriented.
  const Point3 center{0.5, 0.5, 0.5};
  for (int axis = 0; axis < 3; ++axis)
    for (int s = 0; s < 2; ++s) {
      Patch patch;
      patch.volumes = {-1, 0};
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto g = [&](int a, int b) {
            std::array<int, 3> q{};
            q[axis] = s * n;
            q[(axis + 1) % 3] = a;
            q[(axis + 2) % 3] = b;
            return vid(q[0], q[1], q[2]);
          };
          std::array<int, 3> t1{g(i, j), g(i + 1, j), g(i + 1, j + 1)};
          std::array<int, 3> t2{g(i, j), g(i + 1, j + 1), g(i, j + 1)};
          for (auto* t : {&t1, &t2}) {
            // Outward: the center is behind the triangle.
            if (orient3d(psc.vertices[(*t)[0]], psc.vertices[(*t)[1]], psc.vertices[(*t)[2]], center) > 0) std::swap((*t)[1], (*t)[2]);
            patch.triangles.push_back(*t);
          }
        }
      psc.patches.push_back(patch);
    }
  psc.volumes.push_back({"solid"});

  StratifiedMesh& m = c.mesh;
  m.points = psc.vertices;
  m.points.push_back(center);
  const int ci = static_cast<int>(m.points.size()) - 1;
  m.weights.assign(m.points.size(), 0.0);
  m.point_dimension.assign(m.points.size(), 2);
  for (const auto& curve : psc.curves)
    for (int v : curve.vertices) m.point_dimension[v] = 1;
  for (int v : psc.corners) m.point_dimension[v] = 0;
  m.point_dimension[ci] = 3;
  for (size_t k = 0; k < psc.corners.size(); ++k) m.corners.push_back({psc.corners[k], static_cast<int>(k)});
  for (size_t cv = 0; cv < psc.curves.size(); ++cv)
    for (size_t i = 0; i + 1 < psc.curves[cv].vertices.size(); ++i)
      m.edges.push_back({{psc.curves[cv].vertices[i], psc.curves[cv].vertices[i + 1]}, static_cast<int>(cv)});
  for (size_t p = 0; p < psc.patches.size(); ++p)
    for (const auto& t : psc.patches[p].triangles) {
      m.triangles.push_back({t, static_cast<int>(p)});
      // (t0, t1, t2, center) is negative for an outward t; swap for a positive tet.
      m.tets.push_back({{t[0], t[2], t[1], ci}, 0});
    }
  return c;
}

int icosphere_vertices(int level) { return 10 * (1 << (2 * level)) + 2; }

Psc make_blob(int level, const std::function<double(double, double, double)>& radius, std::array<double, 3> scale) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Point3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                       {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                                       {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  auto normalize = [](Point3 p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return Point3{p[0] / l, p[1] / l, p[2] / l};
  };
  for (auto& p : v) p = normalize(p);
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(normalize({(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2}));
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& tr : f) {
      const int a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]), c = midpoint(tr[2], tr[0]);
      g.push_back({tr[0], a, c});
      g.push_back({tr[1], b, a});
      g.push_back({tr[2], c, b});
      g.push_back({a, b, c});
    }
    f = g;
  }
  Psc psc;
  psc.name = "blob";
  for (auto p : v) {
    const double r = radius(p[0], p[1], p[2]);
    psc.vertices.push_back({p[0] * r * scale[0], p[1] * r * scale[1], p[2] * r * scale[2]});
  }
  Patch patch;
  patch.triangles = f;  // outward (the icosahedron's faces are counter-clockwise seen from outside)
  patch.volumes = {-1, 0};
  psc.patches.push_back(patch);
  psc.volumes.push_back({"inside"});
  return psc;
}

}  // namespace delpsc::testing
