// Slivers flat on the surface get surface points: on rotor_small at
// lambda_rel 0.08 (corpus run rotor_small/coarse) the worst tetrahedron
// was two curve balls and two samples of one patch folding over it at a
// reflex curve (0.97 degrees), its facets below a fifth of lambda; next to
// a ball the floor is the ball's radius, so they are refined, and verify
// (tbp included) still certifies the result.
#include <fstream>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "mesher/delpsc_mesher.h"
#include "mesher_test_helpers.h"
#include "psc/import_surface.h"
#include "verify_checks.h"

namespace delpsc::testing {
namespace {

TEST(SurfaceSlivers, AFoldAtACurveIsRefinedBelowAFifthOfLambda) {
  const std::string path = std::string(DELPSC_CGAL_DATA) + "/rotor_small.off";
  if (!std::ifstream(path)) GTEST_SKIP() << "run scripts/setup.sh for " << path;
  const Psc psc = load_psc(path);
  MeshParameters p;
  p.criteria.lambda_rel = 0.08;
  const MeshResult r = mesh_psc(psc, p);
  ASSERT_EQ(r.status, MeshStatus::Ok) << r.message;
  EXPECT_GT(r.stats.surface_sliver_points, 0);
  EXPECT_GT(min_dihedral(r.mesh), 1.0);
  expect_checks_pass(psc, r.mesh, {"tbp", "topology"});
}

}  // namespace
}  // namespace delpsc::testing
