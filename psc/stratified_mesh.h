// The stratified mesh (shared/psc-format.md §2): for every input element of
// dimension i, the complex Skl_i S|sigma. Plain data, no CGAL, no VTK.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "psc/psc.h"

namespace delpsc {

struct StratifiedMesh {
  struct CornerCell { int vertex; int corner; };
  struct Edge { std::array<int, 2> v; int curve; };
  struct Triangle { std::array<int, 3> v; int patch; };
  struct Tetra { std::array<int, 4> v; int volume; };

  std::vector<Point3> points;
  // Per point: the protecting-ball radius (0 for an unweighted point), and
  // the dimension of the lowest-dimensional input element it lies on (-1
  // when unknown, as in a foreign Medit file).
  std::vector<double> weights;
  std::vector<int> point_dimension;

  std::vector<CornerCell> corners;
  std::vector<Edge> edges;          // Skl_1 of each curve
  std::vector<Triangle> triangles;  // Skl_2 of each patch
  std::vector<Tetra> tets;          // Skl_3 of each volume

  // False when the file carried no weights (Medit): tbp cannot be judged.
  bool has_weights = true;
  // False when element labels are not this project's (a foreign .mesh):
  // a checker must assign cells to elements by geometry.
  bool labels_trusted = true;
  // What the reader read but does not use ("Normals: 120 records skipped").
  std::vector<std::string> reader_notes;
};

}  // namespace delpsc
