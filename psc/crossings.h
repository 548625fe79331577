// Internal: pairs of input triangles that cross each other (CGAL AABB boxes
// and exact predicates). Used by validate(); not part of the public API.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "psc/psc.h"

namespace delpsc {

struct TriangleRef {
  int patch;
  int triangle;
};

// Pairs (a, b), a before b in the input order, of triangles that intersect
// other than in their shared vertices or shared edge. At most max_pairs.
std::vector<std::pair<TriangleRef, TriangleRef>> find_crossing_triangles(const Psc& psc,
                                                                         int max_pairs);

}  // namespace delpsc
