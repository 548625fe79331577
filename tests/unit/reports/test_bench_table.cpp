#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "reports/bench.h"

namespace delpsc {
namespace {

nlohmann::json row(const std::string& tool, double lambda_rel) {
  return {{"case", "fandisk"},       {"lambda_rel", lambda_rel}, {"tool", tool},          {"status", "ok"},
          {"vertices", 4000},        {"tetrahedra", 12000},      {"mesh_seconds", 0.4567}, {"peak_rss_kb", 40000.0},
          {"vertices_per_second", 8758.5}, {"kb_per_vertex", 10.0}, {"net_kb_per_vertex", 2.25}};
}

// Every row shows its own lambda in full: the fixed precision of a previous
// row's numbers must not leak into the next row's lambda (0.015 as 0.01).
TEST(BenchTable, LambdaColumnKeepsItsDigits) {
  nlohmann::json bench = {{"rows", {row("delpsc", 0.015), row("cgal", 0.015), row("delpsc", 0.0075)}}};
  const std::string table = bench_table(bench);
  std::istringstream lines(table);
  std::string line;
  while (std::getline(lines, line) && line.find("verts/s") == std::string::npos) {
  }  // to the speed table's header
  int rows = 0;
  while (std::getline(lines, line) && line.rfind("fandisk", 0) == 0) {
    std::istringstream words(line);
    std::string name, lambda;
    words >> name >> lambda;
    EXPECT_EQ(lambda, rows < 2 ? "0.015" : "0.0075") << line;
    ++rows;
  }
  EXPECT_EQ(rows, 3) << table;
  EXPECT_NE(table.find("criteria:"), std::string::npos) << "the table says how the peers' sizes follow lambda";
  EXPECT_NE(table.find("net/v"), std::string::npos) << table;
  EXPECT_NE(table.find("  2.25 "), std::string::npos) << "the memory per vertex without the start-up's\n" << table;
}

// The quality table: every tool's min and median dihedral, shares of tets
// below 5 and 10 degrees (percent), max radius-edge and min triangle angle.
TEST(BenchTable, QualityTableShowsEveryTool) {
  nlohmann::json d = row("delpsc", 0.015), c = row("cgal-opt", 0.015);
  d["quality"] = {{"min_dihedral_deg", 4.61}, {"median_dihedral_deg", 46.2}, {"share_tets_below_5deg", 0.0001},
                  {"share_tets_below_10deg", 0.0123}, {"max_radius_edge", 3.5}, {"min_triangle_angle_deg", 21.7}};
  c["quality"] = {{"min_dihedral_deg", 3.97}};
  const std::string table = bench_table({{"rows", {d, c}}});
  for (const char* column : {"mindih", "meddih", "<5 %", "<10 %", "maxRE", "mintri"})
    EXPECT_NE(table.find(column), std::string::npos) << column << "\n" << table;
  EXPECT_NE(table.find("4.61    46.2    0.01    1.23     3.5"), std::string::npos) << table;
  EXPECT_NE(table.find("3.97"), std::string::npos) << table;
  EXPECT_NE(table.find("cgal-opt = cgal + CGAL's perturb_mesh_3"), std::string::npos) << table;
}

// The headline comes first: per case and size, which tool keeps every check.
TEST(BenchTable, VerdictTableComesFirst) {
  nlohmann::json d = row("delpsc", 0.03), c = row("cgal", 0.03), g = row("gmsh", 0.03), u = row("cgal-opt", 0.03);
  d["verify"] = {{"manifold", "pass"}, {"tbp", "pass"}, {"topology", "pass"}};
  c["verify"] = {{"manifold", "pass"}, {"tbp", "n/a"}, {"topology", "fail"}, {"vertices", "fail"}};
  u["verify"] = {{"manifold", "pass"}, {"topology", "undecided"}};
  g["status"] = "exited 1";
  const std::string table = bench_table({{"rows", {d, c, g, u}}});
  EXPECT_EQ(table.rfind("who keeps the topology", 0), 0u) << table;
  const std::string line = table.substr(table.find("\nfandisk") + 1, table.find('\n', table.find("\nfandisk") + 1) -
                                                                          table.find("\nfandisk") - 1);
  EXPECT_NE(line.find("keeps"), std::string::npos) << line;
  EXPECT_NE(line.find("fails topology,vertices"), std::string::npos) << line;
  EXPECT_NE(line.find("no mesh"), std::string::npos) << line;
  EXPECT_NE(line.find("undecided topology"), std::string::npos) << line;
  EXPECT_LT(line.find("keeps"), line.find("fails")) << "columns in the order the tools ran";
}

// A cell naming every failing check still leaves a space before the next.
TEST(BenchTable, VerdictColumnsFitTheirLongestCell) {
  nlohmann::json c = row("cgal", 0.03), g = row("gmsh", 0.03);
  c["verify"] = {{"boundary", "fail"}, {"manifold", "fail"}, {"topology", "fail"}, {"vertices", "fail"}};
  g["verify"] = {{"boundary", "fail"}, {"manifold", "fail"}, {"topology", "fail"}, {"vertices", "fail"}};
  const std::string table = bench_table({{"rows", {c, g}}});
  EXPECT_NE(table.find("fails boundary,manifold,topology,vertices  fails"), std::string::npos) << table;
}

// The ceiling: DelPSC's rate as a share of the regular triangulation's alone.
TEST(BenchTable, CeilingLineGivesDelpscsShare) {
  nlohmann::json d = row("delpsc", 0.03), c = row("rt3-ceiling", 0.03);
  c["ratio_vs_delpsc"] = {{"vertices_per_second", 4.0}};
  const std::string table = bench_table({{"rows", {d, c}}});
  EXPECT_NE(table.find("ceiling: fandisk 0.03: DelPSC's vertices per second are 25.0% of CGAL's"), std::string::npos)
      << table;
  EXPECT_EQ(table.substr(0, table.find("\n\n")).find("rt3-ceiling"), std::string::npos)
      << "not a mesher: no column in the verdict table\n" << table;
}

// Like against like: DelPSC's refinement (its time less sliver removal)
// against cgal, DelPSC whole against cgal-opt, as vertices per second.
TEST(BenchTable, MatchedLinesCompareLikeWithLike) {
  nlohmann::json d = row("delpsc", 0.03), c = row("cgal", 0.03), o = row("cgal-opt", 0.03);
  d["mesh_seconds"] = 4.0;
  d["optimise_seconds"] = 3.0;  // refinement: 1 s
  c["mesh_seconds"] = 2.0;
  o["mesh_seconds"] = 6.0;
  o["vertices"] = 8000;  // twice DelPSC's vertices in 1.5 times its time
  const std::string table = bench_table({{"rows", {d, c, o}}});
  EXPECT_NE(table.find("matched: fandisk 0.03: refinement 1.00 s, DelPSC 2.00x cgal's vertices per second;"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("with sliver removal 4.00 s, DelPSC 0.75x cgal-opt's;"), std::string::npos) << table;
  nlohmann::json alone = row("delpsc", 0.03);
  EXPECT_EQ(bench_table({{"rows", {alone}}}).find("matched:"), std::string::npos) << "no peer, no line";
}

// A sweep: time per vertex per tool and case, smallest run first, and the
// spread from 10k vertices on; runs below 10k are shown but not counted.
TEST(BenchTable, ScalingLineGivesTheSpreadFrom10kVertices) {
  nlohmann::json a = row("delpsc", 0.03), b = row("delpsc", 0.01), c = row("delpsc", 0.005);
  a["vertices"] = 2000;  // 500 us a vertex: below 10k, not in the spread
  a["mesh_seconds"] = 1.0;
  b["vertices"] = 20000;  // 100 us
  b["mesh_seconds"] = 2.0;
  c["vertices"] = 100000;  // 150 us
  c["mesh_seconds"] = 15.0;
  const std::string table = bench_table({{"rows", {c, a, b}}});
  EXPECT_NE(table.find("time per vertex: delpsc fandisk: 2000 v 500 us; 20000 v 100 us; 100000 v 150 us; from 10k "
                       "vertices the largest is 1.50x the smallest"),
            std::string::npos)
      << table;
  EXPECT_EQ(bench_table({{"rows", {a}}}).find("time per vertex:"), std::string::npos) << "one size, no sweep";
}

TEST(BenchTable, KnowsCgalOpt) {
  EXPECT_NE(std::find(kBenchTools.begin(), kBenchTools.end(), "cgal-opt"), kBenchTools.end());
  EXPECT_NE(bench_tool_list().find("cgal-opt"), std::string::npos);
}

}  // namespace
}  // namespace delpsc
