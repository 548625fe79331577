// Cone apexes: the size bound shrinks towards a corner no curve passes
// through, so the narrowing patch is sampled all the way to its apex.
#include <gtest/gtest.h>

#include <cmath>

#include "generators/generators.h"
#include "mesher/apex_sizing.h"
#include "mesher_test_helpers.h"
#include "psc/incidence.h"

namespace delpsc::mesher {
namespace {

TEST(ApexSizing, HalfAngleOfAConeAndItsBound) {
  for (double deg : {5.0, 20.0}) {
    const Psc cone = generate_psc("cone", 1, {{"half_angle_deg", deg}});
    const Incidences inc = derive_incidences(cone);
    const auto apexes = find_apexes(cone, inc, 1.0);
    ASSERT_EQ(apexes.size(), 1u) << "one corner without curves: the apex";
    EXPECT_NEAR(apexes[0].slope, std::sin(deg * M_PI / 180), 0.02 * std::sin(deg * M_PI / 180)) << deg;
    const Point3 a = apexes[0].at;
    const Point3 x{a[0] + 0.1, a[1], a[2]};
    EXPECT_NEAR(apex_size_bound(apexes, x, 1.0), 0.1 * apexes[0].slope, 1e-12);
    EXPECT_EQ(apex_size_bound(apexes, x, 1e-4), 1e-4) << "never above lambda";
  }
  // Corners on curves (a cube's) are no apexes.
  const Psc cube = generate_psc("box", 1);
  EXPECT_TRUE(find_apexes(cube, derive_incidences(cube)).empty());
}

// The apex corner is a vertex of the side patch's mesh, which is a disk (the
// fine corpus case cone-5deg left the apex out and the patch an annulus).
TEST(ApexSizing, ThinConeIsMeshedUpToItsApex) {
  const Psc cone = generate_psc("cone", 1, {{"half_angle_deg", 5}});
  const MeshResult r = testing::run(cone, 0.03, false);
  testing::expect_t1_t2(cone, r);
  int apex = -1;
  for (const auto& c : r.mesh.corners) apex = c.vertex;
  ASSERT_GE(apex, 0);
  int side = -1;
  for (size_t p = 0; p < cone.patches.size(); ++p)
    if (std::any_of(cone.patches[p].triangles.begin(), cone.patches[p].triangles.end(), [&](const auto& t) {
          return t[0] == cone.corners[0] || t[1] == cone.corners[0] || t[2] == cone.corners[0];
        }))
      side = static_cast<int>(p);
  ASSERT_GE(side, 0);
  int at_apex = 0;
  for (const auto& t : r.mesh.triangles)
    if (t.patch == side && (t.v[0] == apex || t.v[1] == apex || t.v[2] == apex)) ++at_apex;
  EXPECT_GE(at_apex, 3) << "the apex has an umbrella in the side patch";
  EXPECT_EQ(testing::patch_euler(r.mesh, side), 1) << "the side patch is a disk";
}

// A feature finer than the ball floor: the run stops, and the message names
// the element, the ball's size and why it had to shrink (issue 13, item 4).
TEST(ProtectionFloor, MessageNamesTheFeatureAndItsSize) {
  const Psc slab = generate_psc("thin-slab", 1, {{"thickness", 0.001}, {"rotate", 0}});
  MeshParameters p;
  p.criteria.lambda_rel = 0.05;
  p.protection.floor_rel = 0.01;  // ten times the slab's thickness
  const MeshResult r = mesh_psc(slab, p);
  ASSERT_EQ(r.status, MeshStatus::BudgetExhausted);
  EXPECT_NE(r.message.find("would shrink below the floor radius"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("a protecting ball on curve:"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(" of radius "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("of the diagonal"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("needs a smaller ball"), std::string::npos) << "why: " << r.message;
}

}  // namespace
}  // namespace delpsc::mesher
