// The exact power-diagram predicates behind tbp: walk steps and Voronoi
// edges against triangles, on configurations whose answers are known,
// including exact ties, which the perturbation (the input moved by
// (e, e^2, e^3), e -> 0+) decides.
#include <gtest/gtest.h>

#include "verify/power_predicates.h"

namespace delpsc {
namespace {

// Sites 0, 2 on the x axis: the bisector is x = 1 (weights shift it).
TEST(PowerPredicates, WalkStepLeavesThroughTheFirstBisector) {
  const PowerSite cur{0, 0, 0, 0};
  const std::vector<PowerSite> others = {{4, 0, 0, 0}, {2, 0, 0, 0}, {0, 5, 0, 0}};
  PredicateStats stats;
  EXPECT_EQ(power_walk_step(cur, others, {0.1, 0, 0}, {3, 0, 0}, &stats), 1);  // x = 1 before x = 2
  EXPECT_EQ(power_walk_step(cur, others, {0.1, 0, 0}, {0.9, 0, 0}, &stats), -1);
  // Weight 3 on the site at x = 2 moves the bisector to x = 0.25.
  const std::vector<PowerSite> weighted = {{2, 0, 0, 3}};
  EXPECT_EQ(power_walk_step(cur, weighted, {0.1, 0, 0}, {0.3, 0, 0}, &stats), 0);
  EXPECT_EQ(power_walk_step(cur, weighted, {0.1, 0, 0}, {0.2, 0, 0}, &stats), -1);
  EXPECT_EQ(stats.perturbed, 0);
  // Through the Voronoi edge of three sites (bisectors y = 1 and x = 1 meet
  // at (1,1,0)): moved by (e, e^2, e^3) the segment reaches x = 1 at
  // t = (1 - e)/3, before y = 1 at t = (1 - e^2)/3.
  const std::vector<PowerSite> two = {{0, 2, 0, 0}, {2, 0, 0, 0}};
  EXPECT_EQ(power_walk_step(cur, two, {0, 0, 0}, {3, 3, 0}, &stats), 1);
  EXPECT_EQ(stats.perturbed, 1);
  EXPECT_EQ(stats.ties, 0);
  // b exactly on the bisector x = 1: moved, it is past it.
  EXPECT_EQ(power_walk_step(cur, two, {0, 0, 0}, {1, 0, 0.5}, &stats), 1);
  EXPECT_EQ(stats.ties, 0);
}

// A point on a bisector is on the side its move by (e, e^2, e^3) takes it to:
// the first nonzero coordinate of the sites' difference decides.
TEST(PowerPredicates, PointOnABisectorGoesWhereThePerturbationMovesIt) {
  PredicateStats stats;
  const PowerSite c{0, 0, 0, 0};
  EXPECT_EQ(power_side(PowerSite{2, 0, 0, 0}, c, {1, 5, 5}, &stats), -1);   // x + e > 1: u's side
  EXPECT_EQ(power_side(PowerSite{-2, 0, 0, 0}, c, {-1, 5, 5}, &stats), 1);  // x + e > -1: c's side
  EXPECT_EQ(power_side(PowerSite{0, 0, -2, 0}, c, {7, 7, -1}, &stats), 1);   // z + e^3 > -1: c's side
  EXPECT_EQ(power_side(PowerSite{0, 0, -2, 0}, c, {7, 7, -0.5}, &stats), 1);  // no tie: decided as is
  EXPECT_EQ(stats.perturbed, 3);
  EXPECT_EQ(power_side(PowerSite{2, 0, 0, 0}, c, {0.9, 0, 0}, nullptr), 1);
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
  // (1,1) on its edge x + y = 2, which the move takes to x + y = 2 + e + e^2: inside.
  EXPECT_EQ(kind({0, 0, 0}, {2, 0, 0}, {0, 2, 0}), X::Hit);
  EXPECT_TRUE(voronoi_edge_meets_triangle(p, q, r, up, &down, {0, 0, 0}, {2, 0, 0}, {0, 2, 0}).perturbed);
  EXPECT_EQ(kind({2, 0, 0}, {2, 2, 0}, {0, 2, 0}), X::Miss);  // and outside its neighbour across that edge
  EXPECT_EQ(kind({0, 0, 1.7}, {3, 0, 1.7}, {0, 3, 1.7}), X::Hit);         // below the upper end
  EXPECT_EQ(kind({0, 0, 1.8}, {3, 0, 1.8}, {0, 3, 1.8}), X::Miss);        // above it
  EXPECT_EQ(kind({0, 0, -3}, {3, 0, -3}, {0, 3, -3}), X::Miss);           // below the lower end
  lower = nullptr;
  EXPECT_EQ(kind({0, 0, -3}, {3, 0, -3}, {0, 3, -3}), X::Hit);  // a ray goes on
  lower = &down;
  EXPECT_EQ(kind({0, 0, 0}, {3, 0, 0}, {0, 0, 3}), X::Miss);              // parallel to the line
  // The upper end (1,1,1.75) in the plane z = 1.75: moved up by e^3, the plane is past it.
  EXPECT_EQ(kind({0, 0, 1.75}, {3, 0, 1.75}, {0, 3, 1.75}), X::Miss);
  // The edge in the plane x = y (of a triangle there): moved by e - e^2 across it, no crossing.
  EXPECT_EQ(kind({0, 0, -1}, {2, 2, -1}, {1, 1, 5}), X::Miss);
  const auto hit = voronoi_edge_meets_triangle(p, q, r, up, &down, {0, 0, 0.5}, {3, 0, 0.5}, {0, 3, 0.5});
  EXPECT_DOUBLE_EQ(hit.x[0], 1.0);
  EXPECT_DOUBLE_EQ(hit.x[1], 1.0);
  EXPECT_DOUBLE_EQ(hit.x[2], 0.5);
}

// The order of two crossings along the Voronoi edge x = y = 1 of the sites
// above, from its upper end (apex s0 = (1,1,4) above it) downwards.
TEST(PowerPredicates, CrossingsAlongAVoronoiEdgeInOrder) {
  const PowerSite p{0, 0, 0, 0}, q{2, 0, 0, 0}, r{0, 2, 0, 0}, up{1, 1, 4, 0};
  using T = std::array<std::array<double, 3>, 3>;
  const T high{{{0, 0, 0.5}, {3, 0, 0.5}, {0, 3, 0.5}}}, low{{{0, 0, -0.5}, {3, 0, -0.5}, {0, 3, -0.5}}};
  PredicateStats stats;
  EXPECT_LT(compare_along_voronoi_edge(p, q, r, up, high, low, &stats), 0);
  EXPECT_GT(compare_along_voronoi_edge(p, q, r, up, low, high, &stats), 0);
  EXPECT_EQ(stats.perturbed, 0);
  // Both through (1,1,0): z = 0 moves to z = e^3, the plane x - z = 1 to
  // z = x - 1 - e + e^3, which the line meets lower, at z = -e + e^3.
  const T flat{{{0, 0, 0}, {3, 0, 0}, {0, 3, 0}}}, tilted{{{1, 0, 0}, {2, 0, 1}, {1, 5, 0}}};
  EXPECT_LT(compare_along_voronoi_edge(p, q, r, up, flat, tilted, &stats), 0);
  EXPECT_GT(compare_along_voronoi_edge(p, q, r, up, tilted, flat, &stats), 0);
  EXPECT_EQ(stats.perturbed, 2);
}

TEST(PowerPredicates, CollinearPointsExactly) {
  EXPECT_TRUE(points_collinear({0, 0, 0}, {1, 1, 1}, {3, 3, 3}));
  EXPECT_FALSE(points_collinear({0, 0, 0}, {1, 1, 1}, {3, 3, 3.0000000000000004}));
  EXPECT_TRUE(points_collinear({0.1, 0.2, 0.3}, {0.1, 0.2, 0.3}, {5, 6, 7}));
}

// Four samples of a flat face, one a single ulp off its plane y = 1.43...,
// with two weighted curve points: a sliver. Its exact orthocenter (checked
// with rational arithmetic) lies 0.017 above the plane; CGAL's robust
// construction, which only promises a point inside the orthosphere, put it
// 0.032 below, on the wrong side of the patch.
TEST(PowerPredicates, OrthocenterOfASliverIsExact) {
  const double w61 = 0.054897582400320291, w62 = 0.054897582400320249;
  const PowerSite a{0.92566141337848007, 1.4309013659177747, 0.36025673569805777, w61 * w61};
  const PowerSite b{0.92566141337848007, 1.4309013659177747, 0.26798286984898256, w62 * w62};
  const PowerSite c{0.71749228498511075, 1.4309013659177747, 0.42104179676180908, 0};
  const PowerSite d{0.71749228498511075, 1.4309013659177749, 0.20719780878523117, 0};
  const auto o = power_orthocenter(a, b, c, d);
  EXPECT_NEAR(o[0], 0.7919916727744836, 1e-15);
  EXPECT_NEAR(o[1], 1.4483653513993044, 1e-15);
  EXPECT_NEAR(o[2], 0.31411980277352014, 1e-15);
  // Any order of the sites gives the same point.
  const auto o2 = power_orthocenter(d, c, a, b);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(o2[k], o[k], 1e-15);
}

// The line of equal power to the sites of VoronoiEdgeAgainstTriangles is
// x = y = 1; its point nearest (5, -3, 7) is (1, 1, 7).
TEST(PowerPredicates, VoronoiLinePointNearestAPoint) {
  const PowerSite p{0, 0, 0, 0}, q{2, 0, 0, 0}, r{0, 2, 0, 0};
  const auto x = voronoi_line_point(p, q, r, {5, -3, 7});
  EXPECT_DOUBLE_EQ(x[0], 1.0);
  EXPECT_DOUBLE_EQ(x[1], 1.0);
  EXPECT_DOUBLE_EQ(x[2], 7.0);
  // A weight moves the line: with w_p = 1 the bisector of p and q is
  // 2 x . (q - p) = (|q|^2 - 0) - (0 - 1) = 5, so x = y = 1.25.
  const auto y = voronoi_line_point(PowerSite{0, 0, 0, 1}, q, r, {0, 0, 0});
  EXPECT_DOUBLE_EQ(y[0], 1.25);
  EXPECT_DOUBLE_EQ(y[1], 1.25);
  EXPECT_DOUBLE_EQ(y[2], 0.0);
}

}  // namespace
}  // namespace delpsc
