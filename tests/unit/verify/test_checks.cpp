// Each check on a mesh that passes it (the cube meshed by its own input
// discretization) and on mutated meshes that must fail it, with the exact
// failure asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.h"
#include "psc/validate.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

using testing::describe;

using testing::cube_vertex;
using testing::make_cube;

constexpr int kN = 3;

VerifyReport run(const testing::Case& c, std::vector<std::string> checks) {
  VerifyOptions o;
  o.checks = std::move(checks);
  o.max_findings = 1000;
  return verify_mesh(c.psc, c.mesh, o);
}

const CheckResult& get(const VerifyReport& r, const std::string& name) {
  const CheckResult* c = r.find(name);
  EXPECT_NE(c, nullptr) << name;
  return *c;
}

// The patch triangles of the cube's mesh on patch p.
std::vector<int> triangles_of(const StratifiedMesh& m, int p) {
  std::vector<int> out;
  for (size_t i = 0; i < m.triangles.size(); ++i)
    if (m.triangles[i].patch == p) out.push_back(static_cast<int>(i));
  return out;
}

TEST(Checks, CubeIsValidInput) {
  const auto c = make_cube(kN);
  EXPECT_TRUE(validate(c.psc).ok());
}

TEST(Checks, CubePassesEveryCheckButTbp) {
  const auto c = make_cube(kN);
  const auto r = run(c, {"vertices", "manifold", "boundary", "topology", "quality"});
  for (const auto& chk : r.checks) EXPECT_EQ(chk.status, CheckStatus::Pass) << chk.name << "\n" << describe(chk);
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(get(r, "vertices").figure("point_dimensions_checked"), static_cast<double>(c.mesh.points.size()));
  EXPECT_GT(get(r, "quality").figure("min_dihedral_deg"), 0.0);
  EXPECT_NEAR(get(r, "quality").figure("max_hausdorff_rel"), 0.0, 1e-12);
}

TEST(Checks, DeletedTriangleFailsBoundary) {
  auto c = make_cube(kN);
  // A triangle of patch:4 (z = 0) with no vertex on a curve.
  int t = -1;
  for (int i : triangles_of(c.mesh, 4)) {
    bool interior = true;
    for (int v : c.mesh.triangles[i].v) interior = interior && c.mesh.point_dimension[v] == 2;
    if (interior) t = i;
  }
  ASSERT_GE(t, 0);
  const auto removed = c.mesh.triangles[t];
  c.mesh.triangles.erase(c.mesh.triangles.begin() + t);
  const auto r = run(c, {"manifold", "boundary", "topology"});
  const auto& b = get(r, "boundary");
  EXPECT_EQ(b.status, CheckStatus::Fail);
  EXPECT_GE(b.count("boundary-edge-not-on-curve", "patch:4"), 1) << describe(b);
  EXPECT_EQ(b.count("boundary-triangle-not-on-patch", "volume:0"), 1) << describe(b);
  // The missing triangle is named by its vertices.
  std::vector<int> want(removed.v.begin(), removed.v.end());
  std::sort(want.begin(), want.end());
  bool named = false;
  for (const auto& f : b.findings)
    if (f.kind == "boundary-triangle-not-on-patch") named = f.simplex == want;
  EXPECT_TRUE(named);
  EXPECT_EQ(get(r, "topology").count("betti-mismatch", "patch:4"), 1);
  EXPECT_EQ(get(r, "manifold").status, CheckStatus::Pass) << describe(get(r, "manifold"));
}

TEST(Checks, FlippedTetFailsManifold) {
  auto c = make_cube(kN);
  std::swap(c.mesh.tets[5].v[0], c.mesh.tets[5].v[1]);
  const auto r = run(c, {"manifold", "boundary", "topology"});
  const auto& m = get(r, "manifold");
  EXPECT_EQ(m.count("inverted-tet", "volume:0"), 1) << describe(m);
  // The flipped tet has three interior faces (its fourth is on the boundary).
  EXPECT_EQ(m.count("inconsistent-orientation", "volume:0"), 3) << describe(m);
  EXPECT_EQ(m.total_findings, 4);
  EXPECT_EQ(get(r, "boundary").status, CheckStatus::Pass);
  EXPECT_EQ(get(r, "topology").status, CheckStatus::Pass);
}

TEST(Checks, DuplicatedTetFailsManifold) {
  auto c = make_cube(kN);
  c.mesh.tets.push_back(c.mesh.tets[2]);
  const auto r = run(c, {"manifold"});
  const auto& m = get(r, "manifold");
  EXPECT_EQ(m.count("duplicate-tet", "volume:0"), 1) << describe(m);
  EXPECT_EQ(m.status, CheckStatus::Fail);
}

TEST(Checks, VertexMovedOffPatchFailsVertices) {
  auto c = make_cube(kN);
  const int v = cube_vertex(c.psc, kN, 1, 1, 0);  // interior to patch:4 (z = 0)
  ASSERT_GE(v, 0);
  c.mesh.points[v][2] += 0.05;  // into the volume, off the face
  const auto r = run(c, {"vertices"});
  const auto& x = get(r, "vertices");
  EXPECT_EQ(x.count("vertex-off-patch", "patch:4"), 1) << describe(x);
  EXPECT_EQ(x.count("point-dimension-mismatch"), 1) << describe(x);
  EXPECT_EQ(x.total_findings, 2);
  EXPECT_EQ(x.findings[0].simplex, std::vector<int>{v});
  EXPECT_NEAR(x.figure("max_patch_distance_rel"), 0.05 / std::sqrt(3.0), 1e-9);
}

TEST(Checks, VertexMovedOutsideFailsVolume) {
  auto c = make_cube(kN);
  const int v = cube_vertex(c.psc, kN, 1, 1, 0);
  c.mesh.points[v][2] -= 0.05;
  const auto r = run(c, {"vertices"});
  EXPECT_EQ(get(r, "vertices").count("vertex-outside-volume", "volume:0"), 1) << describe(get(r, "vertices"));
}

TEST(Checks, EdgeJoiningNonAdjacentCurvePointsFailsBoundary) {
  auto c = make_cube(kN);
  // curve:0 runs 0..3 along x; replace its first two edges by one skipping a vertex.
  std::vector<StratifiedMesh::Edge> edges;
  int a = -1, b = -1;
  for (const auto& e : c.mesh.edges) {
    if (e.curve == 0 && a < 0) { a = e.v[0]; continue; }
    if (e.curve == 0 && b < 0) { b = e.v[1]; edges.push_back({{a, b}, 0}); continue; }
    edges.push_back(e);
  }
  c.mesh.edges = edges;
  const auto r = run(c, {"boundary", "manifold"});
  const auto& x = get(r, "boundary");
  EXPECT_EQ(x.count("non-adjacent-edge", "curve:0"), 1) << describe(x);
  EXPECT_EQ(x.count("curve-gap", "curve:0"), 2) << describe(x);
  bool named = false;
  for (const auto& f : x.findings)
    if (f.kind == "non-adjacent-edge") named = f.simplex == std::vector<int>{std::min(a, b), std::max(a, b)};
  EXPECT_TRUE(named);
  EXPECT_EQ(get(r, "manifold").status, CheckStatus::Pass) << describe(get(r, "manifold"));
}

TEST(Checks, PatchWithExtraHandleFailsTopology) {
  auto c = make_cube(6);
  // Two vertex-disjoint triangles inside patch:4, replaced by a tube joining their boundaries.
  const auto tris = triangles_of(c.mesh, 4);
  auto is_interior = [&](int t) {
    for (int v : c.mesh.triangles[t].v)
      if (c.mesh.point_dimension[v] != 2) return false;
    return true;
  };
  int t1 = -1, t2 = -1;
  for (int t : tris) {
    if (!is_interior(t)) continue;
    if (t1 < 0) { t1 = t; continue; }
    // Far enough apart that the tube adds no edge the surface already has.
    bool disjoint = true;
    for (int v : c.mesh.triangles[t].v)
      for (int w : c.mesh.triangles[t1].v) {
        const auto& p = c.mesh.points[v];
        const auto& q = c.mesh.points[w];
        disjoint = disjoint && std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) > 0.35;
      }
    if (disjoint) { t2 = t; break; }
  }
  ASSERT_GE(t2, 0);
  const auto A = c.mesh.triangles[t1].v, B = c.mesh.triangles[t2].v;
  c.mesh.triangles.erase(c.mesh.triangles.begin() + std::max(t1, t2));
  c.mesh.triangles.erase(c.mesh.triangles.begin() + std::min(t1, t2));
  for (int i = 0; i < 3; ++i) {
    const int a0 = A[i], a1 = A[(i + 1) % 3], b0 = B[(3 - i) % 3], b1 = B[(2 - i + 3) % 3];
    c.mesh.triangles.push_back({{a0, a1, b1}, 4});
    c.mesh.triangles.push_back({{a0, b1, b0}, 4});
  }
  const auto r = run(c, {"topology", "manifold"});
  const auto& x = get(r, "topology");
  EXPECT_EQ(x.count("betti-mismatch", "patch:4"), 1) << describe(x);
  EXPECT_EQ(x.count("euler-mismatch", "patch:4"), 1) << describe(x);
  EXPECT_EQ(get(r, "manifold").count("edge-in-three-triangles"), 0) << describe(get(r, "manifold"));
  EXPECT_EQ(get(r, "manifold").count("vertex-link-not-disk", "patch:4"), 0) << describe(get(r, "manifold"));
  const auto& table = x.details["elements"];
  for (const auto& row : table)
    if (row["element"] == "patch:4") {
      EXPECT_EQ(row["mesh_betti"], nlohmann::json::array({1, 2, 0}));
      EXPECT_EQ(row["input_betti"], nlohmann::json::array({1, 0, 0}));
    }
}

TEST(Checks, PinchedVertexFailsManifold) {
  auto c = make_cube(kN);
  // A second fan at an interior vertex of patch:4: its link becomes two cycles.
  const int v = cube_vertex(c.psc, kN, 1, 1, 0);
  const int base = static_cast<int>(c.mesh.points.size());
  for (int i = 0; i < 3; ++i) {
    c.mesh.points.push_back({0.3 + 0.01 * i, 0.35, 0.0});
    c.mesh.weights.push_back(0);
    c.mesh.point_dimension.push_back(2);
  }
  for (int i = 0; i < 3; ++i) c.mesh.triangles.push_back({{v, base + i, base + (i + 1) % 3}, 4});
  const auto r = run(c, {"manifold"});
  const auto& x = get(r, "manifold");
  EXPECT_EQ(x.count("vertex-link-not-disk", "patch:4"), 1) << describe(x);
  EXPECT_EQ(x.findings.at(0).simplex, std::vector<int>{v});
}

TEST(Checks, TriangleInTwoPatchesAndEmptyElement) {
  auto c = make_cube(kN);
  for (auto& t : c.mesh.triangles)
    if (t.patch == 5) t.patch = 4;
  const auto r = run(c, {"manifold"});
  EXPECT_EQ(get(r, "manifold").count("empty-element", "patch:5"), 1);
}

TEST(Checks, CurveWithGapFailsManifoldAndTopology) {
  auto c = make_cube(kN);
  for (size_t i = 0; i < c.mesh.edges.size(); ++i)
    if (c.mesh.edges[i].curve == 3) {
      c.mesh.edges.erase(c.mesh.edges.begin() + static_cast<long>(i) + 1);  // the middle edge of curve:3
      break;
    }
  const auto r = run(c, {"manifold", "topology", "boundary"});
  EXPECT_EQ(get(r, "manifold").count("curve-disconnected", "curve:3"), 1);
  EXPECT_EQ(get(r, "topology").count("betti-mismatch", "curve:3"), 1);
  EXPECT_EQ(get(r, "boundary").count("curve-gap", "curve:3"), 1);
  EXPECT_EQ(get(r, "boundary").count("curve-end-not-corner", "curve:3"), 2);
}

TEST(Checks, CornerCellOnADetachedVertexFailsIncidences) {
  auto c = make_cube(kN);
  // corner:0 (the origin) now names a fresh vertex at the same place, used by no cell.
  c.mesh.points.push_back(c.mesh.points[c.mesh.corners[0].vertex]);
  c.mesh.weights.push_back(0);
  c.mesh.point_dimension.push_back(0);
  c.mesh.corners[0].vertex = static_cast<int>(c.mesh.points.size()) - 1;
  const auto r = run(c, {"vertices", "topology", "boundary"});
  EXPECT_EQ(get(r, "vertices").status, CheckStatus::Pass) << describe(get(r, "vertices"));
  const auto& t = get(r, "topology");
  for (const char* p : {"patch:0", "patch:2", "patch:4"}) EXPECT_EQ(t.count("incidence-mismatch", p), 1) << p << describe(t);
  EXPECT_EQ(t.count("betti-mismatch", "complex"), 1) << describe(t);
  EXPECT_EQ(get(r, "boundary").count("curve-corner-not-end"), 3) << describe(get(r, "boundary"));
}

TEST(Checks, QualityThresholds) {
  const auto c = make_cube(kN);
  VerifyOptions o;
  o.checks = {"quality"};
  o.quality.min_dihedral_deg = 89;  // the cone tets have sharper angles
  const auto r = verify_mesh(c.psc, c.mesh, o);
  EXPECT_EQ(r.checks.at(0).status, CheckStatus::Fail);
  EXPECT_GT(r.checks.at(0).count("dihedral-below-threshold"), 0);
}

// The figures a meshing person looks at first: median dihedral, and the
// share of tetrahedra whose smallest dihedral is below 5 and 10 degrees,
// here made to count exactly one flattened tetrahedron.
TEST(Checks, QualitySharesCountSlivers) {
  auto c = make_cube(kN);
  VerifyOptions o;
  o.checks = {"quality"};
  const auto before = verify_mesh(c.psc, c.mesh, o);
  const CheckResult& q = before.checks.at(0);
  EXPECT_EQ(q.figure("share_tets_below_5deg"), 0.0);
  EXPECT_GT(q.figure("median_dihedral_deg"), q.figure("min_dihedral_deg"));
  ASSERT_TRUE(q.details.contains("tet_min_dihedral_deg"));
  // A tetrahedron of four nearly coplanar points: all its dihedrals are near 0 or 180.
  const int base = static_cast<int>(c.mesh.points.size());
  c.mesh.points.push_back({0, 0, 0});
  c.mesh.points.push_back({1, 0, 0});
  c.mesh.points.push_back({0, 1, 0});
  c.mesh.points.push_back({1, 1, 1e-4});
  c.mesh.weights.resize(c.mesh.points.size(), 0.0);
  c.mesh.point_dimension.resize(c.mesh.points.size(), 3);
  c.mesh.tets.push_back({{base, base + 1, base + 2, base + 3}, 0});
  const auto after = verify_mesh(c.psc, c.mesh, o);
  const CheckResult& s = after.checks.at(0);
  const double tets = s.figure("tets");
  EXPECT_DOUBLE_EQ(s.figure("share_tets_below_5deg"), 1.0 / tets);
  EXPECT_DOUBLE_EQ(s.figure("share_tets_below_10deg"), 1.0 / tets);
  EXPECT_LT(s.figure("min_dihedral_deg"), 0.1);
  EXPECT_EQ(s.details["tet_min_dihedral_deg"]["histogram"]["counts"][0].get<long>(), 1);
}

TEST(Checks, BadInputThrows) {
  auto c = make_cube(kN);
  VerifyOptions o;
  o.checks = {"nonsense"};
  EXPECT_THROW(verify_mesh(c.psc, c.mesh, o), std::exception);
  c.mesh.triangles[0].v[0] = 100000;
  EXPECT_THROW(verify_mesh(c.psc, c.mesh), std::exception);
  auto d = make_cube(kN);
  d.mesh.triangles[0].patch = 17;
  EXPECT_THROW(verify_mesh(d.psc, d.mesh), std::exception);
}

TEST(Checks, ReportJsonAndTable) {
  auto c = make_cube(kN);
  c.mesh.tets.push_back(c.mesh.tets[2]);
  const auto r = run(c, {"manifold", "quality"});
  const auto j = report_to_json(r);
  EXPECT_FALSE(j["passed"].get<bool>());
  EXPECT_EQ(j["checks"][0]["name"], "manifold");
  EXPECT_EQ(j["checks"][0]["status"], "fail");
  EXPECT_EQ(j["checks"][0]["findings"][0]["kind"], "duplicate-tet");
  const std::string table = report_to_table(r);
  EXPECT_NE(table.find("duplicate-tet"), std::string::npos);
  EXPECT_NE(table.find("FAILED"), std::string::npos);
}

}  // namespace
}  // namespace delpsc
