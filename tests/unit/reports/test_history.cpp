// The nightly history: one row a night beside the reports, rebuilt from the
// nights' results.json, shown with the newly failing cases first.
#include <sys/stat.h>

#include <fstream>

#include <gtest/gtest.h>

#include "reports/history.h"
#include "reports/history_page.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace delpsc {
namespace {

using nlohmann::json;

using testing::fresh_dir;

json run(const std::string& id, const std::string& verdict, double seconds, long points) {
  return {{"id", id}, {"verdict", verdict}, {"mesh", {{"seconds", seconds}}}, {"verify", {{"seconds", 1.0}}},
          {"counts", {{"points", points}}}, {"pictures", {"surface.png"}}};
}

json night_results(std::vector<json> cases, const std::string& shard = "1/1") {
  return {{"format", "delpsc-report"}, {"created", "t"}, {"selection", {{"shard", shard}}}, {"cases", cases},
          {"wall_seconds", 9.5}};
}

void write(const std::string& dir, const json& results) {
  ::mkdir(dir.c_str(), 0755);
  std::ofstream(dir + "/results.json") << results.dump();
}

TEST(History, ARowCountsVerdictsAndKeepsEachCase) {
  const json row = history_row(night_results({run("a", "pass", 2, 100), run("b", "fail", 3, 200),
                                              run("c", "crash", 0, 0)}),
                               "2026-12-14");
  EXPECT_EQ(row["night"], "2026-12-14");
  EXPECT_EQ(row["counts"]["pass"], 1);
  EXPECT_EQ(row["counts"]["fail"], 1);
  EXPECT_EQ(row["counts"]["crash"], 1);
  EXPECT_EQ(row["counts"]["undecided"], 0);  // always there, so the columns line up
  EXPECT_EQ(row["counts"]["xfail"], 0);
  EXPECT_DOUBLE_EQ(row["case_seconds"].get<double>(), 2 + 1 + 3 + 1 + 0 + 1);
  EXPECT_DOUBLE_EQ(row["wall_seconds"].get<double>(), 9.5);
  EXPECT_EQ(row["cases"]["b"]["vertices"], 200);
  EXPECT_EQ(row["cases"]["b"]["verdict"], "fail");
  EXPECT_EQ(row["cases"]["b"]["picture"], "cases/b/surface.png");
}

// A row without counts or cases (not written by delpsc) would leave the
// page reading fields that are not there: it is left out, the rest kept.
TEST(History, AMalformedRowIsLeftOutAndTheNightStillJoins) {
  const std::string root = fresh_dir("history-malformed");
  std::ofstream(root + "/history.json")
      << R"({"format":"delpsc-history","version":1,"nights":[{"night":"a"},{"night":"b","counts":{"pass":"x"},"cases":{}},)"
      << R"({"night":"2026-12-10","counts":{"pass":1},"cases":{"a":{"verdict":"pass","seconds":1}},"case_seconds":1}]})";
  const json h = update_history(root, "2026-12-14", night_results({run("a", "pass", 1, 1)}));
  ASSERT_EQ(h["nights"].size(), 2u);
  EXPECT_EQ(h["nights"][0]["night"], "2026-12-10");
  EXPECT_EQ(h["nights"][1]["night"], "2026-12-14");
  struct stat st;
  EXPECT_EQ(::stat((root + "/history.html").c_str(), &st), 0) << "the page is written";
}

TEST(History, AnUpdateReplacesItsNightAndKeepsNightOrder) {
  const std::string root = fresh_dir("history");
  update_history(root, "2026-12-14", night_results({run("a", "fail", 1, 1)}));
  update_history(root, "2026-12-12", night_results({run("a", "pass", 1, 1)}));
  const json h = update_history(root, "2026-12-14", night_results({run("a", "pass", 1, 1)}));
  ASSERT_EQ(h["nights"].size(), 2u);
  EXPECT_EQ(h["nights"][0]["night"], "2026-12-12");
  EXPECT_EQ(h["nights"][1]["cases"]["a"]["verdict"], "pass");  // the rerun replaced the row
  EXPECT_EQ(json::parse(testing::slurp(root + "/history.json")), h);
  EXPECT_TRUE(std::ifstream(root + "/history.html").good());
}

TEST(History, RebuildReadsEveryWholeNightButNoShardOrStrayFolder) {
  const std::string root = fresh_dir("rebuild");
  write(root + "/2026-12-12", night_results({run("a", "pass", 1, 1)}));
  write(root + "/2026-12-13", night_results({run("a", "fail", 1, 1)}));
  write(root + "/shard-2", night_results({run("a", "pass", 1, 1)}, "2/4"));
  ::mkdir((root + "/notes").c_str(), 0755);
  const json h = rebuild_history(root);
  ASSERT_EQ(h["nights"].size(), 2u);
  EXPECT_EQ(h["nights"][1]["night"], "2026-12-13");
  EXPECT_THROW(rebuild_history(root + "/missing"), std::exception);
}

TEST(HistoryPage, NewlyFailingFirstThenFailingThenTheRestWithThumbnails) {
  const std::string root = fresh_dir("page");
  const json history = {
      {"nights",
       {history_row(night_results({run("a", "pass", 1, 1), run("b", "fail", 1, 1), run("c", "pass", 5, 1)}), "n1"),
        history_row(night_results({run("a", "pass", 1, 1), run("b", "fail", 1, 1), run("c", "fail", 7, 1)}), "n2")}}};
  write_history_page(history, root);
  const std::string page = testing::slurp(root + "/history.html");
  const auto c = page.find("n2/cases/c.html"), b = page.find("n2/cases/b.html"), a = page.find("n2/cases/a.html");
  ASSERT_NE(c, std::string::npos);
  EXPECT_LT(c, b);  // c went from pass to fail: first
  EXPECT_LT(b, a);  // b still fails: before the passing a
  EXPECT_NE(page.find("newly failing"), std::string::npos);
  EXPECT_NE(page.find("src=\"n2/cases/a/surface.png\""), std::string::npos);
  size_t plots = 0;
  for (size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1)) ++plots;
  EXPECT_EQ(plots, 3u);  // runs, total time, slowest cases
  EXPECT_NE(page.find(">c</text>"), std::string::npos);  // the slowest case has its line
}

}  // namespace
}  // namespace delpsc
