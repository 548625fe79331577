// No allocation from a claimed count: a file of about 100 bytes whose header
// claims 10^9 to 10^12 elements fails fast with exit 2 and a message, under
// a 200 MB address-space limit (a reader that reserved what the header says
// would die of bad_alloc, exit 3, or be killed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "harness/child_process.h"

namespace delpsc {
namespace {

struct Hostile {
  std::string name;   // file name (its extension picks the reader)
  std::string bytes;  // the file
};

std::string le32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[i] = static_cast<char>((v >> (8 * i)) & 0xff);
  return s;
}

std::vector<Hostile> hostile_files() {
  const std::string ply_header = "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\n"
                                 "property float y\nproperty float z\nelement face 1\n"
                                 "property list uchar int vertex_indices\nend_header\n0 0 0\n";
  std::string ply_binary = ply_header;
  ply_binary.replace(ply_binary.find("ascii"), 5, "binary_little_endian");
  ply_binary.replace(ply_binary.find("1000000000000"), 13, "4000000000");
  return {
      {"vertices.off", "OFF\n1000000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"vertices-1e8.off", "OFF\n99999999 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"faces.off", "OFF\n3 99999999 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"vertices.ply", ply_header},
      {"vertices-binary.ply", ply_binary + std::string(24, '\0')},
      {"triangles.stl", std::string(80, '\0') + le32(0xfffffff0u) + std::string(50, '\0')},
      {"vertices.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1000000000000\n0 0 0 1\n"},
      {"vertices-1e8.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n99999999\n0 0 0 1\n"},
      {"triangles.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n3\n0 0 0 1\n1 0 0 1\n0 1 0 1\n"
                         "Triangles\n400000000\n1 2 3 1\nEnd\n"},
      {"points.vtu", "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n<UnstructuredGrid>\n"
                     "<Piece NumberOfPoints=\"1000000000000\" NumberOfCells=\"1\">\n</Piece></UnstructuredGrid></VTKFile>\n"},
      {"points-1e8.vtu", "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n<UnstructuredGrid>\n"
                         "<Piece NumberOfPoints=\"90000000\" NumberOfCells=\"0\">\n<Points><DataArray type=\"Float64\" "
                         "NumberOfComponents=\"3\" format=\"ascii\">0 0 0</DataArray></Points>\n</Piece>"
                         "</UnstructuredGrid></VTKFile>\n"},
      {"cells.vtu", "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n<UnstructuredGrid>\n"
                    "<Piece NumberOfPoints=\"3\" NumberOfCells=\"1000000000\">\n</Piece></UnstructuredGrid></VTKFile>\n"},
  };
}

// `delpsc info PATH` as a child with 30 s and 200 MB: nothing may be allocated from a claim.
ChildResult info_within_200_mb(const std::string& path) {
  ChildLimits limits;
  limits.seconds = 30;
  limits.memory_mb = 200;
  return run_child({DELPSC_BINARY, "info", path}, limits);
}

TEST(ClaimedCounts, LyingHeadersFailFastWithExit2) {
  const std::string dir = ::testing::TempDir() + "claimed-" + std::to_string(::getpid());
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  for (const Hostile& h : hostile_files()) {
    const std::string path = dir + "/" + h.name;
    std::ofstream(path, std::ios::binary) << h.bytes;
    const ChildResult r = info_within_200_mb(path);
    EXPECT_EQ(r.outcome, ChildResult::Outcome::Exited) << h.name << ": " << r.describe() << "\n" << r.err;
    EXPECT_EQ(r.exit_code, 2) << h.name << ": " << r.describe() << "\n" << r.err;
    EXPECT_NE(r.err.find("delpsc: error: " + path), std::string::npos) << h.name << ": the message names the file\n"
                                                                      << r.err;
    EXPECT_LT(r.seconds, 10) << h.name;
  }
}

// A PLY list's length is read from the body: CGAL 5.5 sized its buffer from it
// before reading an entry (2^31 entries from a 300-byte file: the ply fuzz
// harnesses' out-of-memory findings). Refused naming the item and the rule.
TEST(ClaimedCounts, PlyListLengthsFailFastNamingTheItem) {
  const std::string dir = ::testing::TempDir() + "lists-" + std::to_string(::getpid());
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  // A tetrahedron whose fourth face (item 3) the cases replace.
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 4\nproperty list int int vertex_indices\nend_header\n";
  const std::string ascii = header + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n";
  std::string binary = header;
  binary.replace(binary.find("ascii"), 5, "binary_little_endian");
  const std::uint32_t one = 0x3f800000u;  // 1.0f
  for (std::uint32_t v : {0u, 0u, 0u, one, 0u, 0u, 0u, one, 0u, 0u, 0u, one}) binary += le32(v);
  for (std::uint32_t v : {3u, 0u, 2u, 1u, 3u, 0u, 1u, 3u, 3u, 0u, 3u, 2u}) binary += le32(v);
  const std::string item = "element face item 3, list vertex_indices";
  const struct {
    std::string name, bytes, says;
  } cases[] = {
      {"long.ply", ascii + "2000000000 1 2 3\n", item + " claims 2000000000 entries"},
      {"overflow.ply", ascii + "99999999999 1 2 3\n", item + ": its length is missing or unreadable"},
      {"missing.ply", ascii, item + ": its length is missing or unreadable"},
      {"long-binary.ply", binary + le32(0x7ffffff0u) + le32(1), item + " claims 2147483632 entries"},
      {"cut-binary.ply", binary + std::string("\x03\x00", 2), item + ": its length is missing or unreadable"},
  };
  for (const auto& c : cases) {
    const std::string path = dir + "/" + c.name;
    std::ofstream(path, std::ios::binary) << c.bytes;
    const ChildResult r = info_within_200_mb(path);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.describe() << "\n" << r.err;
    EXPECT_NE(r.err.find(path + " line 7: " + c.says), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find("[ply-list-length]"), std::string::npos) << c.name << ": " << r.err;
  }
  // The same files with true lengths read: the walk stays in step with CGAL's reader.
  for (const std::string& ok : {ascii + "3 1 2 3\n", binary + le32(3) + le32(1) + le32(2) + le32(3)}) {
    const std::string path = dir + "/ok.ply";
    std::ofstream(path, std::ios::binary) << ok;
    const ChildResult r = run_child({DELPSC_BINARY, "info", path}, ChildLimits{});
    EXPECT_EQ(r.exit_code, 0) << r.describe() << "\n" << r.err;
  }
}

// The guard rejects only what cannot fit: the same headers with true counts read.
TEST(ClaimedCounts, TrueCountsStillRead) {
  const std::string dir = ::testing::TempDir() + "claimed-ok-" + std::to_string(::getpid());
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  const std::string off = dir + "/ok.off";
  std::ofstream(off) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  ChildLimits limits;
  limits.memory_mb = 200;
  const ChildResult r = run_child({DELPSC_BINARY, "info", off}, limits);
  EXPECT_EQ(r.exit_code, 0) << r.describe() << "\n" << r.err;
}

}  // namespace
}  // namespace delpsc
