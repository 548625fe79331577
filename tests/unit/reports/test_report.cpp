// The report harness on its own corpus (tests/fixtures/report): a mesher that
// crashes and one that hangs are reported as such while the rest completes.
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "reports/html_report.h"
#include "reports/report.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace delpsc {
namespace {

using nlohmann::json;

const json* find_case(const json& results, const std::string& id) {
  for (const json& c : results["cases"])
    if (c["id"] == id) return &c;
  return nullptr;
}

using testing::fresh_dir;

ReportOptions test_options(const std::string& out) {
  ReportOptions o;
  o.manifest = std::string(DELPSC_FIXTURES) + "/report/manifest.json";
  o.out_dir = out;
  o.tags = {"smoke"};
  o.render = false;
  o.delpsc_binary = DELPSC_BINARY;
  return o;
}

TEST(Report, CrashAndHangAreOutcomesAndTheRestCompletes) {
  const std::string root = fresh_dir("report");
  const json results = run_report(test_options(root + "/2026-12-12"));
  ASSERT_EQ(results["cases"].size(), 3u);
  const json* crasher = find_case(results, "crasher-coarse");
  const json* hanger = find_case(results, "hanger-coarse");
  const json* box = find_case(results, "box-cgal-coarse");
  ASSERT_TRUE(crasher && hanger && box);
  EXPECT_EQ((*crasher)["verdict"], "crash");
  EXPECT_NE((*crasher)["why"].get<std::string>().find("signal 11"), std::string::npos);
  EXPECT_EQ((*hanger)["verdict"], "timeout");
  EXPECT_EQ((*box)["mesh"]["outcome"], "ok");  // it completed despite its neighbours
  EXPECT_GT((*box)["counts"]["tetrahedra"].get<long>(), 0);

  const std::string index = testing::slurp(root + "/2026-12-12/index.html");
  EXPECT_NE(index.find("<table id=\"grid\">"), std::string::npos);
  EXPECT_NE(index.find("crasher"), std::string::npos);
  EXPECT_TRUE(std::ifstream(root + "/2026-12-12/cases/hanger-coarse.html").good());
  EXPECT_EQ(json::parse(testing::slurp(root + "/2026-12-12/results.json"))["cases"].size(), 3u);
  // The night joined the history in the parent folder.
  const json history = json::parse(testing::slurp(root + "/history.json"));
  ASSERT_EQ(history["nights"].size(), 1u);
  EXPECT_EQ(history["nights"][0]["night"], "2026-12-12");
  EXPECT_EQ(history["nights"][0]["counts"]["crash"], 1);
}

TEST(Report, ComparesWithThePreviousReportBesideIt) {
  json before = {{"created", "yesterday"},
                 {"cases", {{{"id", "a"}, {"verdict", "pass"}}, {{"id", "b"}, {"verdict", "fail"}},
                            {{"id", "c"}, {"verdict", "pass"}}}}};
  json now = {{"cases", {{{"id", "a"}, {"verdict", "crash"}}, {{"id", "b"}, {"verdict", "pass"}},
                         {{"id", "c"}, {"verdict", "pass"}}, {{"id", "d"}, {"verdict", "fail"}}}}};
  const json diff = compare_results(now, before);
  EXPECT_EQ(diff["newly_failing"], json::array({"a"}));
  EXPECT_EQ(diff["newly_fixed"], json::array({"b"}));
  EXPECT_EQ(diff["previous"], "yesterday");
  EXPECT_EQ(compare_results(now, nullptr)["newly_failing"].size(), 0u);
}

TEST(Report, ShardsMergeIntoTheWholeReport) {
  const std::string root = fresh_dir("shards");
  for (int i = 1; i <= 2; ++i) {
    ReportOptions o = test_options(root + "/shard" + std::to_string(i));
    o.shard = {i, 2};
    o.tags = {"smoke"};
    run_report(o);
  }
  const json merged = merge_reports({root + "/shard1", root + "/shard2"}, root + "/all");
  ASSERT_EQ(merged["cases"].size(), 3u);
  EXPECT_EQ(merged["cases"][0]["id"], "box-cgal-coarse");  // sorted by id
  EXPECT_EQ(merged["summary"]["crash"], 1);
  EXPECT_TRUE(std::ifstream(root + "/all/index.html").good());
  // Only the merged night is history; a shard's slice is not.
  const json history = json::parse(testing::slurp(root + "/history.json"));
  ASSERT_EQ(history["nights"].size(), 1u);
  EXPECT_EQ(history["nights"][0]["night"], "all");

  // Balanced by the merged night's times, the slices still cover every run once.
  for (int i = 1; i <= 2; ++i) {
    ReportOptions o = test_options(root + "/costed" + std::to_string(i));
    o.shard = {i, 2};
    o.tags = {"smoke"};
    o.shard_costs = root + "/all/results.json";
    const json part = run_report(o);
    EXPECT_EQ(part["selection"]["shard_costs"], o.shard_costs);
  }
  const json costed = merge_reports({root + "/costed1", root + "/costed2"}, root + "/costed");
  ASSERT_EQ(costed["cases"].size(), merged["cases"].size());
  for (size_t k = 0; k < merged["cases"].size(); ++k) EXPECT_EQ(costed["cases"][k]["id"], merged["cases"][k]["id"]);
}

}  // namespace
}  // namespace delpsc
