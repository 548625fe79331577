#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "psc/errors.h"
#include "reports/case_runner.h"
#include "reports/shard_costs.h"
#include "support/temp_dir.h"

namespace delpsc {
namespace {

using testing::write_temp;

std::vector<CorpusCase> cases_named(int n) {
  std::vector<CorpusCase> out;
  for (int i = 0; i < n; ++i) {
    CorpusCase c;
    c.name = "c" + std::to_string(i);
    ParamSet p;
    p.name = "p";
    c.params.push_back(p);
    out.push_back(c);
  }
  return out;
}

double slice_cost(const std::vector<CorpusCase>& slice, const RunCosts& costs) {
  double total = 0;
  for (const CorpusCase& c : slice) total += costs.at(case_id(c, c.params[0]));
  return total;
}

// One slow case and ten quick ones: every n-th case would give one slice the
// slow case and half the quick ones (15 against 5 seconds).
TEST(ShardCosts, SlicesAreBalancedByCostAndCoverEveryCaseOnce) {
  const std::vector<CorpusCase> cases = cases_named(11);
  RunCosts costs;
  for (int i = 0; i < 11; ++i) costs["c" + std::to_string(i) + "-p"] = i == 0 ? 10.0 : 1.0;
  std::multiset<std::string> seen;
  double most = 0;
  for (int i = 1; i <= 2; ++i) {
    const std::vector<CorpusCase> slice = balanced_slice(cases, {i, 2}, costs);
    for (const CorpusCase& c : slice) seen.insert(c.name);
    most = std::max(most, slice_cost(slice, costs));
    const std::vector<CorpusCase> again = balanced_slice(cases, {i, 2}, costs);
    ASSERT_EQ(again.size(), slice.size());
    for (size_t k = 0; k < slice.size(); ++k) EXPECT_EQ(again[k].name, slice[k].name);  // the same partition every time
  }
  EXPECT_EQ(seen.size(), 11u);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(seen.count("c" + std::to_string(i)), 1u);
  EXPECT_DOUBLE_EQ(most, 10.0);
  // The slices keep manifest order.
  const std::vector<CorpusCase> quick = balanced_slice(cases, {2, 2}, costs);
  for (size_t k = 1; k < quick.size(); ++k) EXPECT_LT(std::stoi(quick[k - 1].name.substr(1)), std::stoi(quick[k].name.substr(1)));
}

// A run the costs do not know (a new case) counts as the median known run.
TEST(ShardCosts, AnUnknownRunCostsTheMedian) {
  const std::vector<CorpusCase> cases = cases_named(4);
  const RunCosts costs = {{"c0-p", 9.0}, {"c1-p", 3.0}, {"c2-p", 3.0}};  // c3 is new: 3 s
  const std::vector<CorpusCase> first = balanced_slice(cases, {1, 2}, costs);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].name, "c0");
  EXPECT_EQ(balanced_slice(cases, {2, 2}, costs).size(), 3u);
}

TEST(ShardCosts, ReadsAHistoryOrAResultsFileAndRefusesOthers) {
  const RunCosts from_history = read_run_costs(write_temp("shard-costs-history.json", R"({"format":"delpsc-history","version":1,
    "nights":[{"night":"a","cases":{"x-p":{"seconds":1.0}}},{"night":"b","cases":{"x-p":{"seconds":4.0},"y-p":{"seconds":2.0}}}]})"));
  EXPECT_EQ(from_history, (RunCosts{{"x-p", 4.0}, {"y-p", 2.0}}));  // the latest night
  const RunCosts from_results = read_run_costs(write_temp("results.json", R"({"format":"delpsc-report","version":1,
    "cases":[{"id":"x-p","mesh":{"seconds":1.5},"verify":{"seconds":0.5},"render":{"seconds":1.0}}]})"));
  EXPECT_EQ(from_results, (RunCosts{{"x-p", 3.0}}));
  for (const char* bad : {R"({"format":"delpsc-history","nights":[]})", R"({"format":"delpsc-corpus"})", "not json"}) {
    try {
      read_run_costs(write_temp("bad-costs.json", bad));
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.rule(), "shard-costs") << bad;
      EXPECT_NE(std::string(e.what()).find("bad-costs.json"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_run_costs(::testing::TempDir() + "/no-such-history.json"), InputError);
}

}  // namespace
}  // namespace delpsc
