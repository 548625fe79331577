// Steiner volume points in the slivers relocation and exudation leave: on
// the 5-degree cone (corpus case cone-5deg, fine) the worst tetrahedron
// has four surface samples near the apex, which nothing may move; a volume
// point lifts it above 1 degree with the surface kept, and verify (tbp
// included) still certifies the result.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "generators/generators.h"
#include "mesher_test_helpers.h"
#include "verify_checks.h"

namespace delpsc::testing {
namespace {

// Protection property 3(a) off: with it the cone's balls are smaller and
// its worst tetrahedron is above 1 degree already; this is the case as found.
MeshResult mesh(const Psc& psc, bool steiner) {
  MeshParameters p;
  p.criteria.lambda_rel = 0.03;
  p.protection.normal_bound_deg = 0;
  p.steiner = steiner;
  return mesh_psc(psc, p);
}

// The restricted triangles by their corners' coordinates (point numbers
// may differ: the Steiner points come with their own).
std::set<std::array<Point3, 4>> surface(const StratifiedMesh& m) {
  std::set<std::array<Point3, 4>> out;
  for (const auto& t : m.triangles) {
    std::array<Point3, 3> c{m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]]};
    std::sort(c.begin(), c.end());
    out.insert({c[0], c[1], c[2], Point3{static_cast<double>(t.patch), 0, 0}});
  }
  return out;
}

TEST(SliverSteiner, ConeApexSliverGoesWithTheSurfaceKept) {
  const Psc cone = generate_psc("cone", 1, {{"half_angle_deg", 5}});
  const MeshResult plain = mesh(cone, false);
  const MeshResult steiner = mesh(cone, true);
  ASSERT_EQ(steiner.status, MeshStatus::Ok) << steiner.message;
  EXPECT_GT(steiner.stats.steiner_points, 0);
  EXPECT_EQ(steiner.stats.steiner_surface_changes, 0);
  EXPECT_LT(min_dihedral(plain.mesh), 1.0);  // the case as it was
  EXPECT_GT(min_dihedral(steiner.mesh), 1.0);
  EXPECT_EQ(surface(plain.mesh), surface(steiner.mesh));
  long volume_points = 0;
  for (int d : steiner.mesh.point_dimension) volume_points += d == 3;
  long plain_volume_points = 0;
  for (int d : plain.mesh.point_dimension) plain_volume_points += d == 3;
  EXPECT_EQ(steiner.mesh.points.size() - plain.mesh.points.size(), volume_points - plain_volume_points);
  expect_checks_pass(cone, steiner.mesh, {"vertices", "tbp", "topology"});
}

TEST(SliverSteiner, Deterministic) {
  const Psc cone = generate_psc("cone", 1, {{"half_angle_deg", 5}});
  const MeshResult a = mesh(cone, true), b = mesh(cone, true);
  EXPECT_EQ(a.mesh.points, b.mesh.points);
  EXPECT_EQ(a.mesh.weights, b.mesh.weights);
  ASSERT_EQ(a.mesh.tets.size(), b.mesh.tets.size());
  for (size_t i = 0; i < a.mesh.tets.size(); ++i) EXPECT_EQ(a.mesh.tets[i].v, b.mesh.tets[i].v);
}

}  // namespace
}  // namespace delpsc::testing
