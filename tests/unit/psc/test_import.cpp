#include <fstream>

#include <gtest/gtest.h>

#include "psc/errors.h"
#include "psc/import_surface.h"
#include "psc/incidence.h"
#include "psc/psc_json.h"
#include "psc/validate.h"

namespace delpsc {
namespace {

std::string cad(const std::string& name) { return std::string(DELPSC_CGAL_DATA) + "/" + name; }

int closed_curves(const Psc& psc) {
  int n = 0;
  for (const Curve& c : psc.curves) n += c.closed;
  return n;
}

// The counts below were read off pictures of each model (patches coloured,
// curves and corners drawn), not copied from the program's output:
//  - fandisk: 12 faces, 35 feature lines (two of them fade out inside a face
//    and end at a corner there), 25 corners.
//  - anchor: 15 faces, 32 feature lines, 16 corners; five drilled holes (one
//    through the arch, two down through the plate, two through the side wall)
//    give ten rims, closed curves with no corner.
//  - part: a plate with a hole: top, bottom, side and hole wall, bounded by 3
//    closed rims and no corner (the fourth rim is rounded off below 60 deg).
struct CadCase {
  const char* file;
  int corners, curves, closed, patches;
};

class CadImport : public ::testing::TestWithParam<CadCase> {};

TEST_P(CadImport, CountsMatchTheModelAndRoundTrip) {
  const CadCase c = GetParam();
  ImportReport rep;
  const Psc psc = import_surface(cad(c.file), {}, &rep);
  EXPECT_EQ(static_cast<int>(psc.corners.size()), c.corners);
  EXPECT_EQ(static_cast<int>(psc.curves.size()), c.curves);
  EXPECT_EQ(closed_curves(psc), c.closed);
  EXPECT_EQ(static_cast<int>(psc.patches.size()), c.patches);
  ASSERT_EQ(psc.volumes.size(), 1u);
  const ValidationResult r = validate(psc);
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].message);
  // Every patch faces outward from the one solid.
  for (const Patch& p : psc.patches) EXPECT_EQ(p.volumes, (std::array<int, 2>{-1, 0}));

  const std::string text = psc_to_json_text(psc);
  const Psc back = parse_psc_json(text);
  EXPECT_EQ(psc_to_json_text(back), text);
  EXPECT_EQ(back.vertices, psc.vertices);
}

INSTANTIATE_TEST_SUITE_P(Models, CadImport,
                         ::testing::Values(CadCase{"fandisk.off", 25, 35, 0, 12}, CadCase{"anchor.off", 16, 32, 10, 15},
                                           CadCase{"part.off", 0, 3, 3, 4}),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           return n.substr(0, n.find('.'));
                         });

TEST(Import, CubeGivesEightCornersTwelveCurvesSixPatches) {
  const Psc psc = import_surface(cad("cube.off"));
  EXPECT_EQ(psc.corners.size(), 8u);
  EXPECT_EQ(psc.curves.size(), 12u);
  EXPECT_EQ(psc.patches.size(), 6u);
  EXPECT_TRUE(validate(psc).ok());
  const Incidences inc = derive_incidences(psc);
  for (const auto& curves : inc.patch_curves) EXPECT_EQ(curves.size(), 4u);
}

TEST(Import, OpenHalfCylinderHasNoVolume) {
  // cylinder.off is half a cylinder: a curved sheet bounded by two half
  // circles and two straight lines meeting at four corners.
  const Psc psc = import_surface(cad("cylinder.off"));
  EXPECT_EQ(psc.corners.size(), 4u);
  EXPECT_EQ(psc.curves.size(), 4u);
  EXPECT_EQ(psc.patches.size(), 1u);
  EXPECT_TRUE(psc.volumes.empty());
  EXPECT_TRUE(validate(psc).ok());
}

TEST(Import, StlSoupIsWelded) {
  ImportReport rep;
  const Psc psc = import_surface(cad("sphere.stl"), {}, &rep);
  EXPECT_EQ(psc.patches.size(), 1u);  // a smooth sphere: one patch, no curve
  EXPECT_TRUE(psc.curves.empty());
  EXPECT_EQ(psc.volumes.size(), 1u);
  EXPECT_TRUE(validate(psc).ok());
}

TEST(Import, InsideOutInputIsTurnedOutward) {
  // A tetrahedron listed with inward normals: the solid must still be behind
  // every patch (volumes [-1, 0]) with outward-facing triangles.
  const std::vector<Point3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::array<int, 3>> inward = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  const Psc psc = psc_from_triangles(pts, inward);
  ASSERT_EQ(psc.volumes.size(), 1u);
  EXPECT_TRUE(validate(psc).ok());
  // Face z=0 must now run so its normal points to -z.
  for (const Patch& p : psc.patches)
    for (const auto& t : p.triangles)
      if (pts[t[0]][2] == 0 && pts[t[1]][2] == 0 && pts[t[2]][2] == 0) {
        const Point3 &a = pts[t[0]], &b = pts[t[1]], &c = pts[t[2]];
        const double nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        EXPECT_LT(nz, 0);
      }
}

TEST(Import, AngleThresholdControlsFeatures) {
  ImportOptions loose;
  loose.angle_deg = 100;  // the cube's 90-degree edges are no longer sharp
  const Psc psc = import_surface(cad("cube.off"), loose);
  EXPECT_EQ(psc.patches.size(), 1u);
  EXPECT_TRUE(psc.curves.empty());
}

}  // namespace
}  // namespace delpsc

namespace delpsc {
namespace {

TEST(Import, ObjAndPlyReadTheSameCube) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream obj(dir + "/cube.obj");
    obj << "# a unit cube\n";
    for (int i = 0; i < 8; ++i) obj << "v " << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
    obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";  // quads, 1-based
  }
  {
    std::ofstream ply(dir + "/cube.ply");
    ply << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
    for (int i = 0; i < 8; ++i) ply << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
    ply << "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  }
  for (const char* file : {"/cube.obj", "/cube.ply"}) {
    const Psc psc = import_surface(dir + file);
    EXPECT_EQ(psc.corners.size(), 8u) << file;
    EXPECT_EQ(psc.curves.size(), 12u) << file;
    EXPECT_EQ(psc.patches.size(), 6u) << file;
    EXPECT_EQ(psc.volumes.size(), 1u) << file;
    EXPECT_TRUE(validate(psc).ok()) << file;
  }
}

// PLY headers CGAL 5.5 and delpsc's list walk would read differently (the
// ply_ascii harness): CGAL reads the first property of a name cast to the
// type it found by name and type (a null property), and a header without
// its format line had its body read one way here and another by CGAL (OOM).
TEST(Import, PlyHeadersReadTwoWaysAreRefused) {
  const std::string vertex = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string rest = "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const struct {
    std::string name, text, says;
  } cases[] = {
      {"twice.ply", "ply\nformat ascii 1.0\n" + vertex + "property uchar red\nproperty short red\n" + rest,
       "line 8: element vertex has a second property named 'red'"},
      {"no-format.ply", "ply\n" + vertex + rest, "line 2: an element before the format line"},
      {"bad-format.ply", "ply\nformat utf8 1.0\n" + vertex + rest, "line 2: unknown format 'utf8'"},
      {"no-magic.ply", "comment ply\nformat ascii 1.0\n" + vertex + rest, "line 1: the first line must be 'ply'"},
      {"list-at-end.ply",
       "ply\nformat ascii 1.0\nelement vertex 8\nproperty uchar green\nproperty list uint int a\n"
       "property list int short b\nend_header\n0 0",  // the body ends in the middle of item 0, with no newline
       "list b: its length is missing or unreadable"},
      {"unreadable-entry.ply",
       "ply\nformat ascii 1.0\nelement face 1\nproperty list short int v\nelement next 1\nproperty list uint uint w\n"
       "end_header\n3 0 x 1\n",  // CGAL read on past the 'x' and sized w's list from what it then held
       "element face item 0, list v: the body cannot be read there"},
  };
  for (const auto& c : cases) {
    const std::string path = ::testing::TempDir() + "/" + c.name;
    std::ofstream(path) << c.text;
    try {
      import_surface(path);
      ADD_FAILURE() << c.name << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.rule(), c.name.find("list") == 0 || c.name.find("unreadable") == 0 ? "ply-list-length" : "ply-syntax")
          << c.name;
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.name << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace delpsc
