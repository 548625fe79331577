// `delpsc fuzz` through the binary: a few seconds of campaign, its summary.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "reports/manifest.h"

#include "support/run_command.h"

namespace delpsc {

void write_small_manifest(const std::string& path);  // test_counterexample.cpp

namespace {

TEST(FuzzCommand, ShortCampaignPrintsItsFigures) {
  const std::string out = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-fuzz";
  const auto r = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --minutes 0.05 --jobs 1 --families box " +
                                      "--halvings 0 --lambda-rel 0.5 --no-manifest --out " + out);
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 4) << r.exit_code << "\n" << r.err;
  EXPECT_NE(r.out.find("cases/min"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("failures by property:"), std::string::npos) << r.out;
}

TEST(FuzzCommand, CampaignKeepsCounterexamplesInTheManifest) {
  const std::string dir = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-fuzz-keep";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string manifest = dir + "/manifest.json";
  write_small_manifest(manifest);
  // Genus 2 at half the diagonal cannot keep its handles: certify, allowed
  // no further halving, fails.
  const auto r = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --minutes 0.02 --jobs 1 --families genus " +
                                      "--halvings 0 --certify-halvings 0 --lambda-rel 0.5 --manifest " + manifest + " --out " + dir +
                                      "/regression");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("certify="), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(added to " + manifest + ")"), std::string::npos) << r.out;
  const Manifest m = read_manifest(manifest);
  EXPECT_TRUE(m.cases.back().has_tag("regression"));
  // The kept case replays as open: it fails exactly as recorded (an xfail).
  std::string kept;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/regression"))
    if (e.path().string().find(".case.json") != std::string::npos) kept = e.path().string();
  ASSERT_FALSE(kept.empty());
  const auto replay = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --replay " + kept);
  EXPECT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  EXPECT_NE(replay.out.find("xfail: XFAIL (open)"), std::string::npos) << replay.out;
}

// Two array tasks of one campaign and the merge of their summaries.
TEST(FuzzCommand, ShardsOfACampaignMergeIntoOneSummary) {
  const std::string dir = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-fuzz-shards";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  long tried = 0;
  for (int i = 1; i <= 2; ++i) {
    const std::string summary = dir + "/shard-" + std::to_string(i) + ".json";
    const auto r = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --minutes 0.03 --jobs 1 --families box " +
                                        "--halvings 0 --lambda-rel 0.5 --out " + dir + "/out --shard " +
                                        std::to_string(i) + "/2 --summary " + summary);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 4) << r.out << r.err;
    EXPECT_EQ(r.out.find("added to"), std::string::npos) << r.out;  // a shard leaves the manifest alone
    tried += nlohmann::json::parse(testing::slurp(summary))["tried"].get<long>();
  }
  EXPECT_GE(tried, 2);
  const auto merged = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --no-manifest --merge " + dir +
                                           "/shard-1.json " + dir + "/shard-2.json");
  EXPECT_TRUE(merged.exit_code == 0 || merged.exit_code == 1 || merged.exit_code == 4) << merged.err;
  EXPECT_NE(merged.out.find("delpsc fuzz: " + std::to_string(tried) + " cases"), std::string::npos) << merged.out;
  EXPECT_NE(merged.out.find("with 2 jobs"), std::string::npos) << merged.out;
  const auto bad = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --no-manifest --merge " +
                                        std::string(DELPSC_SOURCE_DIR) + "/corpus/manifest.json");
  EXPECT_EQ(bad.exit_code, 2) << bad.out << bad.err;
}

TEST(FuzzCommand, MissingManifestIsBadUsageBeforeTheCampaign) {
  const auto r = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --minutes 5 --manifest /nonexistent/m.json");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--no-manifest"), std::string::npos) << r.err;
}

TEST(FuzzCommand, UnknownFamilyIsBadUsage) {
  const auto r = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --minutes 0.01 --families nope");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
}

}  // namespace
}  // namespace delpsc
