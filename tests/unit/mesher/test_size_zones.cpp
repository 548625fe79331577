// Size zones (local refinement, used by --certify): inside a zone the size
// bound and the protecting balls' cap follow the zone's lambda; outside it
// the global lambda rules.
#include <gtest/gtest.h>

#include <cmath>

#include "generators/generators.h"
#include "mesher/polyline.h"
#include "mesher/size_zones.h"
#include "psc/errors.h"

namespace delpsc::mesher {
namespace {

TEST(SizeZones, TheSmallestLambdaOfTheZonesContainingAPoint) {
  const std::vector<SizeZone> zones{{{0, 0, 0}, 1, 0.5}, {{0.5, 0, 0}, 1, 0.25}};
  EXPECT_EQ(zone_lambda(zones, {0, 0, 0}, 1), 0.25);
  EXPECT_EQ(zone_lambda(zones, {-0.9, 0, 0}, 1), 0.5);
  EXPECT_EQ(zone_lambda(zones, {1, 0, 0}, 1), 0.25) << "on the sphere is in";
  EXPECT_EQ(zone_lambda(zones, {3, 0, 0}, 1), 1) << "outside every zone: lambda";
  EXPECT_EQ(zone_lambda(zones, {0, 0, 0}, 0.1), 0.1) << "a zone never raises lambda";
}

int points_within(const StratifiedMesh& m, const Point3& c, double r) {
  int n = 0;
  for (const Point3& p : m.points) n += distance(p, c) <= r;
  return n;
}

// A zone at one corner of a box: many more points there, and far fewer in
// all than meshing everything at the zone's lambda.
TEST(SizeZones, AZoneRefinesTheMeshInsideIt) {
  const Psc box = generate_psc("box", 1);
  const double diag = bounding_box(box.vertices).diagonal();
  MeshParameters p;
  p.criteria.lambda = 0.25 * diag;
  const MeshResult plain = mesh_psc(box, p);
  const Point3 corner = box.vertices[box.corners[0]];
  const double r = 0.3 * diag;
  p.criteria.zones = {{corner, r, p.criteria.lambda / 4}};
  const MeshResult zoned = mesh_psc(box, p);
  ASSERT_EQ(plain.status, MeshStatus::Ok);
  ASSERT_EQ(zoned.status, MeshStatus::Ok);
  EXPECT_GE(points_within(zoned.mesh, corner, r), 3 * points_within(plain.mesh, corner, r));
  MeshParameters fine;
  fine.criteria.lambda = p.criteria.lambda / 4;
  EXPECT_LT(zoned.mesh.points.size(), mesh_psc(box, fine).mesh.points.size() / 2);
}

TEST(SizeZones, AZoneMustBeFiniteAndPositive) {
  const Psc box = generate_psc("box", 1);
  for (const SizeZone& z : {SizeZone{{NAN, 0, 0}, 1, 1}, SizeZone{{0, 0, 0}, 0, 1}, SizeZone{{0, 0, 0}, 1, -1},
                            SizeZone{{0, 0, 0}, INFINITY, 1}}) {
    MeshParameters p;
    p.criteria.zones = {z};
    try {
      mesh_psc(box, p);
      ADD_FAILURE() << "a bad zone was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.rule(), "mesh-parameter");
      EXPECT_EQ(e.element(), "zone 0") << e.what();
    }
  }
}

}  // namespace
}  // namespace delpsc::mesher
