// The tbp check on restricted Delaunay complexes of samples: a dense sample
// of a smooth blob (passes, and every other check agrees), a sample of only
// the top of a flat ellipsoid (a Voronoi edge crosses the patch twice), a
// dense and a sparse sample of a helix (a Voronoi cell meets it in two arcs).
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"
#include "verify/oracle/restricted_delaunay_oracle.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

using testing::describe;

testing::Case blob_case() {
  testing::Case c;
  c.psc = testing::make_blob(
      3, [](double x, double y, double z) { return 1.0 + 0.08 * std::sin(1.3 * x + 0.4) * std::cos(1.1 * y + 0.2) + 0.03 * z; },
      {1.0, 0.9, 0.8});
  const int n = testing::icosphere_vertices(2);
  std::vector<Point3> pts(c.psc.vertices.begin(), c.psc.vertices.begin() + n);
  c.mesh = oracle_restricted_mesh(c.psc, pts, std::vector<double>(pts.size(), 0.0));
  return c;
}

TEST(Tbp, DenseBlobSamplePassesEveryCheck) {
  const auto c = blob_case();
  EXPECT_GT(c.mesh.triangles.size(), 100u);
  EXPECT_GT(c.mesh.tets.size(), 50u);
  VerifyOptions o;
  o.max_findings = 200;
  const auto r = verify_mesh(c.psc, c.mesh, o);
  for (const auto& chk : r.checks) EXPECT_NE(chk.status, CheckStatus::Fail) << chk.name << "\n" << describe(chk);
  const CheckResult* tbp = r.find("tbp");
  ASSERT_NE(tbp, nullptr);
  EXPECT_EQ(tbp->status, CheckStatus::Pass);
  EXPECT_EQ(tbp->figure("restricted_delaunay_mismatches"), 0.0);
  // Every (face, element) pair decided: each cell meets the patch in a disk
  // and the volume in a ball, each facet the patch in an arc and the volume in a disk.
  for (const char* u : {"undecided_k2_j2", "undecided_k2_j3", "undecided_k3_j2", "undecided_k3_j3"})
    EXPECT_EQ(tbp->figure(u), 0.0) << u << "\n" << describe(*tbp);
  EXPECT_GT(tbp->figure("facet_triangle_segments"), 100.0);
  // Voronoi vertices labelled from the rays inwards agree along every Voronoi edge.
  EXPECT_EQ(tbp->figure("volume_label_conflicts"), 0.0);
  EXPECT_EQ(tbp->figure("boundary_crossings"), 0.0);
}

TEST(Tbp, MeshThatIsNotTheRestrictedComplexFails) {
  auto c = blob_case();
  c.mesh.triangles.pop_back();
  VerifyOptions o;
  o.checks = {"tbp"};
  const auto r = verify_mesh(c.psc, c.mesh, o);
  EXPECT_EQ(r.checks.at(0).count("restricted-triangle-missing", "patch:0"), 1) << describe(r.checks.at(0));
  EXPECT_EQ(r.checks.at(0).total_findings, 1);
}

TEST(Tbp, VoronoiEdgeCrossingAPatchTwiceFails) {
  testing::Case c;
  c.psc = testing::make_blob(3, [](double, double, double) { return 1.0; }, {1.0, 1.0, 0.25});
  std::vector<Point3> top;
  for (int i = 0; i < testing::icosphere_vertices(2); ++i)
    if (c.psc.vertices[i][2] > 0.02) top.push_back(c.psc.vertices[i]);
  c.mesh = oracle_restricted_mesh(c.psc, top, std::vector<double>(top.size(), 0.0));
  VerifyOptions o;
  o.checks = {"tbp"};
  const auto r = verify_mesh(c.psc, c.mesh, o);
  const auto& t = r.checks.at(0);
  EXPECT_EQ(t.status, CheckStatus::Fail);
  EXPECT_GT(t.count("edge-meets-patch-more-than-once", "patch:0"), 0) << describe(t);
  EXPECT_GT(t.figure("violations_k1_j2"), 0.0);
  // The top points' cells reach through the bottom too: two disks, two loops (3,2).
  EXPECT_GT(t.figure("violations_k3_j2"), 0.0) << describe(t);
  // Its own restricted complex, so that part agrees.
  EXPECT_EQ(t.figure("restricted_delaunay_mismatches"), 0.0);
}

// Two nested blobs bounding a shell, sampled on the outer one only: the
// Voronoi edges of the outer triangles run through the inner patch as well,
// so no unique lowest element exists for them (P2).
TEST(Tbp, VoronoiEdgeMeetingTwoPatchesFailsP2) {
  const auto r1 = [](double, double, double) { return 1.0; };
  Psc outer = testing::make_blob(2, r1, {1.0, 0.9, 0.8});
  const Psc inner = testing::make_blob(2, r1, {0.5, 0.45, 0.4});
  Psc psc = outer;
  const int offset = static_cast<int>(psc.vertices.size());
  psc.vertices.insert(psc.vertices.end(), inner.vertices.begin(), inner.vertices.end());
  Patch in = inner.patches[0];
  for (auto& t : in.triangles)
    for (int& v : t) v += offset;
  in.volumes = {0, -1};  // its outward normal points into the shell
  psc.patches.push_back(in);
  const std::vector<Point3> pts(outer.vertices.begin(), outer.vertices.begin() + testing::icosphere_vertices(1));
  const auto mesh = oracle_restricted_mesh(psc, pts, std::vector<double>(pts.size(), 0.0));

  // Sampled densely on both, the shell passes every check (a volume with a cavity: b = 1, 0, 1).
  std::vector<Point3> both = psc.vertices;
  const auto good = oracle_restricted_mesh(psc, both, std::vector<double>(both.size(), 0.0));
  const auto all = verify_mesh(psc, good);
  for (const auto& chk : all.checks) EXPECT_NE(chk.status, CheckStatus::Fail) << chk.name << "\n" << describe(chk);
  for (const auto& row : all.find("topology")->details["elements"])
    if (row["element"] == "volume:0") {
      EXPECT_EQ(row["input_betti"], nlohmann::json::array({1, 0, 1, 0}));
    }
  VerifyOptions o;
  o.checks = {"tbp"};
  o.max_findings = 1000;
  const auto r = verify_mesh(psc, mesh, o);
  const auto& t = r.checks.at(0);
  EXPECT_EQ(t.status, CheckStatus::Fail);
  EXPECT_GT(t.count("face-meets-non-incident-elements", "patch:0"), 0) << describe(t);
  EXPECT_GT(t.figure("violations_k1_p2"), 0.0) << describe(t);
  bool names_both = false;
  for (const auto& f : t.findings)
    if (f.kind == "face-meets-non-incident-elements" && f.simplex.size() == 3)
      names_both = names_both || (f.message.find("patch:0, patch:1") != std::string::npos);
  EXPECT_TRUE(names_both) << describe(t);
}

// A helix from corner:0 to corner:1 (its radius varies, so the sample has
// no screw symmetry, whose cospherical points would make the diagram
// degenerate), sampled every `step` polyline vertices with balls of radius
// `ratio` times the distance to the next sample.
testing::Case helix_case(int step, double ratio) {
  testing::Case c;
  Psc& psc = c.psc;
  const int n = 400;
  Curve curve;
  for (int i = 0; i <= n; ++i) {
    const double t = 4 * M_PI * i / n;
    const double r = 1 + 0.1 * std::sin(0.7 * t);
    psc.vertices.push_back({r * std::cos(t), r * std::sin(t), 0.15 * t});
    curve.vertices.push_back(i);
  }
  psc.corners = {0, n};
  psc.curves.push_back(curve);
  std::vector<int> ids;
  for (int i = 0; i <= n; i += step) ids.push_back(i);
  if (n % step) ids.push_back(n);
  std::vector<Point3> pts;
  std::vector<double> weights;
  for (size_t k = 0; k < ids.size(); ++k) {
    const auto& p = psc.vertices[ids[k]];
    const auto& q = psc.vertices[ids[k + 1 < ids.size() ? k + 1 : k - 1]];
    pts.push_back(p);
    weights.push_back(ratio * std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
  }
  c.mesh = oracle_restricted_mesh(psc, pts, weights);
  return c;
}

TEST(Tbp, DenseWeightedHelixPasses) {
  const auto c = helix_case(4, 0.6);
  EXPECT_EQ(c.mesh.edges.size(), 100u) << describe(*verify_mesh(c.psc, c.mesh).find("tbp"));
  EXPECT_EQ(c.mesh.corners.size(), 2u);
  const auto r = verify_mesh(c.psc, c.mesh);
  for (const auto& chk : r.checks) EXPECT_NE(chk.status, CheckStatus::Fail) << chk.name << "\n" << describe(chk);
}

TEST(Tbp, CellMeetingTheHelixTwiceFails) {
  // The two corners, a point on the axis (its cell takes the helix around
  // t = pi and t = 3 pi, while the corners' cells take it around t = 2 pi),
  // and a far point so the points span space.
  auto c = helix_case(4, 0.6);
  const std::vector<Point3> pts = {c.psc.vertices[0], c.psc.vertices[400], {0, 0, 0.6}, {0, 5, 0.3}};
  c.mesh = oracle_restricted_mesh(c.psc, pts, {0, 0, 0, 0});
  VerifyOptions o;
  o.checks = {"tbp"};
  const auto r = verify_mesh(c.psc, c.mesh, o);
  const auto& t = r.checks.at(0);
  EXPECT_EQ(t.status, CheckStatus::Fail) << describe(t);
  // The axis point's cell, and the corners' cells, which the helix leaves and re-enters.
  ASSERT_EQ(t.count("cell-meets-curve-in-several-arcs", "curve:0"), 3) << describe(t);
  std::vector<int> cells;
  for (const auto& f : t.findings)
    if (f.kind == "cell-meets-curve-in-several-arcs") cells.push_back(f.simplex.at(0));
  EXPECT_EQ(cells, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(t.figure("violations_k3_j1"), 3.0);
  EXPECT_EQ(t.count("facet-meets-curve-more-than-once", "curve:0"), 2) << describe(t);
}

TEST(Tbp, NotApplicableWithoutWeights) {
  auto c = blob_case();
  c.mesh.has_weights = false;
  VerifyOptions o;
  o.checks = {"tbp"};
  const auto r = verify_mesh(c.psc, c.mesh, o);
  EXPECT_EQ(r.checks.at(0).status, CheckStatus::NotApplicable);
  EXPECT_TRUE(r.passed());
  ASSERT_FALSE(r.checks.at(0).notes.empty());
  EXPECT_NE(r.checks.at(0).notes[0].find("no weights"), std::string::npos);
}

}  // namespace
}  // namespace delpsc
