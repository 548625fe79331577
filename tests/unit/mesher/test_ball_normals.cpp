// Protection property 3(a): the normals of a patch inside B(c, R) against
// those of its star at c (ball_normals.h), and the property at placement:
// with the bound every curve ball of the output keeps it, without it some
// do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "generators/generators.h"
#include "holes_case.h"
#include "mesher/ball_normals.h"
#include "mesher/ball_topology.h"
#include "mesher_test_helpers.h"
#include "psc/errors.h"
#include "psc/incidence.h"

namespace delpsc::mesher {
namespace {

constexpr double kDeg = M_PI / 180;

// A strip of squares 0.5 wide along x in [0, 4], y in [0, 1], each cut into
// two triangles, folded up by `fold_deg` along x = 2.
Psc folded_strip(double fold_deg) {
  Psc psc;
  const double a = fold_deg * kDeg;
  for (int i = 0; i <= 8; ++i) {
    const double x = 0.5 * i;
    const Point3 p = x <= 2 ? Point3{x, 0, 0} : Point3{2 + (x - 2) * std::cos(a), 0, (x - 2) * std::sin(a)};
    psc.vertices.push_back(p);
    psc.vertices.push_back({p[0], 1, p[2]});
  }
  psc.patches.resize(1);
  for (int i = 0; i < 8; ++i) {
    const int v = 2 * i;
    psc.patches[0].triangles.push_back({v, v + 2, v + 3});
    psc.patches[0].triangles.push_back({v, v + 3, v + 1});
  }
  return psc;
}

TEST(BallNormals, AFlatPatchDoesNotVary) {
  const Psc psc = folded_strip(0);
  EXPECT_EQ(patch_normal_variation(psc, 0, {0, 0.5, 0}, 10), 0);
}

TEST(BallNormals, TheFoldCountsOnceTheBallReachesPastTheStar) {
  const Psc psc = folded_strip(30);
  const Point3 c{0, 0.5, 0};  // on the strip's end
  EXPECT_EQ(patch_normal_variation(psc, 0, c, 1.5), 0) << "the fold is 2 away";
  EXPECT_NEAR(patch_normal_variation(psc, 0, c, 2.5), 30 * kDeg, 1e-12);
  EXPECT_EQ(patch_normal_variation(psc, 0, {8, 8, 8}, 1), 0) << "a ball that misses the patch";
}

TEST(BallNormals, OnTheFoldBothSidesAreTheStar) {
  const Psc psc = folded_strip(30);
  // Its star reaches 0.5 to either side: a ball within it sees no variation.
  EXPECT_EQ(patch_normal_variation(psc, 0, {2, 0.5, 0}, 0.9), 0);
  // Shrinking a ball always ends the variation, wherever its centre is.
  for (const Point3& c : {Point3{2, 0.25, 0}, Point3{0.5, 0.5, 0}, Point3{2, 1, 0}, Point3{0.75, 0, 0}})
    EXPECT_EQ(patch_normal_variation(psc, 0, c, 1e-6), 0) << c[0] << " " << c[1];
}

TEST(BallNormals, OrientedOnlyWhenThePatchBoundsAVolume) {
  Psc psc = folded_strip(0);
  std::swap(psc.patches[0].triangles[15][1], psc.patches[0].triangles[15][2]);  // one triangle flipped
  const Point3 c{0, 0.5, 0};
  EXPECT_EQ(patch_normal_variation(psc, 0, c, 10), 0) << "no volume: the orientation is not part of the patch";
  psc.patches[0].volumes = {0, -1};
  EXPECT_NEAR(patch_normal_variation(psc, 0, c, 10), M_PI, 1e-12);
}

// The box prefilter (patch_boxes.h) keeps every triangle within R, drops
// far ones, and leaves the variation as it was without it.
TEST(BallNormals, TheBoxPrefilterKeepsEveryTriangleInTheBall) {
  const Psc psc = generate_psc("part", 3);
  const PatchBoxes boxes(psc);
  const auto& V = psc.vertices;
  std::vector<int> near;
  long kept = 0, total = 0;
  for (size_t p = 0; p < psc.patches.size(); ++p)
    for (size_t k = 0; k < psc.patches[p].triangles.size(); k += 7) {
      const auto& t0 = psc.patches[p].triangles[k];
      const Point3 c = V[t0[0]];
      for (const double R : {1e-3, 0.05, 0.3}) {
        boxes.near(static_cast<int>(p), c, R, near);
        for (size_t t = 0; t < psc.patches[p].triangles.size(); ++t) {
          const auto& tri = psc.patches[p].triangles[t];
          if (point_triangle_distance(c, V[tri[0]], V[tri[1]], V[tri[2]]) < R)
            EXPECT_TRUE(std::binary_search(near.begin(), near.end(), static_cast<int>(t))) << p << " " << t;
        }
        EXPECT_EQ(patch_normal_variation(psc, static_cast<int>(p), c, R, &boxes),
                  patch_normal_variation(psc, static_cast<int>(p), c, R));
        kept += static_cast<long>(near.size());
        total += static_cast<long>(psc.patches[p].triangles.size());
      }
    }
  EXPECT_LT(kept, total / 2) << "most triangles lie far from a small ball";
}

// A hole's wall turns 22.5 degrees a side: a rim ball reaching round the
// hole sees its wall turn.
TEST(ProtectionNormals, CurveBallsKeepTheBoundAtPlacement) {
  const Psc psc = testing::holes_case();
  const Incidences inc = derive_incidences(psc);
  // The worst curve ball of the output, against the bound.
  auto worst = [&](double bound_deg) {
    MeshParameters p;
    p.criteria.lambda_rel = 0.2;
    p.surface_only = true;
    p.protection.normal_bound_deg = bound_deg;
    const MeshResult r = mesh_psc(psc, p);
    EXPECT_EQ(r.status, MeshStatus::Ok) << r.message;
    double out = 0;
    for (const auto& b : testing::curve_balls(r.mesh))
      for (int s : inc.curve_patches[b.curve])
        out = std::max(out, patch_normal_variation(psc, s, r.mesh.points[b.v], 2 * b.radius));
    return out / kDeg;
  };
  EXPECT_GT(worst(0), 20) << "without the bound rim balls see their walls turn";
  EXPECT_LE(worst(8.7), 8.7);
}

TEST(ProtectionNormals, TheBoundMustBeAnAngle) {
  const Psc box = generate_psc("box", 1);
  for (const double bound : {double(NAN), -1.0, 181.0, double(INFINITY)}) {
    MeshParameters p;
    p.protection.normal_bound_deg = bound;
    try {
      mesh_psc(box, p);
      ADD_FAILURE() << "a bound of " << bound << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.rule(), "mesh-parameter");
      EXPECT_EQ(e.element(), "ball_normal_deg") << e.what();
    }
  }
}

}  // namespace
}  // namespace delpsc::mesher
