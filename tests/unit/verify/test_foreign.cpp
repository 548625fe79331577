// Foreign meshes (as CGAL Mesh_3 or TetGen write them: Medit, no weights,
// labels that are not ours, maybe no edges or corners): cells are assigned
// to elements by geometry, tbp is not applicable, and the report says so.
// Also `delpsc verify` end to end on such a file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures.h"
#include "peers/tetgen.h"
#include "psc/geometry.h"
#include "psc/import_surface.h"
#include "psc/mesh_io.h"
#include "psc/psc_json.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

using testing::describe;

// The cube's mesh as TetGen would give it: no corners, no edges, every
// triangle and tetrahedron labelled 0 (or 1-based markers of its own).
StratifiedMesh foreign_cube(const testing::Case& c) {
  StratifiedMesh m = c.mesh;
  m.corners.clear();
  m.edges.clear();
  for (auto& t : m.triangles) t.patch = 0;
  for (auto& t : m.tets) t.volume = 0;
  m.weights.clear();
  m.point_dimension.assign(m.points.size(), -1);
  m.has_weights = false;
  m.labels_trusted = false;
  return m;
}

TEST(Foreign, CellsAreAssignedByGeometryAndTbpIsNotApplicable) {
  const auto c = testing::make_cube(3);
  const auto r = verify_mesh(c.psc, foreign_cube(c));
  EXPECT_TRUE(r.labels_assigned_by_geometry);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("by geometry"), std::string::npos);
  for (const auto& chk : r.checks) {
    if (chk.name == "tbp") EXPECT_EQ(chk.status, CheckStatus::NotApplicable);
    else EXPECT_EQ(chk.status, CheckStatus::Pass) << chk.name << "\n" << describe(chk);
  }
  EXPECT_TRUE(r.passed());
  EXPECT_NE(report_to_table(r).find("by geometry"), std::string::npos);
}

TEST(Foreign, MutatedForeignMeshStillFails) {
  const auto c = testing::make_cube(3);
  auto m = foreign_cube(c);
  m.triangles.erase(m.triangles.begin() + 4);
  const auto r = verify_mesh(c.psc, m);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.find("boundary")->count("boundary-triangle-not-on-patch", "volume:0"), 0) << describe(*r.find("boundary"));
}

// A Medit file as TetGen writes it (1-based, its own markers).
std::string medit_text(const StratifiedMesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "MeshVersionFormatted 1\nDimension 3\nVertices\n" << m.points.size() << "\n";
  for (const auto& p : m.points) s << p[0] << " " << p[1] << " " << p[2] << " 0\n";
  s << "Triangles\n" << m.triangles.size() << "\n";
  for (const auto& t : m.triangles) s << t.v[0] + 1 << " " << t.v[1] + 1 << " " << t.v[2] + 1 << " 7\n";
  s << "Tetrahedra\n" << m.tets.size() << "\n";
  for (const auto& t : m.tets) s << t.v[0] + 1 << " " << t.v[1] + 1 << " " << t.v[2] + 1 << " " << t.v[3] + 1 << " 0\n";
  s << "End\n";
  return s.str();
}

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() / ("delpsc-verify-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

int run_command(const std::string& cmd, std::string* out) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (fgets(buf, sizeof buf, p)) *out += buf;
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Foreign, MeditFileIsReadAsForeign) {
  const auto c = testing::make_cube(3);
  TempDir dir;
  const auto file = (dir.path / "tetgen.mesh").string();
  std::ofstream(file) << medit_text(c.mesh);
  const StratifiedMesh m = read_mesh(file);
  EXPECT_FALSE(m.has_weights);
  EXPECT_FALSE(m.labels_trusted);
  const auto r = verify_mesh(c.psc, m);
  EXPECT_TRUE(r.labels_assigned_by_geometry);
  EXPECT_TRUE(r.passed()) << report_to_table(r);
}

TEST(Foreign, CommandLine) {
  const auto c = testing::make_cube(3);
  TempDir dir;
  const auto psc = (dir.path / "cube.psc.json").string();
  const auto good = (dir.path / "good.mesh").string();
  const auto bad = (dir.path / "bad.mesh").string();
  const auto json = (dir.path / "report.json").string();
  write_psc_json(c.psc, psc);
  std::ofstream(good) << medit_text(c.mesh);
  auto broken = c.mesh;
  broken.tets.push_back(broken.tets[0]);
  std::ofstream(bad) << medit_text(broken);
  const std::string bin = DELPSC_BINARY;

  std::string out;
  EXPECT_EQ(run_command(bin + " verify " + psc + " " + good + " --json " + json, &out), 0) << out;
  EXPECT_NE(out.find("by geometry"), std::string::npos) << out;
  EXPECT_NE(out.find("n/a"), std::string::npos) << out;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_TRUE(j["labels_assigned_by_geometry"].get<bool>());

  out.clear();
  EXPECT_EQ(run_command(bin + " verify " + psc + " " + bad + " --checks manifold", &out), 1) << out;
  EXPECT_NE(out.find("duplicate-tet"), std::string::npos) << out;

  out.clear();
  EXPECT_EQ(run_command(bin + " verify " + psc + " " + good + " --checks nonsense", &out), 2) << out;
  out.clear();
  EXPECT_EQ(run_command(bin + " verify " + psc + " " + (dir.path / "missing.mesh").string(), &out), 2) << out;
}

// A flat disk bounded by a 60-gon (a closed curve), meshed as a foreign
// file would be: a hexagon on the curve, no edges. The hexagon's sides leave
// the curve by 0.134 of their length, yet they join consecutive vertices
// along it, so they are the curve's mesh; the diagonals of a fan without a
// center join vertices that are not consecutive and are not.
Psc disk_psc() {
  Psc psc;
  Curve circle;
  circle.closed = true;
  Patch disk;
  psc.vertices.push_back({0, 0, 0});
  for (int i = 0; i < 60; ++i) {
    const double t = 2 * M_PI * i / 60;
    psc.vertices.push_back({std::cos(t), std::sin(t), 0});
    circle.vertices.push_back(i + 1);
    disk.triangles.push_back({0, i + 1, (i + 1) % 60 + 1});
  }
  psc.curves.push_back(circle);
  psc.patches.push_back(disk);
  return psc;
}

TEST(Foreign, CoarseChordsOfACurvedCurveAreItsEdges) {
  const Psc psc = disk_psc();
  StratifiedMesh m;
  m.labels_trusted = false;
  m.has_weights = false;
  for (int k = 0; k < 6; ++k) m.points.push_back(psc.vertices[1 + 10 * k]);
  m.point_dimension.assign(m.points.size(), -1);
  // A fan from vertex 0: sides (0,1) ... (5,0) and diagonals (0,2), (0,3), (0,4).
  for (int k = 1; k + 1 < 6; ++k) m.triangles.push_back({{0, k, k + 1}, 0});
  const auto r = verify_mesh(psc, m);
  for (const auto& chk : r.checks) {
    if (chk.name != "tbp") {
      EXPECT_EQ(chk.status, CheckStatus::Pass) << chk.name << "\n" << describe(chk);
    }
  }
  bool six = false;
  for (const auto& n : r.notes) six = six || n.find("no edges: 6 edges") != std::string::npos;
  EXPECT_TRUE(six) << (r.notes.size() > 1 ? r.notes[1] : "");
  // Without side (0, 1) (vertex 1 still meshed), the gap is named.
  m.triangles = {{{1, 2, 3}, 0}, {{1, 3, 4}, 0}, {{1, 4, 5}, 0}, {{0, 4, 5}, 0}};
  const auto broken = verify_mesh(psc, m);
  EXPECT_EQ(broken.find("boundary")->count("curve-gap", "curve:0"), 1) << describe(*broken.find("boundary"));
}

// Why TetGen's output of part fails `vertices` at the default tolerance:
// TetGen merges adjacent facets it finds coplanar and puts Steiner points on
// the merged facets, off the (slightly curved) input triangles; with -M
// (merge_coplanar_facets = false) they lie on the input to round-off.
TEST(Foreign, TetgenSteinerPointsLeaveThePatchesOnlyWhereTetgenMergesFacets) {
  const Psc psc = load_psc(std::string(DELPSC_CGAL_DATA) + "/part.off");
  TetgenOptions options;
  const double lambda = 0.05 * bounding_box(psc.vertices).diagonal();
  options.max_volume = 8 * lambda * lambda * lambda / (9 * std::sqrt(3.0));
  VerifyOptions v;
  v.checks = {"vertices"};
  const PeerRun merged = run_tetgen_on_psc(psc, options);
  ASSERT_TRUE(merged.ok) << merged.message;
  const auto a = verify_mesh(psc, merged.mesh, v).checks.at(0);
  EXPECT_EQ(a.status, CheckStatus::Fail);
  EXPECT_GT(a.count("vertex-off-patch"), 0) << describe(a);
  EXPECT_GT(a.figure("max_patch_distance_rel"), 1e-6);
  EXPECT_LT(a.figure("max_patch_distance_rel"), 1e-5);
  options.merge_coplanar_facets = false;
  const PeerRun kept = run_tetgen_on_psc(psc, options);
  ASSERT_TRUE(kept.ok) << kept.message;
  EXPECT_NE(kept.command.find("-pMq"), std::string::npos) << kept.command;
  const auto b = verify_mesh(psc, kept.mesh, v).checks.at(0);
  EXPECT_EQ(b.status, CheckStatus::Pass) << describe(b);
  EXPECT_LT(b.figure("max_patch_distance_rel"), 1e-12);
}

// The real thing: CGAL Mesh_3 on fandisk and TetGen on part, run through
// `delpsc peer`, judged by `delpsc verify`. TetGen's Steiner points on its
// merged facets sit about 1.3e-6 diagonals off part's patches (see above),
// so it is judged at 1e-5 (the default 1e-6 names those vertices).
TEST(Foreign, CgalMesh3AndTetgenOutputsOnCadModels) {
  TempDir dir;
  const std::string bin = DELPSC_BINARY;
  const std::string data = DELPSC_CGAL_DATA;
  const auto d = dir.path.string();
  std::string out;
  ASSERT_EQ(run_command(bin + " import " + data + "/fandisk.off -o " + d + "/fandisk.psc.json", &out), 0) << out;
  ASSERT_EQ(run_command(bin + " peer cgal " + d + "/fandisk.psc.json -o " + d + "/fandisk.mesh --lambda-rel 0.05", &out), 0)
      << out;
  out.clear();
  EXPECT_EQ(run_command(bin + " verify " + d + "/fandisk.psc.json " + d + "/fandisk.mesh", &out), 0) << out;
  EXPECT_NE(out.find("by geometry"), std::string::npos) << out;

  ASSERT_EQ(run_command(bin + " import " + data + "/part.off -o " + d + "/part.psc.json", &out), 0) << out;
  ASSERT_EQ(run_command(bin + " peer tetgen " + d + "/part.psc.json -o " + d + "/part.mesh", &out), 0) << out;
  out.clear();
  EXPECT_EQ(run_command(bin + " verify " + d + "/part.psc.json " + d + "/part.mesh --tolerance 1e-5", &out), 0) << out;
  EXPECT_NE(out.find("no edges"), std::string::npos) << out;  // TetGen writes none: derived from the triangles
}

}  // namespace
}  // namespace delpsc
