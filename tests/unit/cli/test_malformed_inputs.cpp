// Bad input through the real executable: each case must exit with the
// documented code, say what is wrong (element and rule), not crash, and leave
// no output file behind.
#include <dirent.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "support/run_command.h"

namespace delpsc {
namespace {

const char* const kCubeOff = "OFF\n8 12 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                             "3 0 2 3\n3 0 3 1\n3 4 5 7\n3 4 7 6\n3 0 1 5\n3 0 5 4\n"
                             "3 2 6 7\n3 2 7 3\n3 0 4 6\n3 0 6 2\n3 1 3 7\n3 1 7 5\n";

// A valid tetrahedron PSC in JSON, with {VERTS} {CORNERS} {CURVES} {PATCHES}
// {VOLUMES} placeholders so a case can break one part.
std::string tet_json(std::string verts = "[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]", std::string corners = "[0,1,2,3]",
                     std::string curves = "", std::string patches = "", std::string volumes = "[{\"name\":\"t\"}]") {
  if (curves.empty())
    curves = R"([{"vertices":[0,1]},{"vertices":[0,2]},{"vertices":[0,3]},{"vertices":[1,2]},{"vertices":[1,3]},{"vertices":[2,3]}])";
  if (patches.empty())
    patches = R"([{"triangles":[[0,2,1]],"volumes":[-1,0]},{"triangles":[[0,1,3]],"volumes":[-1,0]},)"
              R"({"triangles":[[0,3,2]],"volumes":[-1,0]},{"triangles":[[1,2,3]],"volumes":[-1,0]}])";
  return "{\"format\":\"delpsc-psc\",\"version\":1,\"vertices\":" + verts + ",\"corners\":" + corners +
         ",\"curves\":" + curves + ",\"patches\":" + patches + ",\"volumes\":" + volumes + "}";
}

struct Case {
  const char* name;
  const char* input_file;  // written into the case folder
  std::string content;
  const char* args;        // after `delpsc`; IN and OUT are replaced
  int exit_code;
  const char* says;        // must appear in stderr
};

std::vector<Case> cases() {
  // The cube plus a triangle piercing its face x = 1.
  const std::string crossing_off =
      "OFF\n11 13 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n0.5 0.5 0.5\n1.5 0.4 0.5\n"
      "1.5 0.6 0.5\n3 0 2 3\n3 0 3 1\n3 4 5 7\n3 4 7 6\n3 0 1 5\n3 0 5 4\n3 2 6 7\n3 2 7 3\n3 0 4 6\n"
      "3 0 6 2\n3 1 3 7\n3 1 7 5\n3 8 9 10\n";
  return {
      {"empty OFF", "in.off", "", "import IN -o OUT", 2, "empty"},
      {"truncated OFF", "in.off", "OFF\n8 12 0\n0 0 0\n1 0", "import IN -o OUT", 2, "vertex 1 needs three coordinates"},
      {"OFF ending early", "in.off", "OFF\n8 12 0\n0 0 0\n", "import IN -o OUT", 2, "the file ends at line 3"},
      {"truncated binary STL", "in.stl", std::string("solid") + std::string(80, ' ') + "\x05", "import IN -o OUT", 2,
       "cannot parse"},
      {"OFF face index out of range", "in.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "import IN -o OUT", 2,
       "uses vertex 7"},
      {"OFF NaN coordinate", "in.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "import IN -o OUT", 2,
       "non-finite"},
      {"OFF only degenerate triangles", "in.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", "import IN -o OUT", 2,
       "no non-degenerate triangle"},
      {"OFF self-intersecting", "in.off", crossing_off, "import IN -o OUT", 2, "crosses triangle"},
      {"not a surface format", "in.txt", "hello", "import IN -o OUT", 2, "import reads .off, .obj, .stl or .ply"},
      {"missing input file", "absent.off", "", "import DIR/nothere.off -o OUT", 2, "cannot open"},
      {"feature angle out of range", "in.off", kCubeOff, "import IN -o OUT --angle 200", 2, "--angle"},
      {"missing output option", "in.off", kCubeOff, "import IN", 2, "--output is required"},
      {"unknown subcommand", "in.off", kCubeOff, "frobnicate IN", 2, "frobnicate"},
      {"empty JSON", "in.psc.json", "", "info IN", 2, "empty"},
      {"JSON syntax error", "in.psc.json", "{\"format\": ", "info IN", 2, "not valid JSON"},
      {"JSON of the wrong shape", "in.psc.json", "[1, 2, 3]", "info IN", 2, "must be a JSON object"},
      {"wrong format tag", "in.psc.json", "{\"format\":\"stl\",\"version\":1,\"vertices\":[]}", "info IN", 2,
       "\"format\" must be \"delpsc-psc\""},
      {"triangle index out of range", "in.psc.json",
       tet_json("[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]", "[0,1,2,3]", "",
                R"([{"triangles":[[0,2,9]],"volumes":[-1,0]}])"),
       "info IN", 2, "patch:0: triangle 0 uses vertex 9, but there are 4 vertices [index-range]"},
      {"infinite coordinate", "in.psc.json", tet_json("[[0,0,0],[1e999,0,0],[0,1,0],[0,0,1]]"), "info IN", 2,
       "out of range, not a finite double"},
      {"open volume boundary", "in.psc.json",
       tet_json("[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]", "[0,1,2,3]", "",
                R"([{"triangles":[[0,2,1]],"volumes":[-1,0]},{"triangles":[[0,1,3]],"volumes":[-1,0]},)"
                R"({"triangles":[[0,3,2]],"volumes":[-1,0]},{"triangles":[[1,2,3]],"volumes":[-1,-1]}])"),
       "info IN", 2, "volume:0: boundary is not closed"},
      {"curve endpoint not a corner", "in.psc.json", tet_json("[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]", "[0,1,2]"),
       "info IN", 2, "ends at vertex 3, which is not a corner [curve-endpoint-corner]"},
      {"degenerate triangle", "in.psc.json",
       tet_json("[[0,0,0],[1,0,0],[2,0,0],[0,0,1]]"), "info IN", 2, "is degenerate"},
      {"volume side out of range", "in.psc.json",
       tet_json("[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]", "[0,1,2,3]", "", "", "[]"), "info IN", 2,
       "back volume 0 does not exist"},
      {"truncated Medit mesh", "in.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n", "info IN", 2,
       "file ends"},
      {"garbage VTU", "in.vtu", "<VTKFile type=", "info IN", 2, "not a readable VTK unstructured grid"},
      {"OFF face with two vertices", "in.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "import IN -o OUT", 2,
       "face 0 has 2 vertices; a face needs at least 3"},
  };
}

bool folder_has_only(const std::string& dir, const std::string& file) {
  DIR* d = opendir(dir.c_str());
  if (!d) return false;
  bool only = true;
  while (dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != ".." && n != file) only = false;
  }
  closedir(d);
  return only;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size()) s.replace(pos, from.size(), to);
}

TEST(MalformedInputs, EachIsRejectedCleanly) {
  const auto all = cases();
  ASSERT_GE(all.size(), 20u);
  int index = 0;
  for (const Case& c : all) {
    std::string templ = ::testing::TempDir() + "/malformed-" + std::to_string(index++) + "-XXXXXX";
    const std::string dir = ::mkdtemp(templ.data());
    const std::string in = dir + "/" + c.input_file;
    if (std::string(c.input_file) != "absent.off") std::ofstream(in, std::ios::binary) << c.content;
    std::string args = c.args;
    replace_all(args, "IN", in);
    replace_all(args, "OUT", dir + "/out.psc.json");
    replace_all(args, "DIR", dir);
    const auto r = testing::run_command(std::string(DELPSC_BINARY) + " " + args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.name << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.name << ": stderr does not say '" << c.says << "':\n" << r.err;
    EXPECT_EQ(r.err.find("Segmentation"), std::string::npos) << c.name;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << c.name;
    EXPECT_TRUE(folder_has_only(dir, c.input_file)) << c.name << ": left a file behind in " << dir;
  }
}

}  // namespace
}  // namespace delpsc
