// The smoke report through a real Slurm: 4 shards as a job array and a merge
// job, on a single-node cluster this test starts and stops; the merged
// verdicts must be a local run's.
#include <sys/stat.h>

#include <cstdlib>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"

namespace delpsc {
namespace {

using nlohmann::json;

const std::string kCluster = DELPSC_SLURM_DIR;
const std::string kScript = std::string(DELPSC_SOURCE_DIR) + "/scripts/slurm-local.sh";
const std::string kSelection = std::string(" --tags smoke --no-pictures --manifest ") + DELPSC_SOURCE_DIR +
                               "/corpus/manifest.json --cad-dir " + DELPSC_CGAL_DATA;

// Starts the cluster for the suite and stops its daemons after, pass or fail.
class SlurmReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto r = testing::run_command("bash " + kScript + " start " + kCluster);
    started_ = r.exit_code == 0;
    if (!started_) std::cerr << r.out << r.err;
    ::setenv("SLURM_CONF", (kCluster + "/slurm.conf").c_str(), 1);
  }
  static void TearDownTestSuite() { testing::run_command("bash " + kScript + " stop " + kCluster); }
  static bool started_;
};
bool SlurmReport::started_ = false;

std::map<std::string, std::string> verdicts(const std::string& dir) {
  std::map<std::string, std::string> out;
  const json r = json::parse(testing::slurp(dir + "/results.json"));
  for (const json& c : r["cases"]) out[c["id"].get<std::string>()] = c["verdict"].get<std::string>();
  return out;
}

TEST_F(SlurmReport, FourShardsMergeToTheLocalVerdicts) {
  ASSERT_TRUE(started_) << "the single-node Slurm did not start (logs in " << kCluster << "/log)";
  const std::string work = kCluster + "/runs";
  testing::run_command("rm -rf " + work);
  const auto local = testing::run_command(std::string(DELPSC_BINARY) + " report --jobs 2" + kSelection + " -o " +
                                          work + "/local/night");
  ASSERT_LE(local.exit_code, 1) << local.err;
  const auto slurm = testing::run_command(std::string(DELPSC_BINARY) + " report --slurm 4 --jobs 1 --wait --sbatch-args \"--time=10:00 --nice=0\"" +
                                          kSelection + " -o " + work + "/slurm/night");
  ASSERT_EQ(slurm.exit_code, local.exit_code) << slurm.out << slurm.err;
  EXPECT_NE(slurm.out.find("submitted shard array"), std::string::npos) << slurm.out;

  const auto want = verdicts(work + "/local/night"), got = verdicts(work + "/slurm/night");
  EXPECT_EQ(got, want);
  EXPECT_GE(want.size(), 10u);
  // Every shard ran as its own array task, each with its slice.
  for (int i = 1; i <= 4; ++i) {
    const json part = json::parse(testing::slurp(work + "/slurm/night/shards/" + std::to_string(i) + "/results.json"));
    EXPECT_EQ(part["selection"]["shard"], std::to_string(i) + "/4");
    EXPECT_FALSE(part["cases"].empty());
  }
  // The merged page lists every run with the local page's verdict counts.
  const std::string page = testing::slurp(work + "/slurm/night/index.html");
  const std::string local_page = testing::slurp(work + "/local/night/index.html");
  for (const auto& [id, _] : want) EXPECT_NE(page.find("cases/" + id + ".html"), std::string::npos) << id;
  const auto counts = [](const std::string& p) { return p.substr(p.find(" runs:"), p.find("</p>", p.find(" runs:")) - p.find(" runs:")); };
  EXPECT_EQ(counts(page), counts(local_page));
  // The merged night joined the history beside it.
  EXPECT_EQ(json::parse(testing::slurp(work + "/slurm/history.json"))["nights"].size(), 1u);

  // The next night's shards are balanced by that history, frozen at submission.
  const auto next = testing::run_command(std::string(DELPSC_BINARY) + " report --slurm 4 --jobs 1 --wait --sbatch-args \"--time=10:00 --nice=0\"" +
                                         kSelection + " -o " + work + "/slurm/night2");
  ASSERT_EQ(next.exit_code, local.exit_code) << next.out << next.err;
  EXPECT_EQ(verdicts(work + "/slurm/night2"), want);
  for (int i = 1; i <= 4; ++i) {
    const json part = json::parse(testing::slurp(work + "/slurm/night2/shards/" + std::to_string(i) + "/results.json"));
    EXPECT_EQ(part["selection"]["shard_costs"], work + "/slurm/night2/slurm/costs.json");
  }
}

}  // namespace
}  // namespace delpsc
