// The exact power-diagram predicates behind tbp: walk steps and Voronoi
// edges against triangles, on configurations whose answers are known,
// including exact ties that doubles would decide at random.
#include <gtest/gtest.h>

#include "verify/power_predicates.h"

namespace delpsc {
namespace {

// Sites 0, 2 on the x axis: the bisector is x = 1 (weights shift it).
TEST(PowerPredicates, WalkStepLeavesThroughTheFirstBisector) {
  const PowerSite cur{0, 0, 0, 0};
  const std::vector<PowerSite> others = {{4, 0, 0, 0}, {2, 0, 0, 0}, {0, 5, 0, 0}};
  int ties = 0;
  EXPECT_EQ(power_walk_step(cur, others, {0.1, 0, 0}, {3, 0, 0}, &ties), 1);  // x = 1 before x = 2
  EXPECT_EQ(power_walk_step(cur, others, {0.1, 0, 0}, {0.9, 0, 0}, &ties), -1);
  // Weight 3 on the site at x = 2 moves the bisector to x = 0.25.
  const std::vector<PowerSite> weighted = {{2, 0, 0, 3}};
  EXPECT_EQ(power_walk_step(cur, weighted, {0.1, 0, 0}, {0.3, 0, 0}, &ties), 0);
  EXPECT_EQ(power_walk_step(cur, weighted, {0.1, 0, 0}, {0.2, 0, 0}, &ties), -1);
  EXPECT_EQ(ties, 0);
  // Through the Voronoi edge of three sites: an exact tie, lowest index wins.
  const std::vector<PowerSite> two = {{0, 2, 0, 0}, {2, 0, 0, 0}};
  EXPECT_EQ(power_walk_step(cur, two, {0, 0, 0}, {3, 3, 0}, &ties), 0);
  EXPECT_EQ(ties, 1);
  // b exactly on the bisector counts as inside.
  EXPECT_EQ(power_walk_step(cur, two, {0, 0, 0}, {1, 0, 0.5}, &ties), -1);
}

// Sites at (0,0,0), (2,0,0), (0,2,0): their Voronoi edge is the line
// x = y = 1, cut by the apices (1,1,+-4) at z = +-1.75 (2 + z^2 = (z - 4)^2).
TEST(PowerPredicates, VoronoiEdgeAgainstTriangles) {
  const PowerSite p{0, 0, 0, 0}, q{2, 0, 0, 0}, r{0, 2, 0, 0}, up{1, 1, 4, 0}, down{1, 1, -4, 0};
  using X = EdgeTriangleCrossing;
  const PowerSite* lower = &down;
  auto kind = [&](const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c) {
    return voronoi_edge_meets_triangle(p, q, r, up, lower, a, b, c).kind;
  };
  EXPECT_EQ(kind({0, 0, 0}, {3, 0, 0}, {0, 3, 0}), X::Hit);
  EXPECT_EQ(kind({0, 0, 0}, {1.5, 0, 0}, {0, 1.5, 0}), X::Miss);           // stops short of (1,1)
  EXPECT_EQ(kind({0, 0, 0}, {2, 0, 0}, {0, 2, 0}), X::Boundary);           // (1,1) on its edge
  EXPECT_EQ(kind({0, 0, 1.7}, {3, 0, 1.7}, {0, 3, 1.7}), X::Hit);         // below the upper end
  EXPECT_EQ(kind({0, 0, 1.8}, {3, 0, 1.8}, {0, 3, 1.8}), X::Miss);        // above it
  EXPECT_EQ(kind({0, 0, -3}, {3, 0, -3}, {0, 3, -3}), X::Miss);           // below the lower end
  lower = nullptr;
  EXPECT_EQ(kind({0, 0, -3}, {3, 0, -3}, {0, 3, -3}), X::Hit);  // a ray goes on
  lower = &down;
  EXPECT_EQ(kind({0, 0, 0}, {3, 0, 0}, {0, 0, 3}), X::Miss);              // parallel to the line
  const auto hit = voronoi_edge_meets_triangle(p, q, r, up, &down, {0, 0, 0.5}, {3, 0, 0.5}, {0, 3, 0.5});
  EXPECT_DOUBLE_EQ(hit.x[0], 1.0);
  EXPECT_DOUBLE_EQ(hit.x[1], 1.0);
  EXPECT_DOUBLE_EQ(hit.x[2], 0.5);
}

}  // namespace
}  // namespace delpsc
