#include <gtest/gtest.h>

#include "psc/errors.h"
#include "psc/psc_json.h"
#include "support/cube_fixture.h"

namespace delpsc {
namespace {

TEST(PscJson, RoundTripIsExactAndTextStable) {
  Psc cube = testing::unit_cube_psc();
  cube.vertices[3] = {0.1, 1.0 / 3.0, 1e-300};  // values that need all 17 digits
  Expected e;
  e.patches.push_back({std::vector<int>{1, 0, 0}, 1, true, std::nullopt});
  e.complex_betti = std::vector<int>{1, 0, 0, 0};
  cube.expected = e;
  const std::string text = psc_to_json_text(cube);
  const Psc back = parse_psc_json(text);
  EXPECT_EQ(back.vertices, cube.vertices);
  EXPECT_EQ(back.corners, cube.corners);
  ASSERT_EQ(back.curves.size(), cube.curves.size());
  EXPECT_EQ(back.curves[5].vertices, cube.curves[5].vertices);
  ASSERT_EQ(back.patches.size(), 6u);
  EXPECT_EQ(back.patches[2].triangles, cube.patches[2].triangles);
  EXPECT_EQ(back.patches[2].volumes, cube.patches[2].volumes);
  ASSERT_TRUE(back.expected.has_value());
  EXPECT_EQ(*back.expected->patches[0].betti, (std::vector<int>{1, 0, 0}));
  EXPECT_EQ(*back.expected->complex_betti, (std::vector<int>{1, 0, 0, 0}));
  EXPECT_EQ(psc_to_json_text(back), text);
}

// Each malformed document and the rule its error must name.
struct ShapeCase {
  const char* text;
  const char* rule;
  const char* says;
};

TEST(PscJson, ShapeErrorsNameTheRuleAndThePlace) {
  const ShapeCase cases[] = {
      {"", "json-syntax", "not valid JSON"},
      {"[1,2]", "json-shape", "must be a JSON object"},
      {R"({"version":1,"vertices":[]})", "json-shape", "\"format\""},
      {R"({"format":"other","version":1,"vertices":[]})", "format-tag", "must be \"delpsc-psc\""},
      {R"({"format":"delpsc-psc","version":7,"vertices":[]})", "format-version", "not supported"},
      {R"({"format":"delpsc-psc","version":1})", "json-shape", "\"vertices\""},
      {R"({"format":"delpsc-psc","version":1,"vertices":[[0,0]]})", "json-shape", "vertices[0] must be [x, y, z]"},
      {R"({"format":"delpsc-psc","version":1,"vertices":[[0,"a",0]]})", "json-shape", "three numbers"},
      {R"({"format":"delpsc-psc","version":1,"vertices":[[0,0,0]],"curves":[{"closed":true}]})", "json-shape",
       "curves[0] has no \"vertices\""},
      {R"({"format":"delpsc-psc","version":1,"vertices":[[0,0,0]],"patches":[{"triangles":[[0,1]]}]})", "json-shape",
       "patches[0].triangles[0]"},
      {R"({"format":"delpsc-psc","version":1,"vertices":[[0,0,0]],"corners":[0.5]})", "json-shape",
       "corners[0] must be an integer"},
      {R"({"format":"delpsc-psc","version":1,"vertices":[[0,0,0]],"patches":[{"triangles":[],"volumes":[0]}]})",
       "json-shape", "[front, back]"},
  };
  for (const ShapeCase& c : cases) {
    try {
      parse_psc_json(c.text, "case.json");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.rule(), c.rule) << c.text;
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("case.json"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace delpsc
