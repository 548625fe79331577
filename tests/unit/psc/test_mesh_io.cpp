#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "psc/errors.h"
#include "psc/mesh_io.h"
#include "small_mesh.h"

namespace delpsc {
namespace {

using testing::small_mesh;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/" + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_same(const StratifiedMesh& a, const StratifiedMesh& b, bool weights) {
  EXPECT_EQ(a.points, b.points);
  if (weights) {
    EXPECT_EQ(a.weights, b.weights);
  }
  EXPECT_EQ(a.point_dimension, b.point_dimension);
  ASSERT_EQ(a.corners.size(), b.corners.size());
  EXPECT_EQ(a.corners[0].vertex, b.corners[0].vertex);
  ASSERT_EQ(a.edges.size(), b.edges.size());
  EXPECT_EQ(a.edges[0].v, b.edges[0].v);
  EXPECT_EQ(a.edges[0].curve, b.edges[0].curve);
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (size_t i = 0; i < a.triangles.size(); ++i) {
    EXPECT_EQ(a.triangles[i].v, b.triangles[i].v);
    EXPECT_EQ(a.triangles[i].patch, b.triangles[i].patch);
  }
  ASSERT_EQ(a.tets.size(), b.tets.size());
  for (size_t i = 0; i < a.tets.size(); ++i) {
    EXPECT_EQ(a.tets[i].v, b.tets[i].v);
    EXPECT_EQ(a.tets[i].volume, b.tets[i].volume);
  }
}

TEST(MeshIo, VtuRoundTripKeepsEverything) {
  const std::string path = temp_path("round.vtu");
  write_mesh(small_mesh(), path);
  const StratifiedMesh back = read_mesh(path);
  EXPECT_TRUE(back.has_weights);
  EXPECT_TRUE(back.labels_trusted);
  expect_same(small_mesh(), back, true);
}

TEST(MeshIo, MeditRoundTripKeepsAllButWeights) {
  const std::string path = temp_path("round.mesh");
  write_mesh(small_mesh(), path);
  const StratifiedMesh back = read_mesh(path);
  EXPECT_FALSE(back.has_weights);
  EXPECT_TRUE(back.labels_trusted);  // we wrote it
  expect_same(small_mesh(), back, false);
}

TEST(MeshIo, WritesAreDeterministic) {
  for (const char* ext : {".vtu", ".mesh"}) {
    const std::string a = temp_path(std::string("det-a") + ext), b = temp_path(std::string("det-b") + ext);
    write_mesh(small_mesh(), a);
    write_mesh(small_mesh(), b);
    EXPECT_EQ(slurp(a), slurp(b)) << ext;
  }
}

TEST(MeshIo, ForeignLabelsStayForeignThroughOurWriters) {
  StratifiedMesh m = small_mesh();
  m.labels_trusted = false;
  for (const char* name : {"foreign-out.vtu", "foreign-out.mesh"}) {
    const std::string path = temp_path(name);
    write_mesh(m, path);
    EXPECT_FALSE(read_mesh(path).labels_trusted) << name;
  }
}

TEST(MeshIo, ForeignMeditIsReadWithUntrustedLabels) {
  const std::string path = temp_path("foreign.mesh");
  std::ofstream(path) << "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
                         "Triangles\n1\n1 2 3 7\nTetrahedra\n1\n1 2 3 4 1\nEnd\n";
  const StratifiedMesh m = read_mesh(path);
  EXPECT_FALSE(m.labels_trusted);
  EXPECT_FALSE(m.has_weights);
  EXPECT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.point_dimension[0], -1);
}

// An MMG-style file: the standard sections delpsc does not use are read
// (each record parsed) and skipped, and the reader says so.
TEST(MeshIo, MeditSkipsStandardSectionsItDoesNotUse) {
  const std::string path = temp_path("mmg.mesh");
  std::ofstream(path) << "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
                         "RequiredVertices\n2\n1\n2\nEdges\n1\n1 2 5\nRidges\n1\n1\nRequiredEdges\n1\n1\n"
                         "Triangles\n1\n1 2 3 7\nNormals\n1\n0 0 1\nNormalAtVertices\n1\n1 1\n"
                         "Tangents\n1\n1 0 0\nTangentAtVertices\n1\n2 1\nTetrahedra\n1\n1 2 3 4 1\nEnd\n";
  const StratifiedMesh m = read_mesh(path);
  EXPECT_EQ(m.points.size(), 4u);
  EXPECT_EQ(m.edges.size(), 1u);
  EXPECT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.tets.size(), 1u);
  ASSERT_EQ(m.reader_notes.size(), 7u);
  EXPECT_EQ(m.reader_notes[0], "RequiredVertices (line 9): 2 records read and not used");
  EXPECT_NE(m.reader_notes[3].find("Normals (line 25)"), std::string::npos) << m.reader_notes[3];
  EXPECT_EQ(mesh_summary(m)["reader_notes"].size(), 7u);
}

struct BadFile {
  const char* name;
  const char* content;
  const char* says;
};

TEST(MeshIo, MalformedFilesAreRejectedWithAReason) {
  const BadFile cases[] = {
      {"empty.mesh", "", "empty"},
      {"truncated.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n3\n0 0 0 0\n1 0", "file ends"},
      {"badindex.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nTriangles\n1\n1 2 3 1\nEnd\n",
       "uses vertex 2, but there are 1 vertices"},
      {"nan.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\nnan 0 0 0\nEnd\n", "not finite"},
      {"noend.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\n", "without 'End'"},
      {"word.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\nthree\n", "must be an integer"},
      {"garbage.vtu", "this is not xml at all", "not a readable VTK unstructured grid"},
      {"empty.vtu", "", "empty"},
      {"badnormal.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nNormals\n1\n0 x 1\nEnd\n",
       "line 8: Normals record 1 must be a number, got 'x' [medit-syntax]"},
      {"shortridges.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nRidges\n3\n1\n", "file ends"},
      {"quads.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nQuadrilaterals\n0\nEnd\n",
       "line 6: section Quadrilaterals: delpsc judges simplicial meshes only"},
      {"unknown.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nFoo\n1\nEnd\n",
       "line 6: unknown section 'Foo'"},
  };
  for (const BadFile& c : cases) {
    const std::string path = temp_path(c.name);
    std::ofstream(path) << c.content;
    try {
      read_mesh(path);
      ADD_FAILURE() << c.name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.name << ": " << e.what();
    }
  }
}

TEST(MeshIo, TruncatedVtuIsRejected) {
  const std::string good = temp_path("whole.vtu");
  write_mesh(small_mesh(), good);
  const std::string text = slurp(good);
  const std::string cut = temp_path("cut.vtu");
  std::ofstream(cut, std::ios::binary) << text.substr(0, text.size() / 2);
  EXPECT_THROW(read_mesh(cut), InputError);
}

// Writes `text` to NAME and expects read_mesh to refuse it by `rule`, saying `says`.
void expect_refused(const std::string& name, const std::string& text, const std::string& rule, const std::string& says) {
  const std::string path = temp_path(name);
  std::ofstream(path, std::ios::binary) << text;
  try {
    read_mesh(path);
    ADD_FAILURE() << name << " accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.rule(), rule) << name << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << name << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find("[" + rule + "]"), std::string::npos) << name << ": " << e.what();
  }
}

// The DataArray element named `name` inside `section` (e.g. "<CellData>"), with its line's indent.
std::string data_array(const std::string& text, const std::string& section, const std::string& name) {
  const size_t in = text.find(section);
  const size_t at = text.rfind('\n', text.find("Name=\"" + name + "\"", in)) + 1;
  const size_t end = text.find("</DataArray>", at) + std::string("</DataArray>\n").size();
  return text.substr(at, end - at);
}

// VTK 9.1 reads a piece's arrays by position into arrays made per name: a
// repeated name made it read into a null array (SEGV, the vtu fuzz harness).
TEST(MeshIo, VtuArraysVtkWouldMisreadAreRefused) {
  const std::string good = temp_path("arrays.vtu");
  write_mesh(small_mesh(), good);
  const std::string text = slurp(good);
  auto with_copy = [&](const std::string& section, const std::string& name) {
    const std::string block = data_array(text, section, name);
    std::string bad = text;
    bad.insert(bad.find(block) + block.size(), block);
    return bad;
  };
  std::string two_pieces = text;  // the second piece lacks CellData's `element`
  const size_t piece = two_pieces.find("    <Piece");
  const size_t piece_end = two_pieces.find("</Piece>") + std::string("</Piece>\n").size();
  std::string second = two_pieces.substr(piece, piece_end - piece);
  second.erase(second.find(data_array(second, "<CellData>", "element")), data_array(second, "<CellData>", "element").size());
  two_pieces.insert(piece_end, second);
  const struct {
    std::string name, text, says;
  } cases[] = {
      {"cells-twice.vtu", with_copy("<CellData>", "element"), "piece:0 <CellData> has two arrays named 'element'"},
      {"points-twice.vtu", with_copy("<PointData>", "dimension"), "piece:0 <PointData> has two arrays named 'dimension'"},
      {"pieces.vtu", two_pieces, "piece:1 <CellData> has other arrays than piece:0's"},
  };
  for (const auto& c : cases) expect_refused(c.name, c.text, "vtu-array-name", c.says);
  EXPECT_EQ(read_mesh(good).tets.size(), small_mesh().tets.size());  // the untouched file still reads
}

// VTK 9.1 dereferences a null array for a <FieldData> array of unknown or no
// type (the vtu fuzz harness), reads String bytes unchecked in binary form,
// and sizes a vector from a negative component count; delpsc read past a
// labels_trusted without a value.
TEST(MeshIo, VtuArraysVtkCannotReadSafelyAreRefused) {
  const std::string good = temp_path("types.vtu");
  write_mesh(small_mesh(), good);
  const std::string text = slurp(good);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string bad = text;
    const size_t at = bad.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) bad.replace(at, from.size(), to);
    return bad;
  };
  const std::string trusted = "type=\"Int32\" Name=\"labels_trusted\" NumberOfTuples=\"1\"";
  const struct {
    std::string name, text, says;
  } cases[] = {
      {"field-type.vtu", replaced(trusted, "type=\"IntDataArray32\" Name=\"labels_trusted\" NumberOfTuples=\"1\""),
       "<FieldData> array 'labels_trusted' has the unknown type 'IntDataArray32'"},
      {"field-no-type.vtu", replaced(trusted, "Name=\"labels_trusted\" NumberOfTuples=\"1\""),
       "<FieldData> array 'labels_trusted' has no type"},
      {"field-string.vtu", replaced(trusted, "type=\"String\" Name=\"labels_trusted\" NumberOfTuples=\"1\""),
       "<FieldData> array 'labels_trusted' is a String array not in ascii format"},
      {"field-no-value.vtu", replaced(trusted, "type=\"Int32\" Name=\"labels_trusted\""),
       "<FieldData> array 'labels_trusted' has no value"},
      {"point-string.vtu", replaced("type=\"Float64\" Name=\"weight\"", "type=\"String\" Name=\"weight\""),
       "piece:0 <PointData> array 'weight' is a String array"},
      {"point-components.vtu",
       replaced("type=\"Float64\" Name=\"weight\"", "type=\"Float64\" NumberOfComponents=\"-3\" Name=\"weight\""),
       "piece:0 <PointData> array 'weight' has NumberOfComponents '-3'"},
      {"cell-type.vtu", replaced("type=\"Int32\" Name=\"element\"", "type=\"Int33\" Name=\"element\""),
       "piece:0 <CellData> array 'element' has the unknown type 'Int33'"},
  };
  for (const auto& c : cases) expect_refused(c.name, c.text, "vtu-array-type", c.says);
  EXPECT_EQ(read_mesh(good).tets.size(), small_mesh().tets.size());
}

// VTK takes a cell's points from the offsets as they are: a vertex of no
// points made read_vtu read past its list (the vtu fuzz harness).
TEST(MeshIo, VtuCellWithTheWrongNumberOfPointsIsRefused) {
  const std::string grid =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"3\">\n"
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n"
      "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 0 1 2 0 1 2 3</DataArray>\n"
      "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">OFFSETS</DataArray>\n"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">1 5 10</DataArray></Cells>\n"
      "</Piece></UnstructuredGrid></VTKFile>\n";
  auto with = [&](const std::string& offsets) {
    std::string text = grid;
    return text.replace(text.find("OFFSETS"), 7, offsets);
  };
  expect_refused("empty-vertex.vtu", with("0 4 8"), "vtu-cell-size", "cell 0 of VTK type 1 has 0 points; it needs 1");
  expect_refused("long-triangle.vtu", with("1 5 8"), "vtu-cell-size", "cell 1 of VTK type 5 has 4 points; it needs 3");
  const std::string good = temp_path("sizes.vtu");
  std::ofstream(good, std::ios::binary) << with("1 4 8");
  EXPECT_EQ(read_mesh(good).tets.size(), 1u);
}

// VTK 9.1 allocates a compressed block of the size its header claims (an
// OOM found by the vtu harness): a claim the file cannot hold is refused
// before, for inline and appended arrays alike.
TEST(MeshIo, VtuBinaryHeaderClaimsAreCheckedAgainstTheFile) {
  const std::string good = temp_path("claims.vtu");
  write_mesh(small_mesh(), good);
  const std::string text = slurp(good);
  // The weight array's header (one block: 4 words, 24 base64 characters
  // before its data) made to claim 2^31 blocks of 0x8000 bytes.
  const std::string weight = data_array(text, "<PointData>", "weight");
  const size_t start = weight.find_first_not_of(" \n", weight.find('>') + 1);
  ASSERT_EQ(weight.substr(start, 4), "AQAA");  // one block
  std::string bad_weight = weight;
  bad_weight.replace(start, 24, "AAAAgACAAAA4BAAAtwAAAA==");
  std::string bad = text;
  bad.replace(bad.find(weight), weight.size(), bad_weight);
  expect_refused("block-claim.vtu", bad, "claimed-count", "piece:0 <PointData> array 'weight' claims");
  // One sane block whose compressed size (the fourth word) is 2^32 - 2^28:
  // VTK allocates that much before it reads the block (the vtu harness).
  std::string bad_size = weight;
  bad_size.replace(start, 24, "AQAAAACAAAA4BAAAAAAA8A==");
  bad = text;
  bad.replace(bad.find(weight), weight.size(), bad_size);
  expect_refused("size-claim.vtu", bad, "claimed-count",
                 "piece:0 <PointData> array 'weight' claims a compressed block of 4026531840 bytes");
  EXPECT_EQ(read_mesh(good).tets.size(), small_mesh().tets.size());
}

// VTK allocates an array's tuples times components before it reads any
// value: a piece's counts (each within the file) times a large component
// count, or a <FieldData> array's own NumberOfTuples, are checked the same
// way (an OOM the vtu harness found in CI).
TEST(MeshIo, VtuArrayClaimsAreCheckedAgainstTheFile) {
  const std::string good = temp_path("values.vtu");
  write_mesh(small_mesh(), good);
  const std::string text = slurp(good);
  auto replaced = [&](std::string bad, const std::string& from, const std::string& to) {
    const size_t at = bad.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) bad.replace(at, from.size(), to);
    return bad;
  };
  const size_t at = text.find("NumberOfPoints=\"");
  ASSERT_NE(at, std::string::npos);
  const std::string points = text.substr(at, text.find('"', at + 16) + 1 - at);
  const std::string many = replaced(replaced(text, points, "NumberOfPoints=\"1000000\""),
                                    "type=\"Float64\" Name=\"weight\"",
                                    "type=\"Float64\" NumberOfComponents=\"65536\" Name=\"weight\"");
  expect_refused("components-claim.vtu", many, "claimed-count",
                 "piece:0 <PointData> array 'weight' claims 65536000000 values");
  const std::string tuples = replaced(text, "Name=\"labels_trusted\" NumberOfTuples=\"1\"",
                                      "Name=\"labels_trusted\" NumberOfTuples=\"4000000000\"");
  expect_refused("tuples-claim.vtu", tuples, "claimed-count", "<FieldData> array 'labels_trusted' claims 4000000000 values");
  EXPECT_EQ(read_mesh(good).tets.size(), small_mesh().tets.size());
}

// The same check on appended data (files VTK wrote, raw and base64): the
// first header after the "_" made to claim billions of blocks.
TEST(MeshIo, VtuAppendedHeaderClaimsAreChecked) {
  for (const char* name : {"appended-raw.vtu", "appended-base64-uint64.vtu"}) {
    const std::string fixture = std::string(DELPSC_FIXTURES) + "/vtu/" + name;
    EXPECT_EQ(read_mesh(fixture).tets.size(), 249u) << name;
    std::string text = slurp(fixture);
    const size_t data = text.find('_', text.find("<AppendedData")) + 1;
    const bool base64 = std::string(name).find("base64") != std::string::npos;
    // UInt64 words in base64: 2^32 - 1 blocks, then the block size of 0x8000.
    if (base64) text.replace(data, 16, "/////wAAAAAAgAAA");
    else text.replace(data, 4, std::string("\xff\xff\xff\x7f", 4));
    expect_refused(std::string("bad-") + name, text, "claimed-count", "<FieldData> array 'labels_trusted' claims");
  }
}

TEST(MeshIo, UnknownExtensionIsBadInputAndWritesNothing) {
  const std::string path = temp_path("out.stl");
  EXPECT_THROW(write_mesh(small_mesh(), path), InputError);
  EXPECT_FALSE(std::ifstream(path).good());
}

TEST(MeshIo, FailedWriteLeavesNoFile) {
  const std::string path = "/nonexistent-dir/out.vtu";
  EXPECT_THROW(write_mesh(small_mesh(), path), InputError);
  EXPECT_FALSE(std::ifstream(path).good());
}

TEST(MeshIo, SummaryCountsPerElement) {
  const auto s = mesh_summary(small_mesh());
  EXPECT_EQ(s["triangles"], 2);
  EXPECT_EQ(s["tetrahedra_per_volume"]["0"], 2);
  EXPECT_EQ(s["weighted_points"], 2);
}

}  // namespace
}  // namespace delpsc
