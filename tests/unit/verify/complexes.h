// Small triangulations with known topology, for the homology tests: grid
// surfaces with their sides identified (torus, Klein bottle, annulus,
// Moebius band), the boundary of a tetrahedron, a solid torus of prisms.
#pragma once

#include <array>
#include <vector>

namespace delpsc::testing {

// nx columns around (x wraps, optionally with a flip of y), ny rows; y wraps
// when wrap_y (then rows are 0..ny-1), else rows 0..ny.
inline std::vector<std::array<int, 3>> grid_surface(int nx, int ny, bool flip, bool wrap_y) {
  const int rows = wrap_y ? ny : ny + 1;
  auto id = [&](int i, int j) {
    if (wrap_y) j = ((j % ny) + ny) % ny;
    if (i >= nx) {
      i -= nx;
      if (flip) j = wrap_y ? (ny - j) % ny : ny - j;
    }
    return i * rows + j;
  };
  std::vector<std::array<int, 3>> t;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      t.push_back({a, b, c});
      t.push_back({a, c, d});
    }
  return t;
}

inline std::vector<std::array<int, 3>> sphere_surface() { return {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}; }
inline std::vector<std::array<int, 3>> torus_surface() { return grid_surface(6, 4, false, true); }
inline std::vector<std::array<int, 3>> klein_surface() { return grid_surface(6, 4, true, true); }
inline std::vector<std::array<int, 3>> annulus_surface() { return grid_surface(6, 2, false, false); }
inline std::vector<std::array<int, 3>> moebius_surface() { return grid_surface(6, 2, true, false); }

// A triangle times a circle of n prisms, each cut into three tetrahedra.
inline std::vector<std::array<int, 4>> solid_torus(int n = 5) {
  std::vector<std::array<int, 4>> t;
  auto v = [&](int ring, int k) { return (ring % n) * 3 + k; };
  for (int r = 0; r < n; ++r) {
    const int a0 = v(r, 0), b0 = v(r, 1), c0 = v(r, 2), a1 = v(r + 1, 0), b1 = v(r + 1, 1), c1 = v(r + 1, 2);
    t.push_back({a0, b0, c0, c1});
    t.push_back({a0, b0, b1, c1});
    t.push_back({a0, a1, b1, c1});
  }
  return t;
}

}  // namespace delpsc::testing
