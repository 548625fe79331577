// The quality DelPSC promises away from the protecting balls: radius-edge
// ratio at most rho0 for every tetrahedron whose orthocenter is outside
// every B(p, 2r) (Mesh3Complex refines the encroached surface rather than
// giving such a tetrahedron up), and with --facet-angle, surface triangles
// of unweighted vertices have no angle below the bound.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "mesher/delpsc_mesher.h"
#include "mesher/tet_quality.h"
#include "mesher_test_helpers.h"
#include "psc/import_surface.h"

namespace delpsc::testing {
namespace {

using V = std::array<double, 3>;
V sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

// The orthocenter of four weighted points (weights = squared radii): the
// point of equal power distance from all four, by Cramer's rule.
Point3 orthocenter(const std::array<Point3, 4>& p, const std::array<double, 4>& w) {
  std::array<V, 3> a;
  V b;
  for (int i = 0; i < 3; ++i) {
    a[i] = sub(p[i + 1], p[0]);
    b[i] = 0.5 * (dot(a[i], a[i]) - w[i + 1] + w[0]);
  }
  const V c12 = cross(a[1], a[2]), c20 = cross(a[2], a[0]), c01 = cross(a[0], a[1]);
  const double det = dot(a[0], c12);
  V x;
  for (int k = 0; k < 3; ++k) x[k] = (b[0] * c12[k] + b[1] * c20[k] + b[2] * c01[k]) / det;
  return {p[0][0] + x[0], p[0][1] + x[1], p[0][2] + x[2]};
}

double dist(const Point3& a, const Point3& b) { return std::sqrt(dot(sub(a, b), sub(a, b))); }

// Whether x lies within 2r of a protecting ball (a weighted point; the
// mesh's `weights` are the balls' radii).
bool near_ball(const StratifiedMesh& m, const Point3& x, double slack) {
  for (size_t i = 0; i < m.points.size(); ++i)
    if (m.weights[i] > 0 && dist(x, m.points[i]) < 2 * m.weights[i] + slack) return true;
  return false;
}

TEST(MeshQuality, RadiusEdgeBoundedAwayFromProtectingBalls) {
  for (const Psc& psc : {torus(), unit_cube()}) {
    MeshParameters p;
    p.criteria.lambda_rel = 0.05;
    // Pumped weights, moved and Steiner points move orthocenters: the bound is Mesh3Complex's.
    p.exude = false;
    p.relocate = false;
    p.steiner = false;
    const MeshResult r = mesh_psc(psc, p);
    ASSERT_EQ(r.status, MeshStatus::Ok) << r.message;
    const StratifiedMesh& m = r.mesh;
    int bad = 0;
    double worst = 0;
    for (const auto& t : m.tets) {
      std::array<Point3, 4> q;
      std::array<double, 4> w;
      double emin = 1e300;
      for (int i = 0; i < 4; ++i) q[i] = m.points[t.v[i]], w[i] = m.weights[t.v[i]] * m.weights[t.v[i]];
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) emin = std::min(emin, dist(q[i], q[j]));
      const Point3 o = orthocenter(q, w);
      const double r2 = dot(sub(o, q[0]), sub(o, q[0])) - w[0];
      const double ratio = std::sqrt(std::max(0.0, r2)) / emin;
      // 1e-6 of the diagonal: the test's own rounding near the spheres.
      if (ratio <= p.criteria.rho * (1 + 1e-9) || near_ball(m, o, 1e-6 * r.stats.lambda / p.criteria.lambda_rel))
        continue;
      ++bad;
      worst = std::max(worst, ratio);
    }
    EXPECT_EQ(bad, 0) << psc.name << ": " << bad << " of " << m.tets.size()
                      << " tetrahedra away from the balls above rho0, the worst " << worst;
  }
}

// Triangles of unweighted vertices: the fixtures' are all above 29 degrees
// already, fandisk's are not.
TEST(MeshQuality, FacetAngleOnSmoothPatches) {
  const std::string path = std::string(DELPSC_CGAL_DATA) + "/fandisk.off";
  if (!std::ifstream(path)) GTEST_SKIP() << "run scripts/setup.sh for " << path;
  const Psc psc = load_psc(path);
  MeshParameters p;
  p.criteria.lambda_rel = 0.015;
  p.surface_only = true;
  const MeshResult plain = mesh_psc(psc, p);
  p.criteria.facet_angle = 28;
  const MeshResult r = mesh_psc(psc, p);
  ASSERT_EQ(r.status, MeshStatus::Ok) << r.message;
  auto worst_unweighted = [](const StratifiedMesh& m) {
    double worst = 180;
    for (const auto& t : m.triangles) {
      bool unweighted = true;
      for (int v : t.v) unweighted = unweighted && m.weights[v] == 0;
      if (unweighted)
        worst = std::min(worst, mesher::min_triangle_angle_deg(m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]]));
    }
    return worst;
  };
  EXPECT_LT(worst_unweighted(plain.mesh), 28) << "the plain run already meets the bound: the test shows nothing";
  EXPECT_GE(worst_unweighted(r.mesh), 28);
  EXPECT_LT(r.mesh.points.size(), 2 * plain.mesh.points.size());
  EXPECT_EQ(join(check_patches(psc, r.mesh)), "");
}

TEST(MeshQuality, MinTriangleAngle) {
  const double s = std::sqrt(3.0) / 2;
  EXPECT_NEAR(mesher::min_triangle_angle_deg({0, 0, 0}, {1, 0, 0}, {0.5, s, 0}), 60, 1e-9);
  EXPECT_NEAR(mesher::min_triangle_angle_deg({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 45, 1e-9);
  EXPECT_NEAR(mesher::min_triangle_angle_deg({0, 0, 0}, {2, 0, 0}, {1, 0, 0}), 0, 1e-6);
  EXPECT_EQ(mesher::min_triangle_angle_deg({0, 0, 0}, {0, 0, 0}, {1, 0, 0}), 0);
}

}  // namespace
}  // namespace delpsc::testing
