// When Disk Condition repairs at a weighted point make no progress: the ball
// topology test (protection property 3(b) in B(p, 2r)), the fuzz case
// that spent 5000 repairs per rim ball before its ball was refined, and the
// same test applied when the balls are placed.
#include <gtest/gtest.h>

#include <cmath>

#include "generators/generators.h"
#include "holes_case.h"
#include "mesher/ball_topology.h"
#include "mesher/polyline.h"
#include "mesher_test_helpers.h"
#include "psc/incidence.h"

namespace delpsc::mesher {
namespace {

using testing::holes_case;

// The holes case at lambda_rel 0.2, with property 3(b) checked when the
// balls are placed or left to Mesh2Complex (3(a) too: its normal bound
// shrinks the same rim balls, the hole's wall turning round them).
MeshResult mesh_holes(bool topology_at_placement) {
  MeshParameters p;
  p.criteria.lambda_rel = 0.2;
  p.protection.topology_at_placement = topology_at_placement;
  if (!topology_at_placement) p.protection.normal_bound_deg = 0;
  return mesh_psc(holes_case(), p);
}

TEST(BallTopology, Distances) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_DOUBLE_EQ(point_segment_distance({0.5, 2, 0}, a, b), 2);
  EXPECT_DOUBLE_EQ(point_segment_distance({-3, 4, 0}, a, b), 5);
  EXPECT_DOUBLE_EQ(point_triangle_distance({0.2, 0.2, 3}, a, b, c), 3);
  EXPECT_DOUBLE_EQ(point_triangle_distance({2, 0, 0}, a, b, c), 1);
  EXPECT_NEAR(point_triangle_distance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-15);
}

// A ball on a hole's rim reaching across the hole meets the rim in a closed
// curve and the face around the hole in an annulus; a small one meets both
// in an arc and a disk.
TEST(BallTopology, BallAcrossAHole) {
  const Psc psc = holes_case();
  const Incidences inc = derive_incidences(psc);
  const BallTopology topo(psc);
  int rim = -1;
  double rim_radius = 1e300;
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    if (!psc.curves[c].closed) continue;
    Point3 g{0, 0, 0};
    for (int v : psc.curves[c].vertices)
      for (int k = 0; k < 3; ++k) g[k] += psc.vertices[v][k] / psc.curves[c].vertices.size();
    const double r = distance(g, psc.vertices[psc.curves[c].vertices[0]]);
    if (r < rim_radius) rim_radius = r, rim = static_cast<int>(c);
  }
  ASSERT_GE(rim, 0);
  ASSERT_EQ(inc.curve_patches[rim].size(), 2u) << "the face and the hole's wall";
  const Point3 p = psc.vertices[psc.curves[rim].vertices[0]];
  EXPECT_TRUE(topo.curve_is_arc(rim, p, 0.5 * rim_radius));
  EXPECT_FALSE(topo.curve_is_arc(rim, p, 2.2 * rim_radius)) << "the whole rim is inside";
  int disks_small = 0, disks_large = 0;
  for (int s : inc.curve_patches[rim]) {
    disks_small += topo.patch_is_disk(s, p, 0.5 * rim_radius);
    disks_large += topo.patch_is_disk(s, p, 2.2 * rim_radius);
  }
  EXPECT_EQ(disks_small, 2);
  EXPECT_EQ(disks_large, 0) << "the face: an annulus; the wall: a band round the hole";
}

// A curve with the patch on both sides (fandisk has such) is no boundary:
// the ball meets the patch in a disk; cut along the curve, in a half-disk.
TEST(BallTopology, CurveInsideAPatch) {
  Psc psc;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) psc.vertices.push_back({double(x), double(y), 0});
  psc.patches.resize(2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      const int a = 3 * y + x;
      auto& patch = psc.patches[y == 0 ? 0 : 1];
      patch.triangles.push_back({a, a + 1, a + 4});
      patch.triangles.push_back({a, a + 4, a + 3});
    }
  Psc whole = psc;
  whole.patches.resize(1);
  for (const auto& t : psc.patches[1].triangles) whole.patches[0].triangles.push_back(t);
  psc.curves.push_back(Curve{{3, 4, 5}, false});
  whole.curves = psc.curves;
  const Point3 c{1, 1, 0};
  EXPECT_TRUE(BallTopology(whole).patch_is_disk(0, c, 0.9));
  EXPECT_TRUE(BallTopology(psc).patch_is_disk(0, c, 0.9));
  EXPECT_TRUE(BallTopology(psc).patch_is_disk(1, c, 0.9));
  EXPECT_TRUE(BallTopology(psc).curve_is_arc(0, c, 0.9));
  EXPECT_TRUE(BallTopology(psc).curve_is_arc(0, c, 3)) << "an open curve wholly inside is one arc";
  psc.curves.push_back(Curve{{0, 3, 4, 1}, false});  // a U: the ball below meets both legs
  EXPECT_FALSE(BallTopology(psc).curve_is_arc(1, {0.5, -0.2, 0}, 0.75));
  psc.curves.push_back(Curve{{0, 1, 4, 3}, true});
  EXPECT_FALSE(BallTopology(psc).curve_is_arc(2, {0.5, 0.5, 0}, 1)) << "a closed curve wholly inside";
  EXPECT_TRUE(BallTopology(psc).curve_is_arc(2, {0, 0, 0}, 0.5));
}

// A cone's apex is a corner no curve passes through: an interior point of
// the side patch, whose part near the apex is a disk.
TEST(BallTopology, ConeApexIsInside) {
  const Psc cone = generate_psc("cone", 1, {{"half_angle_deg", 5}});
  const BallTopology topo(cone);
  const Point3 apex = cone.vertices[cone.corners[0]];
  for (size_t s = 0; s < cone.patches.size(); ++s) EXPECT_TRUE(topo.patch_is_disk(static_cast<int>(s), apex, 0.05)) << s;
}

// Two rim balls (radius 1.1 times their hole's) failed the Disk Condition
// ("wrong-boundary") for 5000 repairs each before the fixed bound refined
// them: 10129 Disk Condition points, 7878 vertices, 20 s. The no-progress
// test refines them once their umbrellas are finer than the ball (with
// property 3(b) left to Mesh2Complex, as it was before placement checked it).
TEST(DiskProgress, RimBallsAcrossHolesAreRefinedEarly) {
  const Psc psc = holes_case();
  const MeshResult r = mesh_holes(false);
  ASSERT_EQ(r.status, MeshStatus::Ok) << r.message;
  EXPECT_LE(r.stats.rebuilds, 2) << "one refinement per rim ball";
  EXPECT_LT(r.stats.inserted_disk, 500);
  EXPECT_LT(static_cast<long>(r.mesh.points.size()), 1000);
  testing::expect_t1_t2(psc, r);
}

// Property 3(b) at placement: the same rim balls are shrunk before any
// surface point exists, so Mesh2Complex never rebuilds; and every curve
// ball of the output, at twice its radius, meets its curve in one arc and
// each incident patch in a disk. Without it the rim balls are refined later.
TEST(ProtectionTopology, RimBallsAreShrunkAtPlacement) {
  const Psc psc = holes_case();
  const Incidences inc = derive_incidences(psc);
  const BallTopology topo(psc);
  const MeshResult late = mesh_holes(false);
  ASSERT_EQ(late.status, MeshStatus::Ok) << late.message;
  EXPECT_GE(late.stats.rebuilds, 1) << "without the check at placement Mesh2Complex must refine the rim balls";
  const MeshResult r = mesh_holes(true);
  ASSERT_EQ(r.status, MeshStatus::Ok) << r.message;
  EXPECT_EQ(r.stats.rebuilds, 0);
  testing::expect_t1_t2(psc, r);
  const auto balls = testing::curve_balls(r.mesh);
  for (const auto& b : balls) {
    const Point3& c = r.mesh.points[b.v];
    EXPECT_TRUE(topo.curve_is_arc(b.curve, c, 2 * b.radius)) << "vertex " << b.v;
    for (int s : inc.curve_patches[b.curve]) EXPECT_TRUE(topo.patch_is_disk(s, c, 2 * b.radius)) << "vertex " << b.v;
  }
  EXPECT_GT(balls.size(), 50u);
}

}  // namespace
}  // namespace delpsc::mesher
