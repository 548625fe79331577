// Relocation of volume points: it raises the smallest dihedral angle, moves
// volume points only, leaves the restricted surface as it was, and verify
// (tbp included) still certifies the result.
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

double min_dihedral_with_volume_point(const StratifiedMesh& m) {
  double best = 180;
  for (const auto& t : m.tets)
    if (std::any_of(t.v.begin(), t.v.end(), [&](int v) { return m.point_dimension[v] == 3; }))
      best = std::min(best, mesher::min_dihedral_deg(m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]],
                                                     m.points[t.v[3]]));
  return best;
}

long below(const StratifiedMesh& m, double deg) {
  long n = 0;
  for (const auto& t : m.tets)
    n += mesher::min_dihedral_deg(m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]], m.points[t.v[3]]) < deg;
  return n;
}

// Without exudation and Steiner points, so that only relocation differs.
MeshResult mesh(const Psc& psc, bool relocate) {
  MeshParameters p;
  p.criteria.lambda_rel = 0.03;
  p.exude = false;
  p.relocate = relocate;
  p.steiner = false;
  return mesh_psc(psc, p);
}

TEST(SliverRelocation, FandiskKeepsTheSurfaceAndRaisesTheMinimumDihedral) {
  const std::string path = std::string(DELPSC_CGAL_DATA) + "/fandisk.off";
  if (!std::ifstream(path)) GTEST_SKIP() << "run scripts/setup.sh for " << path;
  const Psc psc = load_psc(path);
  const MeshResult plain = mesh(psc, false);
  const MeshResult moved = mesh(psc, true);
  ASSERT_EQ(moved.status, MeshStatus::Ok) << moved.message;
  EXPECT_GT(moved.stats.relocate_moves, 0);
  EXPECT_GT(moved.stats.relocate_rejected + moved.stats.relocate_worse, 0);  // undos happened
  // Moves that change no cell are judged without moving, most others that
  // would not help are told apart by the local triangulation before moving.
  EXPECT_GT(moved.stats.relocate_in_place, 0);
  EXPECT_GT(moved.stats.relocate_guessed_worse, moved.stats.relocate_worse);
  EXPECT_EQ(moved.stats.relocate_surface_changes, 0);
  // The same points but volume points, in the same numbering, and the same surface.
  ASSERT_EQ(plain.mesh.points.size(), moved.mesh.points.size());
  long volume_moved = 0;
  for (size_t i = 0; i < plain.mesh.points.size(); ++i) {
    EXPECT_EQ(plain.mesh.weights[i], moved.mesh.weights[i]) << i;
    if (plain.mesh.point_dimension[i] == 3) volume_moved += plain.mesh.points[i] != moved.mesh.points[i];
    else EXPECT_EQ(plain.mesh.points[i], moved.mesh.points[i]) << i;
  }
  EXPECT_GT(volume_moved, 0);
  ASSERT_EQ(plain.mesh.triangles.size(), moved.mesh.triangles.size());
  for (size_t i = 0; i < plain.mesh.triangles.size(); ++i) {
    EXPECT_EQ(plain.mesh.triangles[i].v, moved.mesh.triangles[i].v) << i;
    EXPECT_EQ(plain.mesh.triangles[i].patch, moved.mesh.triangles[i].patch) << i;
  }
  // What relocation can reach: tetrahedra with a volume point (the worst
  // one, four surface samples, goes only when a neighbour's move happens
  // to take it along).
  EXPECT_GT(min_dihedral_with_volume_point(moved.mesh), min_dihedral_with_volume_point(plain.mesh));
  EXPECT_LT(below(moved.mesh, 5), below(plain.mesh, 5));
  expect_checks_pass(psc, moved.mesh, {"vertices", "tbp", "topology"});
}

TEST(SliverRelocation, Deterministic) {
  const Psc psc = unit_cube();
  MeshParameters p;
  p.criteria.lambda_rel = 0.05;
  p.exude = false;
  const MeshResult a = mesh_psc(psc, p), b = mesh_psc(psc, p);
  EXPECT_EQ(a.mesh.points, b.mesh.points);
  ASSERT_EQ(a.mesh.tets.size(), b.mesh.tets.size());
  for (size_t i = 0; i < a.mesh.tets.size(); ++i) EXPECT_EQ(a.mesh.tets[i].v, b.mesh.tets[i].v);
}

}  // namespace
}  // namespace delpsc::testing
