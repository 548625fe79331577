// A small stratified mesh for the readers' and writers' tests: two
// tetrahedra sharing a face, with its boundary as patch triangles, one curve
// edge and a corner, so that every cell kind appears once.
#pragma once

#include "psc/stratified_mesh.h"

namespace delpsc::testing {

inline StratifiedMesh small_mesh() {
  StratifiedMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.3, 0.3, -1.0 / 3.0}};
  m.weights = {0.25, 0.125, 0, 0, 0};
  m.point_dimension = {0, 1, 2, 2, 3};
  m.corners = {{0, 0}};
  m.edges = {{{0, 1}, 0}};
  m.triangles = {{{0, 1, 3}, 2}, {{1, 2, 3}, 1}};
  m.tets = {{{0, 1, 2, 3}, 0}, {{0, 2, 1, 4}, 0}};
  return m;
}

}  // namespace delpsc::testing
