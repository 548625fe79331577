// Kept counterexamples: the files, their replay by status, and the corpus
// manifest entry that makes them regression cases.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "fuzz/counterexample.h"
#include "psc/errors.h"
#include "reports/manifest.h"

namespace delpsc {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / (std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// A genus-5 surface meshed at half the diagonal: far too coarse to keep its
// handles, so "certify" (with no further halvings) fails, every time. (Genus
// 2 certifies there: its seed balls follow the curvature, property 3(a), and
// the Disk Condition points around them keep both handles.)
FuzzOutcome coarse_genus() {
  FuzzOutcome o;
  o.input.family = "genus";
  o.input.params = {{"genus", 5}};
  o.failures = {{"certify", "betti-mismatch patch:0"}};
  return o;
}

FuzzOptions one_lambda(double lambda_rel) {
  FuzzOptions o;
  o.lambda_rel = lambda_rel;
  o.halvings = 0;
  o.check_determinism = false;
  o.certify_halvings = 0;
  return o;
}

void set_status(const std::string& case_json, const std::string& status) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(std::ifstream(case_json));
  j["status"] = status;
  std::ofstream(case_json) << j.dump(1) << "\n";
}

}  // namespace

// One case, kept in the formatting the manifest has (indent 1).
void write_small_manifest(const std::string& path) {
  std::ofstream(path) << R"({
 "format": "delpsc-corpus",
 "version": 1,
 "cases": [
  {
   "name": "box",
   "source": {
    "generator": "box",
    "seed": 1
   },
   "tags": [
    "smoke"
   ],
   "params": [
    {
     "name": "coarse",
     "lambda_rel": 0.1
    }
   ]
  }
 ]
}
)";
}

namespace {

TEST(Counterexample, RoundTripsThroughItsFiles) {
  const std::string dir = temp_dir("ce-roundtrip");
  const std::string path = write_counterexample(coarse_genus(), "certify", one_lambda(0.5), dir);
  EXPECT_EQ(fs::path(path).filename().string().rfind("fuzz-certify-genus-s1-", 0), 0u) << path;
  Counterexample k = read_counterexample(path);
  EXPECT_EQ(k.property, "certify");
  EXPECT_EQ(k.status, "open");
  EXPECT_EQ(k.input.family, "genus");
  EXPECT_EQ(k.input.params.at("genus"), 5);
  EXPECT_EQ(k.options.lambda_rel, 0.5);
  EXPECT_EQ(k.options.halvings, 0);
  EXPECT_TRUE(fs::exists(k.psc_path)) << k.psc_path;
  set_rc_params(path, "reproduce=abc");
  EXPECT_EQ(read_counterexample(path).rc_params, "reproduce=abc");
}

TEST(Counterexample, MalformedCaseFileIsNamed) {
  const std::string dir = temp_dir("ce-bad");
  std::ofstream(dir + "/bad.case.json") << R"({"format": "delpsc-counterexample", "property": "t1-t2"})";
  try {
    read_counterexample(dir + "/bad.case.json");
    FAIL() << "a case without family was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.case.json"), std::string::npos) << e.what();
  }
}

TEST(Counterexample, OpenCaseThatStillFailsIsAsExpected) {
  const std::string path = write_counterexample(coarse_genus(), "certify", one_lambda(0.5), temp_dir("ce-open"));
  const ReplayResult r = replay_counterexample(path);
  EXPECT_FALSE(r.property_holds);
  EXPECT_TRUE(r.as_expected) << r.summary;
  EXPECT_EQ(r.verdict, "xfail") << r.summary;
}

// The whole set of failing properties is compared with the recorded one.
Counterexample open_case(std::vector<std::string> failing) {
  Counterexample k;
  k.property = failing.front();
  k.failing = failing;
  k.status = "open";
  return k;
}

FuzzOutcome outcome_failing(const std::vector<std::string>& properties) {
  FuzzOutcome o;
  for (const auto& p : properties) o.failures.push_back({p, "found"});
  return o;
}

TEST(Counterexample, ReplayOfAnOpenCaseIsAnXfailOnlyWithTheRecordedFailures) {
  const Counterexample k = open_case({"certify"});
  EXPECT_EQ(judge_replay(k, outcome_failing({"certify"}), "k.case.json").verdict, "xfail");
  const ReplayResult more = judge_replay(k, outcome_failing({"certify", "t1-t2"}), "k.case.json");
  EXPECT_EQ(more.verdict, "fail");
  EXPECT_FALSE(more.as_expected);
  EXPECT_NE(more.summary.find("NEW FAILURE on an open case: t1-t2"), std::string::npos) << more.summary;
  const ReplayResult fewer = judge_replay(open_case({"certify", "t1-t2"}), outcome_failing({"certify"}), "k.case.json");
  EXPECT_EQ(fewer.verdict, "fail");
  EXPECT_NE(fewer.summary.find("t1-t2 now hold"), std::string::npos) << fewer.summary;
}

TEST(Counterexample, ReplayOfAFixedCaseFailsOnAnyFailure) {
  Counterexample k = open_case({"certify"});
  k.status = "fixed";
  EXPECT_EQ(judge_replay(k, outcome_failing({}), "k.case.json").verdict, "pass");
  EXPECT_EQ(judge_replay(k, outcome_failing({"deterministic"}), "k.case.json").verdict, "fail");
}

TEST(Counterexample, ReplayThatCannotBeJudgedIsUndecidedNeverAPass) {
  Counterexample k = open_case({"certify"});
  k.status = "fixed";
  FuzzOutcome o;
  o.undecided.push_back({"certify", "tbp undecided"});
  const ReplayResult r = judge_replay(k, o, "k.case.json");
  EXPECT_EQ(r.verdict, "undecided");
  EXPECT_FALSE(r.as_expected);
  EXPECT_FALSE(r.property_holds);
}

TEST(Counterexample, FixedCaseThatFailsAgainIsARegression) {
  const std::string path = write_counterexample(coarse_genus(), "certify", one_lambda(0.5), temp_dir("ce-regr"));
  set_status(path, "fixed");
  const ReplayResult r = replay_counterexample(path);
  EXPECT_FALSE(r.as_expected);
  EXPECT_NE(r.summary.find("REGRESSION"), std::string::npos) << r.summary;
}

TEST(Counterexample, OpenCaseThatNowHoldsAsksToBeMarkedFixed) {
  FuzzOutcome box;
  box.input.family = "box";
  box.failures = {{"t1-t2", "(recorded before a fix)"}};
  const std::string path = write_counterexample(box, "t1-t2", one_lambda(0.3), temp_dir("ce-fixed"));
  const ReplayResult r = replay_counterexample(path);
  EXPECT_TRUE(r.property_holds) << r.summary;
  EXPECT_FALSE(r.as_expected);
  EXPECT_NE(r.summary.find("\"fixed\""), std::string::npos) << r.summary;
  set_status(path, "fixed");
  EXPECT_TRUE(replay_counterexample(path).as_expected);
}

TEST(Counterexample, AddedToTheManifestAsAReadableRegressionCase) {
  const std::string dir = temp_dir("ce-manifest");
  const std::string manifest = dir + "/manifest.json";
  write_small_manifest(manifest);
  const std::size_t before = read_manifest(manifest).cases.size();
  FuzzOptions two = one_lambda(0.5);
  two.halvings = 1;
  const std::string path = write_counterexample(coarse_genus(), "certify", two, dir + "/regression");
  ASSERT_TRUE(add_to_manifest(path, manifest));
  EXPECT_FALSE(add_to_manifest(path, manifest)) << "added twice";
  const Manifest m = read_manifest(manifest);
  ASSERT_EQ(m.cases.size(), before + 1);
  const CorpusCase& c = m.cases.back();
  EXPECT_EQ(c.name + ".case.json", fs::path(path).filename().string());
  EXPECT_TRUE(c.has_tag("regression"));
  EXPECT_EQ(c.source.kind, CaseSource::Kind::File);
  EXPECT_TRUE(fs::exists(fs::path(dir) / c.source.path)) << c.source.path;
  ASSERT_EQ(c.params.size(), 2u);
  EXPECT_EQ(c.params[0].lambda_rel, 0.5);
  EXPECT_EQ(c.params[1].lambda_rel, 0.25);
  EXPECT_EQ(c.params[1].must_pass, (std::vector<std::string>{"vertices", "manifold", "boundary", "topology", "tbp"}));
  EXPECT_NE(c.note.find("delpsc fuzz --replay"), std::string::npos) << c.note;
  // The edit keeps the rest of the file as it was.
  std::ifstream in(manifest);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("{\n \"format\": \"delpsc-corpus\",\n \"version\": 1,\n \"cases\": [\n  {\n   \"name\": \"box\",", 0), 0u)
      << text.substr(0, 200);
}

}  // namespace
}  // namespace delpsc
