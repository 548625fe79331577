// The report's verdicts: pass, fail, undecided (a check could not decide),
// xfail (an open regression case failing exactly where its record says).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "reports/expected_failures.h"

namespace delpsc {
namespace {

namespace fs = std::filesystem;

// An open regression case of `property` kept in a temporary folder; returns its input path.
std::string kept_case(const std::string& property, const std::string& status) {
  const fs::path d = fs::path(::testing::TempDir()) / (std::to_string(::getpid()) + "-xfail-" + property + status);
  fs::create_directories(d);
  std::ofstream(d / "k.case.json") << R"({"format": "delpsc-counterexample", "property": ")" << property
                                   << R"(", "status": ")" << status << R"(", "failures": [{"property": ")" << property
                                   << R"(", "message": "m"}]})";
  return (d / "k.psc.json").string();
}

CorpusCase regression_case() {
  CorpusCase c;
  c.name = "k";
  c.tags = {"regression"};
  c.params.resize(2);
  c.params[0].lambda_rel = 0.2;
  c.params[1].lambda_rel = 0.1;
  return c;
}

TEST(ExpectedFailures, OpenHomeomorphicCaseMayFailTopologyAndTbpAtItsFinestLambdaOnly) {
  const CorpusCase c = regression_case();
  const std::string input = kept_case("homeomorphic", "open");
  EXPECT_EQ(expected_failure(c, c.params[1], input).checks, (std::vector<std::string>{"tbp", "topology"}));
  EXPECT_TRUE(expected_failure(c, c.params[0], input).checks.empty());
  EXPECT_TRUE(expected_failure(c, c.params[1], kept_case("homeomorphic", "fixed")).checks.empty());
  EXPECT_TRUE(expected_failure(c, c.params[1], "/nowhere/k.psc.json").checks.empty());
  EXPECT_EQ(expected_failure(c, c.params[1], kept_case("certify", "open")).checks, (std::vector<std::string>{"tbp", "topology"}));
  EXPECT_TRUE(expected_failure(c, c.params[0], kept_case("certify", "open")).checks.empty());
}

TEST(ExpectedFailures, Verdicts) {
  ExpectedFailure none, tbp;
  tbp.checks = {"tbp", "topology"};
  EXPECT_EQ(expectation_verdict({}, none), "pass");
  EXPECT_EQ(expectation_verdict({{"tbp", "fail"}}, none), "fail");
  EXPECT_EQ(expectation_verdict({{"tbp", "undecided"}}, none), "undecided");
  EXPECT_EQ(expectation_verdict({{"tbp", "fail"}}, tbp), "xfail");
  EXPECT_EQ(expectation_verdict({{"tbp", "fail"}, {"manifold", "fail"}}, tbp), "fail");  // a new failure
  EXPECT_EQ(expectation_verdict({{"tbp", "fail"}, {"manifold", "undecided"}}, tbp), "undecided");
  EXPECT_EQ(expectation_verdict({}, tbp), "fail");  // an open case that passes must be marked fixed
  EXPECT_EQ(expectation_verdict({}, tbp, true), "xfail");  // tbp fails as recorded, outside must_pass
}

// The report meshes with the manifest's budgets, not the case's: it cannot
// tell that a terminates case is fixed, only that it still fails.
TEST(ExpectedFailures, TerminatesIsJudgedByTheReplayNotTheReport) {
  const CorpusCase c = regression_case();
  const ExpectedFailure open = expected_failure(c, c.params[0], kept_case("terminates", "open"));
  EXPECT_EQ(open.checks, std::vector<std::string>{"mesh"});
  EXPECT_FALSE(open.judged_here);
  EXPECT_EQ(expectation_verdict({}, open), "pass");
  EXPECT_EQ(expectation_verdict({{"mesh", "timeout"}}, open), "xfail");
  EXPECT_TRUE(expected_failure(c, c.params[1], kept_case("homeomorphic", "open")).judged_here);
}

}  // namespace
}  // namespace delpsc
