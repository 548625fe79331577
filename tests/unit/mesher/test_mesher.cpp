// DelPSC on hand-made PSCs: T1/T2 (mesh_checks.h), protection properties
// read back from the output's weights, determinism, budgets.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "fixtures.h"
#include "mesher_test_helpers.h"
#include "mesher/delpsc_mesher.h"
#include "psc/errors.h"
#include "psc/import_surface.h"
#include "psc/validate.h"

using namespace delpsc;
using namespace delpsc::testing;

namespace {


double dist(const Point3& a, const Point3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Protection properties 1 and 2 from the output: curve edges join balls
// that overlap without containing each other's centers; all other pairs of
// weighted points are disjoint.
std::vector<std::string> check_balls(const StratifiedMesh& m) {
  std::vector<std::string> bad;
  std::set<std::pair<int, int>> adjacent;
  for (const auto& e : m.edges) adjacent.insert({std::min(e.v[0], e.v[1]), std::max(e.v[0], e.v[1])});
  std::vector<int> w;
  for (size_t i = 0; i < m.points.size(); ++i)
    if (m.weights[i] > 0) w.push_back(static_cast<int>(i));
  for (size_t a = 0; a < w.size(); ++a)
    for (size_t b = a + 1; b < w.size(); ++b) {
      const int i = w[a], j = w[b];
      const double d = dist(m.points[i], m.points[j]), ri = m.weights[i], rj = m.weights[j];
      if (adjacent.count({i, j})) {
        if (!(std::max(ri, rj) < d && d < ri + rj)) bad.push_back("adjacent balls " + std::to_string(i) + "," + std::to_string(j));
      } else if (d <= ri + rj) {
        bad.push_back("non-adjacent balls meet: " + std::to_string(i) + "," + std::to_string(j));
      }
    }
  return bad;
}

void expect_surface_ok(const Psc& psc, const MeshResult& r) {
  EXPECT_EQ(r.status, MeshStatus::Ok) << r.message;
  EXPECT_EQ(join(check_balls(r.mesh)), "");
  EXPECT_EQ(join(check_curves(psc, r.mesh)), "");
  EXPECT_EQ(join(check_patches(psc, r.mesh)), "");
}

}  // namespace

TEST(Mesher, CubeSurface) {
  const Psc psc = unit_cube();
  const MeshResult r = run(psc, 0.1, true);
  expect_surface_ok(psc, r);
  EXPECT_TRUE(r.mesh.tets.empty());
  // T3 at this lambda: every face a disk.
  for (int p = 0; p < 6; ++p) EXPECT_EQ(patch_euler(r.mesh, p), 1) << p;
}

TEST(Mesher, TetrahedronSurface) {
  const Psc psc = tetrahedron();
  const MeshResult r = run(psc, 0.1, true);
  expect_surface_ok(psc, r);
  for (int p = 0; p < 4; ++p) EXPECT_EQ(patch_euler(r.mesh, p), 1) << p;
}

TEST(Mesher, CubeVolume) {
  const Psc psc = unit_cube();
  const MeshResult r = run(psc, 0.15, false);
  expect_surface_ok(psc, r);
  EXPECT_FALSE(r.mesh.tets.empty());
  EXPECT_EQ(join(check_volumes(psc, r.mesh)), "");
}

TEST(Mesher, Deterministic) {
  const Psc psc = unit_cube();
  const MeshResult a = run(psc, 0.12, false), b = run(psc, 0.12, false);
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  EXPECT_EQ(a.mesh.points, b.mesh.points);
  EXPECT_EQ(a.mesh.weights, b.mesh.weights);
  ASSERT_EQ(a.mesh.triangles.size(), b.mesh.triangles.size());
  for (size_t i = 0; i < a.mesh.triangles.size(); ++i) EXPECT_EQ(a.mesh.triangles[i].v, b.mesh.triangles[i].v);
  ASSERT_EQ(a.mesh.tets.size(), b.mesh.tets.size());
  for (size_t i = 0; i < a.mesh.tets.size(); ++i) EXPECT_EQ(a.mesh.tets[i].v, b.mesh.tets[i].v);
}

TEST(Mesher, VertexBudgetIsAStatus) {
  const Psc psc = unit_cube();
  MeshParameters p;
  p.criteria.lambda_rel = 0.01;
  p.budgets.max_vertices = 300;
  const MeshResult r = mesh_psc(psc, p);
  EXPECT_EQ(r.status, MeshStatus::BudgetExhausted);
  EXPECT_NE(r.message.find("vertex budget"), std::string::npos) << r.message;
  EXPECT_FALSE(r.mesh.points.empty());
}

TEST(Mesher, RejectsBadParameters) {
  MeshParameters p;
  p.criteria.rho = 0.5;
  EXPECT_THROW(mesh_psc(unit_cube(), p), InputError);
}

TEST(Mesher, FandiskAtDefaults) {
  const std::string path = std::string(DELPSC_CGAL_DATA) + "/fandisk.off";
  if (!std::ifstream(path)) GTEST_SKIP() << "run scripts/setup.sh for " << path;
  const Psc psc = load_psc(path);
  MeshParameters p;
  const MeshResult r = mesh_psc(psc, p);
  expect_surface_ok(psc, r);
  EXPECT_EQ(join(check_volumes(psc, r.mesh)), "");
  for (size_t s = 0; s < psc.patches.size(); ++s) EXPECT_EQ(patch_euler(r.mesh, static_cast<int>(s)), 1) << s;
}
