// The weighted Delaunay (regular) triangulation of the mesh's weighted
// vertices, as plain cells. CGAL's Regular_triangulation_3 builds it with
// exact predicates (and its symbolic perturbation at cospherical points); the
// oracle decides everything else itself.
#pragma once

#include <array>
#include <vector>

#include "psc/psc.h"

namespace delpsc::oracle {

struct WeightedDelaunay {
  int dimension = -1;  // 3 when the points span space; otherwise no cells
  // Every cell, finite and infinite, as four point indices; -1 is the vertex
  // at infinity (an infinite cell is a hull facet and that vertex).
  std::vector<std::array<int, 4>> cells;
  std::vector<int> hidden;  // points with no Voronoi cell (covered by the others' power)
};

// Weights are ball radii: the power of x to point i is |x - p_i|^2 - radii[i]^2.
WeightedDelaunay weighted_delaunay(const std::vector<Point3>& points, const std::vector<double>& radii);

}  // namespace delpsc::oracle
