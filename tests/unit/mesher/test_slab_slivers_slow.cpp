// Slivers across a slab (label slow: about 110k vertices): in the 1-degree
// wedge (corpus run wedge-1deg/coarse) the volume 0.017 from the spine is
// 0.0003 thick, thinner than the samples' spacing, and both faces are
// sampled alike; two mirrored pairs of samples made tets of 0.65 degrees
// that no pump, move or volume point could remove with the surface kept.
// A surface point on one side breaks the mirror: the worst tets left are
// the input's own 1-degree angle at the spine, and verify (tbp included)
// still certifies the mesh.
#include <gtest/gtest.h>

#include "generators/generators.h"
#include "mesher/delpsc_mesher.h"
#include "mesher_test_helpers.h"
#include "verify_checks.h"

namespace delpsc::testing {
namespace {

TEST(SlabSlivers, TheOneDegreeWedgeKeepsItsInputAngleAsItsWorst) {
  const Psc wedge = generate_psc("wedge", 1, {{"angle_deg", 1}, {"flap", 0}});
  MeshParameters p;
  p.criteria.lambda_rel = 0.08;
  const MeshResult r = mesh_psc(wedge, p);
  ASSERT_EQ(r.status, MeshStatus::Ok) << r.message;
  EXPECT_GT(r.stats.surface_sliver_points, 0);
  EXPECT_GE(min_dihedral(r.mesh), 1.0 - 1e-6);
  expect_checks_pass(wedge, r.mesh, {"tbp", "topology"});
}

}  // namespace
}  // namespace delpsc::testing
