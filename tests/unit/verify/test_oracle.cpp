// The independent restricted-Delaunay oracle (verify/oracle): its exact
// predicates on hand-worked cases, its verdict at degenerate positions
// (undecided, never guessed), agreement with tbp's complex on samples, and
// the positive controls of the checkers built from it rather than from tbp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.h"
#include "psc/errors.h"
#include "verify/oracle/exact.h"
#include "verify/oracle/restricted_delaunay_oracle.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

using namespace oracle;
using testing::describe;

std::string disagreements(const OracleComparison& c) {
  std::string s;
  for (const auto& d : c.disagreements) s += d.describe() + "\n";
  return s;
}

std::string undecided(const OracleComplex& o) {
  std::string s;
  for (const auto& u : o.undecided) {
    for (int v : u.simplex) s += std::to_string(v) + " ";
    s += "on " + u.element + ": " + u.reason + "\n";
  }
  return s;
}

// Points as exact homogeneous integers, under one scale covering them all.
struct Exact {
  Scale scale;
  explicit Exact(const std::vector<Point3>& all) {
    for (const auto& p : all)
      for (double v : p) scale.cover_coordinate(v);
  }
  HPoint operator()(const Point3& p) const { return at(scale.point(p)); }
};

TEST(OracleExact, SegmentAgainstTriangle) {
  const Exact e({{0.2, 0.8, 1e-300}});
  const Piece t = triangle_piece(e({0, 0, 0}).x, e({1, 0, 0}).x, e({0, 1, 0}).x);
  auto meet = [&](Point3 p, Point3 q) { return segment_meets_piece(e(p), e(q), t); };
  EXPECT_EQ(meet({0.2, 0.2, -1}, {0.2, 0.2, 1}), Meet::Yes);
  EXPECT_EQ(meet({0.2, 0.2, 0.1}, {0.2, 0.2, 1}), Meet::No);      // above it
  EXPECT_EQ(meet({0.8, 0.8, -1}, {0.8, 0.8, 1}), Meet::No);       // beside it
  EXPECT_EQ(meet({0.5, 0.5, -1}, {0.5, 0.5, 1}), Meet::Touch);    // through its hypotenuse
  EXPECT_EQ(meet({0, 0, -1}, {0, 0, 1}), Meet::Touch);            // through a vertex
  EXPECT_EQ(meet({0.2, 0.2, 0}, {0.2, 0.2, 1}), Meet::Touch);     // an end on it
  EXPECT_EQ(meet({-1, 0.2, 0}, {2, 0.2, 0}), Meet::Touch);        // in its plane, across it
  EXPECT_EQ(meet({-1, 2, 0}, {2, 2, 0}), Meet::No);               // in its plane, beside it
  // Exactly: 1e-300 above the plane is not on it.
  EXPECT_EQ(meet({0.2, 0.2, 1e-300}, {0.2, 0.2, 1}), Meet::No);
  EXPECT_TRUE(on_piece(e({0.2, 0.2, 0}), t));
  EXPECT_FALSE(on_piece(e({0.2, 0.2, 1e-300}), t));
}

TEST(OracleExact, ScaleMakesDoublesIntegers) {
  Scale s;
  s.cover_coordinate(0.75);   // 3 / 4
  s.cover_squared(0.125);     // 1 / 8: needs 2^2s divisible by 8, s = 2
  EXPECT_EQ(s.exponent(), 2);
  EXPECT_EQ(s.coordinate(0.75), Z(3));
  EXPECT_EQ(s.coordinate(-3.0), Z(-12));
  EXPECT_EQ(s.squared(0.125), Z(2));
}

TEST(OracleExact, OrthocenterOfWeightedPoints) {
  const Site o{{0, 0, 0}, 0}, x{{1, 0, 0}, 0}, y{{0, 1, 0}, 0}, z{{0, 0, 1}, 0};
  const HPoint c = orthocenter(o, x, y, z);  // (1/2, 1/2, 1/2)
  for (int k = 0; k < 3; ++k) EXPECT_EQ(Z(2) * c.x[k], c.w);
  // A ball of radius 1 at the origin pushes the plane of equal power to the
  // unweighted (2, 0, 0) out to x = 5/4: x^2 - 1 = (x - 2)^2.
  const Site big{{0, 0, 0}, 1}, x2{{2, 0, 0}, 0}, y2{{0, 2, 0}, 0}, z2{{0, 0, 2}, 0};
  const HPoint d = orthocenter(big, x2, y2, z2);
  EXPECT_GT(sgn(d.w), 0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(Z(4) * d.x[k], Z(5) * d.w);
  EXPECT_EQ(sgn(power_difference(big, z2).value(d)), 0);
}

TEST(OracleExact, SegmentClippedByHalfSpaces) {
  EXPECT_TRUE(feasible_on_unit_interval({{Z(-1), Z(2)}, {Z(1), Z(-2)}}));  // t = 1/2 exactly
  EXPECT_FALSE(feasible_on_unit_interval({{Z(-1), Z(2)}, {Z(1), Z(-3)}}));
  EXPECT_FALSE(feasible_on_unit_interval({{Z(-1), Z(0)}}));
}

// A dense sample of a smooth blob: the oracle's complex and tbp's agree.
testing::Case blob_sample() {
  testing::Case c;
  c.psc = testing::make_blob(
      3, [](double x, double y, double z) { return 1.0 + 0.08 * std::sin(1.3 * x + 0.4) * std::cos(1.1 * y + 0.2) + 0.03 * z; },
      {1.0, 0.9, 0.8});
  c.mesh.points.assign(c.psc.vertices.begin(), c.psc.vertices.begin() + testing::icosphere_vertices(2));
  c.mesh.weights.assign(c.mesh.points.size(), 0.0);
  return c;
}

TEST(Oracle, BlobSampleAgreesWithTbp) {
  const auto c = blob_sample();
  const OracleComplex o = restricted_delaunay_oracle(c.psc, c.mesh.points, c.mesh.weights);
  EXPECT_TRUE(o.undecided.empty()) << undecided(o);
  EXPECT_GT(o.patch_triangles[0].size(), 300u);
  EXPECT_GT(o.volume_tets[0].size(), 50u);
  const auto cmp = compare_with_oracle(o, restricted_delaunay_complex(c.psc, c.mesh.points, c.mesh.weights));
  EXPECT_TRUE(cmp.agree()) << disagreements(cmp);
  EXPECT_EQ(cmp.compared, cmp.agreed);
  EXPECT_GT(cmp.compared, 350);
}

// The positive control: the oracle's complex passes every check, tbp included.
TEST(Oracle, BlobComplexFromTheOraclePassesEveryCheck) {
  const auto c = blob_sample();
  const StratifiedMesh mesh = oracle_restricted_mesh(c.psc, c.mesh.points, c.mesh.weights);
  const auto r = verify_mesh(c.psc, mesh);
  for (const auto& chk : r.checks) EXPECT_EQ(chk.status, CheckStatus::Pass) << chk.name << "\n" << describe(chk);
  EXPECT_EQ(r.find("tbp")->figure("restricted_delaunay_mismatches"), 0.0);
}

// A mesh that is not the restricted complex disagrees with the oracle, which names the simplex.
TEST(Oracle, MutatedComplexDisagreesAndNamesTheSimplex) {
  const auto c = blob_sample();
  const OracleComplex o = restricted_delaunay_oracle(c.psc, c.mesh.points, c.mesh.weights);
  StratifiedMesh mesh = oracle_restricted_mesh(c.psc, c.mesh.points, c.mesh.weights);
  ASSERT_TRUE(compare_with_oracle(o, mesh).agree());

  StratifiedMesh removed = mesh;
  const auto gone = removed.triangles.back();
  removed.triangles.pop_back();
  auto cmp = compare_with_oracle(o, removed);
  ASSERT_EQ(cmp.disagreements.size(), 1u) << disagreements(cmp);
  EXPECT_TRUE(cmp.disagreements[0].in_oracle);
  EXPECT_EQ(cmp.disagreements[0].element, "patch:0");
  std::vector<int> want(gone.v.begin(), gone.v.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(cmp.disagreements[0].simplex, want);
  EXPECT_NE(cmp.disagreements[0].describe().find("triangle"), std::string::npos);

  // A facet of a restricted tet that is no restricted triangle (an inner one).
  StratifiedMesh added = mesh;
  std::array<int, 3> extra{-1, -1, -1};
  for (const auto& t : mesh.tets) {
    std::array<int, 3> f{t.v[0], t.v[1], t.v[2]};
    std::sort(f.begin(), f.end());
    if (!o.patch_triangles[0].count(f)) {
      extra = f;
      break;
    }
  }
  ASSERT_GE(extra[0], 0);
  added.triangles.push_back({extra, 0});
  cmp = compare_with_oracle(o, added);
  ASSERT_EQ(cmp.disagreements.size(), 1u) << disagreements(cmp);
  EXPECT_FALSE(cmp.disagreements[0].in_oracle);
  EXPECT_EQ(cmp.disagreements[0].simplex, std::vector<int>(extra.begin(), extra.end()));

  // A tet moved to a volume the PSC does not have would be two findings; a
  // tet dropped is one.
  StratifiedMesh dropped = mesh;
  dropped.tets.erase(dropped.tets.begin());
  EXPECT_EQ(compare_with_oracle(o, dropped).disagreements.size(), 1u);
}

// A helix sampled with weighted points (balls of 0.6 times the spacing).
testing::Case helix_sample(int step, double ratio) {
  testing::Case c;
  const int n = 400;
  Curve curve;
  for (int i = 0; i <= n; ++i) {
    const double t = 4 * M_PI * i / n, r = 1 + 0.1 * std::sin(0.7 * t);
    c.psc.vertices.push_back({r * std::cos(t), r * std::sin(t), 0.15 * t});
    curve.vertices.push_back(i);
  }
  c.psc.corners = {0, n};
  c.psc.curves.push_back(curve);
  for (int i = 0; i <= n; i += step) {
    const auto& p = c.psc.vertices[i];
    const auto& q = c.psc.vertices[i + step <= n ? i + step : i - step];
    c.mesh.points.push_back(p);
    c.mesh.weights.push_back(ratio * std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
  }
  return c;
}

TEST(Oracle, WeightedHelixAgreesWithTbpAndPasses) {
  const auto c = helix_sample(4, 0.6);
  const OracleComplex o = restricted_delaunay_oracle(c.psc, c.mesh.points, c.mesh.weights);
  EXPECT_TRUE(o.undecided.empty()) << undecided(o);
  EXPECT_EQ(o.curve_edges[0].size(), 100u);
  const auto cmp = compare_with_oracle(o, restricted_delaunay_complex(c.psc, c.mesh.points, c.mesh.weights));
  EXPECT_TRUE(cmp.agree()) << disagreements(cmp);
  const auto r = verify_mesh(c.psc, oracle_restricted_mesh(c.psc, c.mesh.points, c.mesh.weights));
  for (const auto& chk : r.checks) EXPECT_EQ(chk.status, CheckStatus::Pass) << chk.name << "\n" << describe(chk);
}

// The square [0,1]^2 at z = 0 as one patch, cut along one of its diagonals.
Psc square(bool along_main_diagonal) {
  Psc psc;
  psc.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  psc.corners = {0, 1, 2, 3};
  for (int i = 0; i < 4; ++i) psc.curves.push_back({{i, (i + 1) % 4}, false});
  Patch p;
  p.triangles = along_main_diagonal ? std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}}
                                    : std::vector<std::array<int, 3>>{{0, 1, 3}, {1, 2, 3}};
  psc.patches.push_back(p);
  return psc;
}

bool has_undecided(const OracleComplex& o, std::vector<int> simplex, const std::string& element) {
  for (const auto& u : o.undecided)
    if (u.simplex == simplex && u.element == element) return true;
  return false;
}

// A right triangle's circumcenter is its hypotenuse's midpoint: (0.25, 0.25)
// for {(0,0), (0.5,0.5), (0.5,0)} at z = 5, so with a fourth point above,
// its Voronoi edge is the ray down the line x = y = 0.25. It crosses the
// square exactly on the main diagonal: undecided when the patch is cut
// there, restricted when it is cut along the other diagonal.
TEST(Oracle, VoronoiEdgeThroughAnInputEdgeIsUndecided) {
  const std::vector<Point3> pts = {{0, 0, 5}, {0.5, 0.5, 5}, {0.5, 0, 5}, {0.3, 0.1, 15}};
  const std::vector<double> radii(4, 0.0);
  const OracleComplex cut = restricted_delaunay_oracle(square(true), pts, radii);
  EXPECT_TRUE(has_undecided(cut, {0, 1, 2}, "patch:0")) << undecided(cut);
  EXPECT_FALSE(cut.patch_triangles[0].count({0, 1, 2}));
  EXPECT_THROW(oracle_restricted_mesh(square(true), pts, radii), InputError);

  const OracleComplex other = restricted_delaunay_oracle(square(false), pts, radii);
  EXPECT_FALSE(has_undecided(other, {0, 1, 2}, "patch:0")) << undecided(other);
  EXPECT_TRUE(other.patch_triangles[0].count({0, 1, 2}));
}

// Four points at distance 1/2 from (0.5, 0.5, 0), the middle of the unit
// cube's bottom face: their Voronoi vertex lies on the volume's boundary
// (undecided); lifted by 0.01 it lies inside.
TEST(Oracle, VoronoiVertexOnAPatchIsUndecided) {
  const Psc cube = testing::make_cube(1).psc;
  const std::vector<double> radii(4, 0.0);
  std::vector<Point3> pts = {{0.5, 0.5, 0.5}, {0.5, 0.5, -0.5}, {0, 0.5, 0}, {0.5, 0, 0}};
  const OracleComplex on = restricted_delaunay_oracle(cube, pts, radii);
  EXPECT_TRUE(has_undecided(on, {0, 1, 2, 3}, "volume:0")) << undecided(on);
  EXPECT_TRUE(on.volume_tets[0].empty());
  for (auto& p : pts) p[2] += 0.01;
  const OracleComplex in = restricted_delaunay_oracle(cube, pts, radii);
  EXPECT_FALSE(has_undecided(in, {0, 1, 2, 3}, "volume:0")) << undecided(in);
  EXPECT_EQ(in.volume_tets[0].size(), 1u);
}

// A curve vertex exactly on a Voronoi facet: the bisector x = 0.5 of two
// points passes through the middle vertex of a bent polyline (coordinates
// that are dyadic, so 0.5 is exactly their midpoint).
TEST(Oracle, CurveVertexOnAVoronoiFacetIsUndecided) {
  Psc psc;
  psc.vertices = {{0, 0, 0}, {0.5, 0.1, 0}, {1, 0, 0.05}};
  psc.corners = {0, 2};
  psc.curves.push_back({{0, 1, 2}, false});
  const std::vector<Point3> pts = {{0.25, 0, 0}, {0.75, 0, 0}, {0.5, 3, 0.1}, {0.5, 0.2, 4}, {0.45, -3, -0.2}};
  const OracleComplex o = restricted_delaunay_oracle(psc, pts, std::vector<double>(pts.size(), 0.0));
  EXPECT_TRUE(has_undecided(o, {0, 1}, "curve:0")) << undecided(o);
  EXPECT_FALSE(o.curve_edges[0].count({0, 1}));
}

}  // namespace
}  // namespace delpsc
