#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "psc/errors.h"
#include "psc/validate.h"
#include "support/cube_fixture.h"

namespace delpsc {
namespace {

using testing::unit_cube_psc;

bool has(const ValidationResult& r, const std::string& rule, const std::string& element) {
  for (const Violation& v : r.violations)
    if (v.rule == rule && v.element == element) return true;
  return false;
}

std::string list(const ValidationResult& r) {
  std::string s;
  for (const Violation& v : r.violations) s += v.message + "\n";
  return s;
}

TEST(Validate, CubeIsValid) {
  const ValidationResult r = validate(unit_cube_psc());
  EXPECT_TRUE(r.ok()) << list(r);
}

// One mutation of the cube per rule, and the rule and element it must trip.
struct Mutation {
  const char* what;
  std::function<void(Psc&)> mutate;
  const char* rule;
  const char* element;
};

TEST(Validate, EveryRuleCatchesItsMutation) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Mutation cases[] = {
      {"NaN coordinate", [&](Psc& p) { p.vertices[5][1] = nan; }, "vertex-finite", "vertex:5"},
      {"infinite coordinate", [](Psc& p) { p.vertices[2][0] = INFINITY; }, "vertex-finite", "vertex:2"},
      {"triangle index past the end", [](Psc& p) { p.patches[4].triangles[1][2] = 9120; }, "index-range", "patch:4"},
      {"corner index past the end", [](Psc& p) { p.corners[3] = 99; }, "index-range", "corner:3"},
      {"curve index negative", [](Psc& p) { p.curves[2].vertices[0] = -1; }, "index-range", "curve:2"},
      {"volume side that does not exist", [](Psc& p) { p.patches[1].volumes[0] = 3; }, "patch-volume-index", "patch:1"},
      {"duplicate corner", [](Psc& p) { p.corners.push_back(0); }, "corner-duplicate", "corner:8"},
      {"curve endpoint not a corner",
       [](Psc& p) { p.corners.erase(p.corners.begin() + 7); }, "curve-endpoint-corner", "curve:7"},
      {"curve with one vertex", [](Psc& p) { p.curves[0].vertices = {0}; }, "curve-too-short", "curve:0"},
      {"closed curve holding a corner",
       [](Psc& p) { p.curves.push_back({{0, 1, 3}, true}); }, "curve-closed-corner", "curve:12"},
      {"curves overlapping", [](Psc& p) { p.curves.push_back({{0, 1}, false}); }, "curves-overlap", "curve:12"},
      {"curve with a repeated vertex",
       [](Psc& p) { p.curves.push_back({{0, 3, 0, 5}, false}); }, "curve-repeated-vertex", "curve:12"},
      {"triangle repeating a vertex", [](Psc& p) { p.patches[0].triangles[0] = {0, 0, 3}; },
       "triangle-distinct-vertices", "patch:0"},
      {"zero-area triangle",
       [](Psc& p) {
         p.vertices.push_back({0.5, 0, 0});
         p.patches[2].triangles.push_back({0, 1, 8});
       },
       "triangle-degenerate", "patch:2"},
      {"repeated triangle", [](Psc& p) { p.patches[3].triangles.push_back(p.patches[0].triangles[0]); },
       "triangle-repeated", "patch:3"},
      {"patch boundary off every curve", [](Psc& p) { p.curves.erase(p.curves.begin()); },
       "patch-boundary-on-curve", "patch:0"},
      {"inconsistent orientation",
       [](Psc& p) { std::swap(p.patches[5].triangles[1][1], p.patches[5].triangles[1][2]); }, "patch-orientation",
       "patch:5"},
      {"open volume boundary", [](Psc& p) { p.patches[1].volumes = {-1, -1}; }, "volume-boundary-closed", "volume:0"},
      {"volume nobody bounds", [](Psc& p) { p.volumes.push_back({"ghost"}); }, "volume-boundary", "volume:1"},
      {"patches meeting off the curves",
       [](Psc& p) {
         // Split face 0 into two patches along its diagonal (0,3), which is no curve.
         Patch half = p.patches[0];
         half.triangles = {p.patches[0].triangles[1]};
         p.patches[0].triangles.pop_back();
         p.patches.push_back(half);
       },
       "patches-meet-on-curves", "patch:0"},
      {"empty patch", [](Psc& p) { p.patches.push_back({}); }, "patch-empty", "patch:6"},
  };
  for (const Mutation& m : cases) {
    Psc psc = unit_cube_psc();
    m.mutate(psc);
    const ValidationResult r = validate(psc);
    EXPECT_FALSE(r.ok()) << m.what;
    EXPECT_TRUE(has(r, m.rule, m.element)) << m.what << ": expected " << m.rule << " on " << m.element
                                           << ", got:\n" << list(r);
  }
}

TEST(Validate, CrossingPatchesAreFound) {
  Psc psc = unit_cube_psc();
  // A free-floating patch piercing the cube's face x=1 (patch 5), with its
  // own boundary curve and corners.
  const int base = static_cast<int>(psc.vertices.size());
  psc.vertices.push_back({0.5, 0.5, 0.5});
  psc.vertices.push_back({1.5, 0.4, 0.5});
  psc.vertices.push_back({1.5, 0.6, 0.5});
  for (int i = 0; i < 3; ++i) psc.corners.push_back(base + i);
  for (int i = 0; i < 3; ++i) psc.curves.push_back({{base + i, base + (i + 1) % 3}, false});
  psc.patches.push_back({{{base, base + 1, base + 2}}, {-1, -1}});
  const ValidationResult r = validate(psc);
  EXPECT_TRUE(has(r, "patches-cross", "patch:5")) << list(r);
  ValidationOptions skip;
  skip.check_crossings = false;
  EXPECT_TRUE(validate(psc, skip).ok());
}

TEST(Validate, RequireValidThrowsWithTheFirstRuleAndACount) {
  Psc psc = unit_cube_psc();
  psc.vertices[0][0] = NAN;
  psc.vertices[1][0] = NAN;
  try {
    require_valid(psc);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.rule(), "vertex-finite");
    EXPECT_EQ(e.element(), "vertex:0");
    EXPECT_NE(std::string(e.what()).find("2 rule violations"), std::string::npos) << e.what();
  }
}

TEST(Validate, NonManifoldEdgeMustBeACurve) {
  // A book of three pages on the spine (0,1): allowed, the spine is a curve.
  Psc book;
  book.vertices = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {-0.5, 0.8, 0.5}, {-0.5, -0.8, 0.5}};
  book.corners = {0, 1, 2, 3, 4};
  book.curves = {{{0, 1}, false}};
  for (int page = 2; page <= 4; ++page) {
    book.curves.push_back({{0, page}, false});
    book.curves.push_back({{page, 1}, false});
    book.patches.push_back({{{0, page, 1}}, {-1, -1}});
  }
  EXPECT_TRUE(validate(book).ok()) << list(validate(book));
  Psc no_spine = book;
  no_spine.curves.erase(no_spine.curves.begin());
  const ValidationResult r = validate(no_spine);
  bool found = false;
  for (const Violation& v : r.violations) found |= v.rule == "nonmanifold-edge-on-curve";
  EXPECT_TRUE(found) << list(r);
}

}  // namespace
}  // namespace delpsc
