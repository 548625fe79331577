// Hand-made PSCs and meshes for the checker tests: a cube whose mesh is its
// own input discretization (every check but tbp passes on it), and blobs
// (deformed spheres) whose vertex subsets are exact samples of the input.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "psc/psc.h"
#include "psc/stratified_mesh.h"
#include "verify/verify.h"

namespace delpsc::testing {

// A check's findings, figures and notes, for assertion messages.
inline std::string describe(const CheckResult& c) {
  std::string s;
  for (const auto& f : c.findings) s += "[" + f.kind + "] " + f.element + ": " + f.message + "\n";
  for (const auto& [k, v] : c.figures) s += k + "=" + std::to_string(v) + " ";
  for (const auto& n : c.notes) s += "\nnote: " + n;
  return s;
}

struct Case {
  Psc psc;
  StratifiedMesh mesh;
};

// [0,1]^3 with an n x n grid on every face: 8 corners, 12 curves, 6 patches
// (outward normals, volumes {-1, 0}), one volume. The mesh reuses the PSC's
// vertices (same indices) plus the cube's center, last, coned to every
// boundary triangle. Weights are 0.
Case make_cube(int n);

// Index of the PSC vertex at grid point (i, j, k) of make_cube(n), or -1.
int cube_vertex(const Psc& cube, int n, int i, int j, int k);

// A closed surface: the icosphere at `level` (the first 12, 42, 162, ...
// vertices are those of the coarser levels), each vertex scaled by
// radius(x, y, z) along its ray and then by `scale` per axis. One patch
// bounding one volume.
Psc make_blob(int level, const std::function<double(double, double, double)>& radius, std::array<double, 3> scale);

// Number of vertices of the icosphere at a level: 10 * 4^level + 2.
int icosphere_vertices(int level);

}  // namespace delpsc::testing
