#include <gtest/gtest.h>

#include <algorithm>

#include "mesher/tet_quality.h"
#include "peers/cgal_mesh3.h"
#include "peers/gmsh.h"
#include "peers/tetgen.h"
#include "generators/generators.h"
#include "verify/verify.h"
#include "support/cube_fixture.h"

namespace delpsc {
namespace {

bool inside_unit_cube(const Point3& p) {
  for (double c : p)
    if (c < -1e-9 || c > 1 + 1e-9) return false;
  return true;
}

TEST(Tetgen, MeshesTheCubeAndKeepsPatchMarkers) {
  const PeerRun run = run_tetgen_on_psc(testing::unit_cube_psc(), {});
  ASSERT_TRUE(run.ok) << run.message;
  EXPECT_NE(run.command.find("-pq2"), std::string::npos) << run.command;
  EXPECT_GT(run.mesh.tets.size(), 0u);
  EXPECT_FALSE(run.mesh.has_weights);
  EXPECT_FALSE(run.mesh.labels_trusted);
  for (const Point3& p : run.mesh.points) EXPECT_TRUE(inside_unit_cube(p));
  for (const auto& t : run.mesh.triangles) {
    EXPECT_GE(t.patch, 0);
    EXPECT_LT(t.patch, 6);
  }
}

// -pYq on the input: the cube's 12 triangles stay, only interior points are added.
TEST(Tetgen, KeepsTheInputTrianglesWithY) {
  const PeerRun run = run_tetgen_on_psc(testing::unit_cube_psc(), {}, true);
  ASSERT_TRUE(run.ok) << run.message;
  EXPECT_EQ(run.tool, "tetgen-keep");
  EXPECT_NE(run.command.find("-pYq2"), std::string::npos) << run.command;
  EXPECT_EQ(run.mesh.triangles.size(), 12u);
}

TEST(Tetgen, PreservedSurfaceStaysAsGiven) {
  // The cube's own 12 triangles as a "surface output": -Y keeps them.
  StratifiedMesh surface;
  const Psc cube = testing::unit_cube_psc();
  surface.points = cube.vertices;
  for (size_t p = 0; p < cube.patches.size(); ++p)
    for (const auto& t : cube.patches[p].triangles) surface.triangles.push_back({t, static_cast<int>(p)});
  const PeerRun run = run_tetgen_on_surface(surface, {});
  ASSERT_TRUE(run.ok) << run.message;
  EXPECT_EQ(run.mesh.triangles.size(), 12u);
}

TEST(Tetgen, FailureIsReportedNotThrown) {
  TetgenOptions options;
  options.binary = "/nonexistent/tetgen";
  const PeerRun run = run_tetgen_on_psc(testing::unit_cube_psc(), options);
  EXPECT_FALSE(run.ok);
  EXPECT_NE(run.message.find("could not start"), std::string::npos) << run.message;
}

GmshOptions gmsh_size(double size, bool hxt) {
  GmshOptions o;
  o.size = size;
  o.hxt = hxt;
  return o;
}

TEST(Gmsh, MeshesTheCubeWithBothAlgorithms) {
  for (const bool hxt : {false, true}) {
    const PeerRun run = run_gmsh_on_psc(testing::unit_cube_psc(), gmsh_size(0.3, hxt));
    ASSERT_TRUE(run.ok) << run.message;
    EXPECT_EQ(run.tool, hxt ? "gmsh-hxt" : "gmsh");
    EXPECT_NE(run.command.find(hxt ? "HXT" : "Delaunay"), std::string::npos) << run.command;
    EXPECT_GT(run.mesh.tets.size(), 10u);
    EXPECT_GT(run.mesh.triangles.size(), 12u);  // the cube's faces, refined
    EXPECT_FALSE(run.mesh.has_weights);
    EXPECT_FALSE(run.mesh.labels_trusted);
    for (const Point3& p : run.mesh.points) EXPECT_TRUE(inside_unit_cube(p));
  }
}

TEST(Gmsh, RefusesWhatOneSurfaceLoopCannotHold) {
  Psc open = testing::unit_cube_psc();
  open.volumes.clear();
  for (Patch& p : open.patches) p.volumes = {-1, -1};
  const PeerRun run = run_gmsh_on_psc(open, gmsh_size(0.3, false));
  EXPECT_FALSE(run.ok);
  EXPECT_NE(run.message.find("one volume"), std::string::npos) << run.message;
}

TEST(Gmsh, FailureIsReportedNotThrown) {
  GmshOptions o = gmsh_size(0.3, false);
  o.binary = "/nonexistent/gmsh";
  const PeerRun run = run_gmsh_on_psc(testing::unit_cube_psc(), o);
  EXPECT_FALSE(run.ok);
  EXPECT_NE(run.message.find("could not start"), std::string::npos) << run.message;
}

TEST(CgalMesh3, MeshesTheCubeWithFeatures) {
  const PeerRun run = run_cgal_mesh3(testing::unit_cube_psc(), CgalMesh3Options::matched(0.3, 2.0));
  ASSERT_TRUE(run.ok) << run.message;
  EXPECT_GT(run.mesh.tets.size(), 10u);
  EXPECT_GT(run.mesh.edges.size(), 12u);  // the 12 cube edges, split
  EXPECT_EQ(run.mesh.corners.size(), 8u);
  for (const Point3& p : run.mesh.points) EXPECT_TRUE(inside_unit_cube(p));
}

// The bench's "cgal" has no cell size (DelPSC has none); "cgal-sized" adds
// one, which fills the volume with vertices.
TEST(CgalMesh3, MatchedCriteriaAreDelpscsOnly) {
  const CgalMesh3Options m = CgalMesh3Options::matched(0.2, 2.5, 40);
  EXPECT_DOUBLE_EQ(m.facet_size, 0.2);
  EXPECT_DOUBLE_EQ(m.edge_size, kDelpscCurveEdge * 0.2);
  EXPECT_DOUBLE_EQ(m.cell_radius_edge, 2.5);
  EXPECT_DOUBLE_EQ(m.feature_angle_deg, 40);
  EXPECT_DOUBLE_EQ(m.facet_angle, 25);
  EXPECT_DOUBLE_EQ(m.facet_distance, 0.02);
  EXPECT_EQ(m.cell_size, 0);
  const CgalMesh3Options s = CgalMesh3Options::sized(0.2, 2.5, 40);
  EXPECT_DOUBLE_EQ(s.facet_size, 0.2);
  EXPECT_DOUBLE_EQ(s.edge_size, m.edge_size);
  EXPECT_DOUBLE_EQ(s.cell_size, 0.2);
  const PeerRun a = run_cgal_mesh3(testing::unit_cube_psc(), m);
  const PeerRun b = run_cgal_mesh3(testing::unit_cube_psc(), s);
  ASSERT_TRUE(a.ok && b.ok) << a.message << b.message;
  EXPECT_GT(b.mesh.points.size(), a.mesh.points.size() + 10) << "cell_size should add interior vertices";
  EXPECT_GE(a.seconds_setup, 0);
  EXPECT_LE(a.seconds_setup, a.seconds);
}

double min_dihedral(const StratifiedMesh& m) {
  double best = 180;
  for (const auto& t : m.tets)
    best = std::min(best, mesher::min_dihedral_deg(m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]], m.points[t.v[3]]));
  return best;
}

// "cgal-opt": the same refinement, then CGAL's perturbation and exudation,
// timed apart and included in the whole time; it never makes the worst
// tetrahedron worse.
TEST(CgalMesh3, OptimisedRunsPerturbAndExude) {
  const CgalMesh3Options m = CgalMesh3Options::matched(0.25, 2.0);
  const CgalMesh3Options o = CgalMesh3Options::optimised(0.25, 2.0);
  EXPECT_FALSE(m.optimise);
  EXPECT_TRUE(o.optimise);
  EXPECT_DOUBLE_EQ(o.facet_size, m.facet_size);
  EXPECT_EQ(o.cell_size, 0);
  const PeerRun a = run_cgal_mesh3(testing::unit_cube_psc(), m);
  const PeerRun b = run_cgal_mesh3(testing::unit_cube_psc(), o);
  ASSERT_TRUE(a.ok && b.ok) << a.message << b.message;
  EXPECT_EQ(b.tool, "cgal-mesh3-opt");
  EXPECT_NE(b.command.find("perturb exude"), std::string::npos) << b.command;
  EXPECT_NE(a.command.find("no_perturb no_exude"), std::string::npos) << a.command;
  EXPECT_EQ(a.seconds_optimise, 0);
  EXPECT_GT(b.seconds_optimise, 0);
  EXPECT_LE(b.seconds_optimise, b.seconds);
  EXPECT_GE(min_dihedral(b.mesh), min_dihedral(a.mesh) - 1e-9);
}

// No volume: the complex domain meshes the surfaces alone.
TEST(CgalMesh3, MeshesAnOpenSurfaceThroughTheComplexDomain) {
  Psc open = testing::unit_cube_psc();
  open.volumes.clear();
  for (Patch& p : open.patches) p.volumes = {-1, -1};
  const PeerRun run = run_cgal_mesh3(open, CgalMesh3Options::matched(0.3, 2.0));
  ASSERT_TRUE(run.ok) << run.message;
  EXPECT_NE(run.command.find("polyhedral_complex"), std::string::npos) << run.command;
  EXPECT_TRUE(run.mesh.tets.empty());
  EXPECT_GT(run.mesh.triangles.size(), 12u);
  EXPECT_GT(run.mesh.edges.size(), 12u);
}

// Three volumes on one edge and a fin inside a volume (non-manifold): each
// volume is meshed where it is (the sides CGAL is given are the right ones),
// as the independent checks see it.
TEST(CgalMesh3, MeshesNonManifoldComplexesWithTheirVolumes) {
  for (const auto& [family, overrides] : {std::pair<std::string, ParamValues>{"multi-volume", {{"volumes", 3}}},
                                         std::pair<std::string, ParamValues>{"fin", {}}}) {
    const Psc psc = generate_psc(family, 1, overrides);
    const PeerRun run = run_cgal_mesh3(psc, CgalMesh3Options::matched(0.03 * bounding_box(psc.vertices).diagonal(), 2.0));
    ASSERT_TRUE(run.ok) << family << ": " << run.message;
    VerifyOptions options;
    options.checks = {"manifold", "boundary", "topology"};
    const VerifyReport report = verify_mesh(psc, run.mesh, options);
    for (const CheckResult& c : report.checks)
      EXPECT_EQ(c.status, CheckStatus::Pass) << family << " " << c.name << ": "
                                             << (c.findings.empty() ? "" : c.findings[0].message);
  }
}

}  // namespace
}  // namespace delpsc
