// Topology of a triangle set: components, Euler characteristic,
// orientability and boundary loops per component. Used for the input patches
// and their meshes alike, so the comparison is like with like.
#pragma once

#include <array>
#include <vector>

namespace delpsc {

struct SurfaceComponent {
  int vertices = 0, edges = 0, triangles = 0;
  int euler = 0;
  bool manifold = true;    // every edge in at most two triangles
  bool orientable = true;  // meaningful when manifold
  int boundary_loops = 0;  // components of the boundary-edge graph
};

// Components ordered by their smallest vertex id.
std::vector<SurfaceComponent> analyze_surface(const std::vector<std::array<int, 3>>& triangles);

}  // namespace delpsc
