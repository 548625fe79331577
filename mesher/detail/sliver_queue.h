// The queue of tetrahedra below the sliver bound, worst first (ties by
// vertex ids: a fixed order), shared by relocation and exudation. An item
// keeps its cell handle; it is still the same tetrahedron when the slot is
// in use with the same vertices (Mesher::holds()).
// Private header of mesher/*.cpp.
#pragma once

#include <array>
#include <queue>
#include <tuple>
#include <vector>

#include "mesher/detail/triangulation.h"

namespace delpsc::mesher {

struct SliverItem {
  double angle;
  std::array<int, 4> ids;  // sorted
  CH cell;
};

struct WorstFirst {
  bool operator()(const SliverItem& a, const SliverItem& b) const {
    return std::tie(a.angle, a.ids) > std::tie(b.angle, b.ids);
  }
};

// Mesher::consider_sliver() pushes a labelled cell below `bound`.
struct SliverQueue : std::priority_queue<SliverItem, std::vector<SliverItem>, WorstFirst> {
  explicit SliverQueue(double bound) : bound(bound) {}
  double bound;
};

}  // namespace delpsc::mesher
