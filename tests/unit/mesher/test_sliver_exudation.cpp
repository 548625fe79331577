// Sliver exudation: it raises the smallest dihedral angle and leaves the
// restricted surface as it was, and verify (tbp included) still certifies
// the result as the restricted Delaunay complex of its weighted points.
#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "mesher/delpsc_mesher.h"
#include "mesher/tet_quality.h"
#include "mesher_test_helpers.h"
#include "psc/import_surface.h"
#include "verify_checks.h"

namespace delpsc::testing {
namespace {

MeshResult mesh(const Psc& psc, bool exude) {
  MeshParameters p;
  p.criteria.lambda_rel = 0.03;
  p.exude = exude;
  p.relocate = false;  // exudation alone
  p.steiner = false;
  return mesh_psc(psc, p);
}

TEST(SliverExudation, FandiskKeepsTheSurfaceAndRaisesTheMinimumDihedral) {
  const std::string path = std::string(DELPSC_CGAL_DATA) + "/fandisk.off";
  if (!std::ifstream(path)) GTEST_SKIP() << "run scripts/setup.sh for " << path;
  const Psc psc = load_psc(path);
  const MeshResult plain = mesh(psc, false);
  const MeshResult exuded = mesh(psc, true);
  ASSERT_EQ(exuded.status, MeshStatus::Ok) << exuded.message;
  EXPECT_GT(exuded.stats.exude_pumps, 0);
  EXPECT_EQ(exuded.stats.exude_surface_changes, 0);
  // The same points and the same restricted surface: only weights and tets change.
  EXPECT_EQ(plain.mesh.points, exuded.mesh.points);
  ASSERT_EQ(plain.mesh.triangles.size(), exuded.mesh.triangles.size());
  for (size_t i = 0; i < plain.mesh.triangles.size(); ++i) {
    EXPECT_EQ(plain.mesh.triangles[i].v, exuded.mesh.triangles[i].v) << i;
    EXPECT_EQ(plain.mesh.triangles[i].patch, exuded.mesh.triangles[i].patch) << i;
  }
  EXPECT_EQ(plain.mesh.edges.size(), exuded.mesh.edges.size());
  const double before = min_dihedral(plain.mesh), after = min_dihedral(exuded.mesh);
  EXPECT_LT(before, 1.5);  // slivers the surface points left (they are not exudation's work)
  EXPECT_GT(after, 2.0) << "before " << before;
  // Pumped weights sit on refinement points only (protecting balls keep theirs).
  for (size_t i = 0; i < plain.mesh.points.size(); ++i)
    if (plain.mesh.weights[i] > 0) {
      EXPECT_EQ(plain.mesh.weights[i], exuded.mesh.weights[i]) << i;
    }
  expect_checks_pass(psc, exuded.mesh, {"tbp", "topology"});
}

TEST(SliverExudation, Deterministic) {
  const Psc psc = unit_cube();
  MeshParameters p;
  p.criteria.lambda_rel = 0.05;
  const MeshResult a = mesh_psc(psc, p), b = mesh_psc(psc, p);
  EXPECT_EQ(a.mesh.weights, b.mesh.weights);
  ASSERT_EQ(a.mesh.tets.size(), b.mesh.tets.size());
  for (size_t i = 0; i < a.mesh.tets.size(); ++i) EXPECT_EQ(a.mesh.tets[i].v, b.mesh.tets[i].v);
}

}  // namespace
}  // namespace delpsc::testing
