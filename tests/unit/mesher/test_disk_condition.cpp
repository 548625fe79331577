#include <gtest/gtest.h>

#include "mesher/disk_condition.h"

using namespace delpsc::mesher;

namespace {

struct World {
  std::vector<VertexTraits> t;
  std::function<const VertexTraits&(int)> traits() const {
    return [this](int q) -> const VertexTraits& { return t[q]; };
  }
};

std::function<bool(int, int)> none() {
  return [](int, int) { return false; };
}

// Vertex 0 in patch 0's interior with a fan of n triangles around it.
std::vector<UmbrellaTriangle> fan(int n, bool closed) {
  std::vector<UmbrellaTriangle> u;
  for (int i = 1; i <= n; ++i) {
    const int j = i == n ? (closed ? 1 : n + 1) : i + 1;
    u.push_back({{i, j}, 0});
  }
  return u;
}

}  // namespace

TEST(DiskCondition, InteriorCycleHolds) {
  World w;
  w.t.assign(8, VertexTraits{{0}, {}, false});
  EXPECT_EQ(disk_condition(0, fan(6, true), w.traits(), none()), DiskVerdict::Holds);
}

TEST(DiskCondition, InteriorPathIsWrong) {
  World w;
  w.t.assign(8, VertexTraits{{0}, {}, false});
  EXPECT_EQ(disk_condition(0, fan(5, false), w.traits(), none()), DiskVerdict::WrongBoundary);
}

TEST(DiskCondition, BoundaryPathHolds) {
  World w;
  w.t.assign(8, VertexTraits{{0}, {}, false});
  w.t[0] = VertexTraits{{0}, {0}, true};
  w.t[1] = w.t[6] = VertexTraits{{0}, {0}, true};
  auto adjacent = [](int a, int b) { return (a == 0 && (b == 1 || b == 6)) || (b == 0 && (a == 1 || a == 6)); };
  EXPECT_EQ(disk_condition(0, fan(5, false), w.traits(), adjacent), DiskVerdict::Holds);
  // Joined to a point of D1 that is not adjacent.
  w.t[3] = VertexTraits{{0}, {0}, true};
  EXPECT_EQ(disk_condition(0, fan(5, false), w.traits(), adjacent), DiskVerdict::NonAdjacentD1);
}

TEST(DiskCondition, ForeignPatchAndVertex) {
  World w;
  w.t.assign(8, VertexTraits{{0}, {}, false});
  auto u = fan(6, true);
  u[2].patch = 1;
  EXPECT_EQ(disk_condition(0, u, w.traits(), none()), DiskVerdict::ForeignPatch);
  w.t[3] = VertexTraits{{1}, {}, false};
  EXPECT_EQ(disk_condition(0, fan(6, true), w.traits(), none()), DiskVerdict::ForeignVertex);
}

TEST(DiskCondition, TwoDisksAreNotADisk) {
  World w;
  w.t.assign(12, VertexTraits{{0}, {}, false});
  auto u = fan(3, true);
  for (auto t : fan(3, true)) u.push_back({{t.link[0] + 4, t.link[1] + 4}, 0});
  EXPECT_EQ(disk_condition(0, u, w.traits(), none()), DiskVerdict::NotDisk);
}

TEST(DiskCondition, EmptyAtCurvePoint) {
  World w;
  w.t.assign(2, VertexTraits{{0, 1}, {0, 1}, true});
  EXPECT_EQ(disk_condition(0, {}, w.traits(), none()), DiskVerdict::Empty);
  // A patch-interior point outside Skl_2 is not checked.
  w.t[0] = VertexTraits{{0}, {}, false};
  EXPECT_EQ(disk_condition(0, {}, w.traits(), none()), DiskVerdict::Holds);
}
