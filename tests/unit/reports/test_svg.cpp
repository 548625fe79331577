#include <gtest/gtest.h>

#include "reports/svg_plot.h"

namespace delpsc {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t p = 0; (p = s.find(what, p)) != std::string::npos; p += what.size()) ++n;
  return n;
}

TEST(Svg, HistogramHasOneBarPerBin) {
  const std::string svg = svg_histogram("dihedral <angles>", "deg", 0, 180, {1, 5, 0, 2});
  EXPECT_EQ(count(svg, "<rect"), 4);
  EXPECT_NE(svg.find("&lt;angles&gt;"), std::string::npos);  // escaped title
  EXPECT_EQ(svg, svg_histogram("dihedral <angles>", "deg", 0, 180, {1, 5, 0, 2}));  // deterministic
}

TEST(Svg, LogLogDropsNonPositiveValues) {
  const std::string svg = svg_loglog("time", "vertices", "s", {{"delpsc", {10, 100, 0}, {0.1, 1, 2}}, {"cgal", {10, 100}, {0.2, 3}}});
  EXPECT_EQ(count(svg, "<circle"), 4);
  EXPECT_NE(svg.find("cgal"), std::string::npos);
  EXPECT_NE(svg_loglog("empty", "x", "y", {}).find("no data"), std::string::npos);
}

// A histogram drawn as lines (one per tool): a linear plot keeps zeros and
// starts its y axis at 0.
TEST(Svg, LinearLinesKeepZeros) {
  const std::string svg = svg_lines("min dihedral", "deg", "% of tets", {{"delpsc", {0, 1, 2}, {0, 5, 3}}}, false, false);
  EXPECT_EQ(count(svg, "<circle"), 3);
  EXPECT_NE(svg.find(">0</text>"), std::string::npos) << svg;
  EXPECT_EQ(svg.find("(log)"), std::string::npos);
}

}  // namespace
}  // namespace delpsc
