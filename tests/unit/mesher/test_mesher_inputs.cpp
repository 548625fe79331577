// DelPSC on the harder inputs: non-manifold complexes, a patch without
// boundary, small angles. T1/T2 asserted with mesh_checks.h.
#include <gtest/gtest.h>

#include <fstream>

#include "fixtures.h"
#include "mesher_test_helpers.h"
#include "mesher/delpsc_mesher.h"
#include "psc/import_surface.h"
#include "psc/validate.h"

using namespace delpsc;
using namespace delpsc::testing;

namespace {


}  // namespace

TEST(MesherInputs, TwoVolumesShareAPatch) {
  const Psc psc = two_cubes();
  const MeshResult r = run(psc, 0.08, false);
  expect_t1_t2(psc, r);
  for (int v = 0; v < 2; ++v)
    EXPECT_TRUE(std::any_of(r.mesh.tets.begin(), r.mesh.tets.end(), [v](const auto& t) { return t.volume == v; }));
  for (size_t p = 0; p < psc.patches.size(); ++p) EXPECT_EQ(patch_euler(r.mesh, static_cast<int>(p)), 1) << p;
}

TEST(MesherInputs, ThreePatchesOnOneCurve) {
  const Psc psc = book();
  const MeshResult r = run(psc, 0.06, true);
  expect_t1_t2(psc, r);
  for (int p = 0; p < 3; ++p) EXPECT_EQ(patch_euler(r.mesh, p), 1) << p;
}

TEST(MesherInputs, SphereWithoutBoundary) {
  const std::string path = std::string(DELPSC_CGAL_DATA) + "/sphere.off";
  if (!std::ifstream(path)) GTEST_SKIP() << "run scripts/setup.sh for " << path;
  const Psc psc = load_psc(path);
  ASSERT_EQ(psc.curves.size(), 0u);
  const MeshResult r = run(psc, 0.05, false);
  expect_t1_t2(psc, r);
  EXPECT_EQ(patch_euler(r.mesh, 0), 2);
  EXPECT_FALSE(r.mesh.tets.empty());
}


// A closed surface gets three seed balls; the mesher must seed it further
// until Voronoi edges meet it (an empty patch mesh was the old failure).
TEST(MesherInputs, TorusWithoutBoundary) {
  const Psc psc = torus();
  const MeshResult r = run(psc, 0.05, false);
  expect_t1_t2(psc, r);
  EXPECT_EQ(patch_euler(r.mesh, 0), 0);
  EXPECT_FALSE(r.mesh.tets.empty());
}
