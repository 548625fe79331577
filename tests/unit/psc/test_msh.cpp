// Gmsh .msh: delpsc's own files round-trip with labels and weights; files
// written by Gmsh itself (made here from a .geo, in formats 2.2 and 4.1,
// ASCII and binary) are read alike; hostile files are refused with the rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "psc/errors.h"
#include "psc/mesh_io.h"
#include "small_mesh.h"

namespace delpsc {
namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/msh_" + name; }

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

using testing::small_mesh;

// Cells as sorted (label, corner coordinates) rows: the writer groups cells by
// element, and Gmsh may number nodes otherwise. Coordinates to 1e-12: Gmsh's
// ASCII files round the last digit its binary files keep.
double rounded(double x) { return std::round(x * 1e12) / 1e12; }
template <typename Cells, typename Label>
std::vector<std::vector<double>> canonical(const StratifiedMesh& m, const Cells& cells, Label label) {
  std::vector<std::vector<double>> out;
  for (const auto& c : cells) {
    std::vector<Point3> corners;
    for (int v : c.v) corners.push_back(m.points[v]);
    std::sort(corners.begin(), corners.end());
    std::vector<double> row{static_cast<double>(label(c))};
    for (const Point3& p : corners)
      for (double x : p) row.push_back(rounded(x));
    out.push_back(row);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same_cells(const StratifiedMesh& a, const StratifiedMesh& b) {
  std::vector<std::vector<double>> ca, cb;
  for (const auto& c : a.corners) ca.push_back({static_cast<double>(c.corner), rounded(a.points[c.vertex][0]), rounded(a.points[c.vertex][1]), rounded(a.points[c.vertex][2])});
  for (const auto& c : b.corners) cb.push_back({static_cast<double>(c.corner), rounded(b.points[c.vertex][0]), rounded(b.points[c.vertex][1]), rounded(b.points[c.vertex][2])});
  std::sort(ca.begin(), ca.end());
  std::sort(cb.begin(), cb.end());
  EXPECT_EQ(ca, cb);
  auto curve = [](const auto& e) { return e.curve; };
  auto patch = [](const auto& t) { return t.patch; };
  auto volume = [](const auto& t) { return t.volume; };
  EXPECT_EQ(canonical(a, a.edges, curve), canonical(b, b.edges, curve));
  EXPECT_EQ(canonical(a, a.triangles, patch), canonical(b, b.triangles, patch));
  EXPECT_EQ(canonical(a, a.tets, volume), canonical(b, b.tets, volume));
}

TEST(Msh, RoundTripKeepsLabelsWeightsAndDimensions) {
  const std::string path = temp_path("round.msh");
  const StratifiedMesh m = small_mesh();
  write_mesh(m, path);
  const StratifiedMesh r = read_mesh(path);
  EXPECT_EQ(r.points, m.points);
  EXPECT_EQ(r.weights, m.weights);
  EXPECT_EQ(r.point_dimension, m.point_dimension);
  EXPECT_TRUE(r.has_weights);
  EXPECT_TRUE(r.labels_trusted);
  expect_same_cells(m, r);
}

TEST(Msh, ForeignLabelsStayForeign) {
  const std::string path = temp_path("foreign.msh");
  StratifiedMesh m = small_mesh();
  m.labels_trusted = false;
  m.has_weights = false;
  write_mesh(m, path);
  const StratifiedMesh r = read_mesh(path);
  EXPECT_FALSE(r.labels_trusted);
  EXPECT_FALSE(r.has_weights);
  expect_same_cells(m, r);
}

// ---- Files written by Gmsh ---------------------------------------------

int run(const std::string& command) { return std::system((command + " > /dev/null 2>&1").c_str()); }

// A unit cube meshed by Gmsh; `names` gives the physical groups.
std::string gmsh_cube(const std::string& tag, const std::string& format, bool binary, const std::string& names) {
  const std::string geo = temp_path(tag + ".geo"), out = temp_path(tag + (format == "mesh" ? ".mesh" : ".msh"));
  write_text(geo, "SetFactory(\"Built-in\");\n"
                  "Point(1)={0,0,0,0.4}; Point(2)={1,0,0,0.4}; Point(3)={1,1,0,0.4}; Point(4)={0,1,0,0.4};\n"
                  "Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};\n"
                  "Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};\n"
                  "Extrude {0,0,1} { Surface{1}; }\n" + names);
  const std::string cmd = "gmsh -3 " + geo + " -o " + out + (format == "mesh" ? "" : " -format " + format) +
                          (binary ? " -bin" : "");
  EXPECT_EQ(run(cmd), 0) << cmd << " (gmsh is installed by scripts/setup.sh)";
  return out;
}

const char* kFreeNames = "Physical Volume(\"solid\", 7) = {1};\nPhysical Surface(\"bottom\", 3) = {1};\n";

TEST(Msh, ReadsWhatGmshWritesInEveryFormat) {
  const StratifiedMesh ref = read_mesh(gmsh_cube("c41", "msh41", false, kFreeNames));
  EXPECT_FALSE(ref.labels_trusted);
  EXPECT_FALSE(ref.has_weights);
  ASSERT_GT(ref.tets.size(), 10u);
  ASSERT_GT(ref.triangles.size(), 0u);
  for (const auto& t : ref.triangles) EXPECT_EQ(t.patch, 2);  // the bottom face only: Gmsh saves the physical groups
  for (const auto& t : ref.tets) EXPECT_EQ(t.volume, 6);      // physical tag 7 minus one
  for (const auto& [name, format, binary] : {std::tuple{"c41b", "msh41", true}, std::tuple{"c22", "msh22", false},
                                             std::tuple{"c22b", "msh22", true}}) {
    SCOPED_TRACE(name);
    expect_same_cells(ref, read_mesh(gmsh_cube(name, format, binary, kFreeNames)));
  }
  // Gmsh's Medit writer too (the Medit reader).
  const StratifiedMesh medit = read_mesh(gmsh_cube("cm", "mesh", false, kFreeNames));
  EXPECT_EQ(medit.tets.size(), ref.tets.size());
}

TEST(Msh, GroupsNamedAsDelpscNamesThemAreTrusted) {
  const std::string names = "Physical Volume(\"volume:0\", 1) = {1};\nPhysical Surface(\"patch:2\", 3) = {1};\n";
  const StratifiedMesh m = read_mesh(gmsh_cube("named", "msh41", true, names));
  EXPECT_TRUE(m.labels_trusted);
  for (const auto& t : m.triangles) EXPECT_EQ(t.patch, 2);
}

TEST(Msh, GmshKeepsDelpscsLabelsWhenItResavesAFile) {
  const std::string ours = temp_path("ours.msh"), resaved = temp_path("resaved.msh");
  write_mesh(small_mesh(), ours);
  ASSERT_EQ(run("gmsh " + ours + " -0 -format msh22 -o " + resaved), 0);
  const StratifiedMesh r = read_mesh(resaved);
  EXPECT_TRUE(r.labels_trusted);
  EXPECT_FALSE(r.has_weights);  // Gmsh drops the views when it saves the mesh alone
  expect_same_cells(small_mesh(), r);
}

// ---- Hostile files ------------------------------------------------------

std::string rule_of(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name + ".msh");
  write_text(path, text);
  try {
    read_mesh(path);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    return e.rule();
  }
  return "accepted";
}

const std::string kHead = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
const std::string kNodes = "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n";
std::string elements(const std::string& block) { return "$Elements\n1 1 1 1\n" + block + "$EndElements\n"; }

TEST(Msh, RefusesHostileFilesNamingTheRule) {
  EXPECT_EQ(rule_of("good", kHead + kNodes + elements("3 1 4 1\n1 1 2 3 4\n")), "accepted");
  EXPECT_EQ(rule_of("version", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n"), "msh-version");
  EXPECT_EQ(rule_of("claimed", kHead + "$Nodes\n1 1000000000000 1 1000000000000\n$EndNodes\n"), "claimed-count");
  EXPECT_EQ(rule_of("quad", kHead + kNodes + elements("2 1 3 1\n1 1 2 3 4\n")), "msh-non-simplicial");
  EXPECT_EQ(rule_of("order2", kHead + kNodes + elements("2 1 9 1\n1 1 2 3 4 1 2\n")), "msh-element-type");
  EXPECT_EQ(rule_of("node-tag", kHead + kNodes + elements("3 1 4 1\n1 1 2 3 9\n")), "msh-node-tag");
  EXPECT_EQ(rule_of("twice", kHead + kNodes + elements("3 1 4 1\n1 1 2 3 3\n")), "msh-degenerate-element");
  EXPECT_EQ(rule_of("count", kHead + "$Nodes\n1 5 1 5\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n"),
            "msh-count");
  EXPECT_EQ(rule_of("dup", kHead + "$Nodes\n1 2 1 2\n3 1 0 2\n1\n1\n0 0 0\n1 0 0\n$EndNodes\n"), "msh-duplicate-node");
  EXPECT_EQ(rule_of("nan", kHead + "$Nodes\n1 1 1 1\n3 1 0 1\n1\nnan 0 0\n$EndNodes\n"), "msh-finite");
  EXPECT_EQ(rule_of("no-end", kHead + "$Nodes\n1 1 1 1\n3 1 0 1\n1\n0 0 0\n"), "msh-syntax");
  EXPECT_EQ(rule_of("no-elements", kHead + kNodes), "msh-syntax");
  EXPECT_EQ(rule_of("bad-tag", kHead + kNodes + elements("3 x 4 1\n1 1 2 3 4\n")), "msh-syntax");
  EXPECT_EQ(rule_of("empty", ""), "msh-syntax");
}

// A tag's label is the tag minus one; the smallest int32 tag made that
// overflow (UB found by the msh harness). Tags below 1 label no element.
TEST(Msh, TagsBelowOneLabelNoElement) {
  for (const char* tag : {"-2147483648", "0", "-5"}) {
    const std::string path = temp_path(std::string("tag") + tag + ".msh");
    write_text(path, kHead + kNodes + elements(std::string("3 ") + tag + " 4 1\n1 1 2 3 4\n"));
    const StratifiedMesh m = read_mesh(path);
    ASSERT_EQ(m.tets.size(), 1u) << tag;
    EXPECT_EQ(m.tets[0].volume, -1) << tag;
  }
  const std::string path = temp_path("tag7.msh");
  write_text(path, kHead + kNodes + elements("3 7 4 1\n1 1 2 3 4\n"));
  EXPECT_EQ(read_mesh(path).tets[0].volume, 6);
}

TEST(Msh, RefusesTruncatedBinaryBlocks) {
  const std::string full = gmsh_cube("trunc", "msh41", true, kFreeNames);
  std::ifstream in(full, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string bytes = s.str();
  const size_t at = bytes.find("$Elements");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(rule_of("cut", bytes.substr(0, at + 60)), "msh-truncated");
  // A 2.2 binary file whose element block claims more than the header allows.
  std::string v2 = "$MeshFormat\n2.2 1 8\n";
  const int one = 1;
  v2.append(reinterpret_cast<const char*>(&one), 4);
  v2 += "\n$EndMeshFormat\n$Nodes\n1\n";
  const double xyz[3] = {0, 0, 0};
  v2.append(reinterpret_cast<const char*>(&one), 4).append(reinterpret_cast<const char*>(xyz), 24);
  v2 += "\n$EndNodes\n$Elements\n1\n";
  const int header[3] = {15, 5, 2};
  v2.append(reinterpret_cast<const char*>(header), 12);
  EXPECT_EQ(rule_of("v2-block", v2), "msh-syntax");
}

TEST(Msh, ListsTheSectionsItReadsPast) {
  const std::string path = temp_path("notes.msh");
  write_text(path, kHead + "$Comments\nhello\n$EndComments\n" + kNodes + elements("3 1 4 1\n1 1 2 3 4\n") +
                       "$ElementData\n1\n\"q\"\n1\n0\n3\n0\n1\n1\n1 0.5\n$EndElementData\n");
  const StratifiedMesh m = read_mesh(path);
  ASSERT_EQ(m.reader_notes.size(), 2u);
  EXPECT_NE(m.reader_notes[0].find("$Comments"), std::string::npos);
  EXPECT_NE(m.reader_notes[1].find("$ElementData"), std::string::npos);
}

}  // namespace
}  // namespace delpsc
