// `delpsc generate` through the binary, and the generated fixtures in
// tests/fixtures/generated/ against the generators that made them.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <unistd.h>

#include "generators/generators.h"
#include "psc/psc_json.h"
#include "psc/validate.h"
#include "support/run_command.h"

namespace delpsc {
namespace {

const std::string kBin = DELPSC_BINARY;
// Per-process names: several worktrees may run this suite at once.
std::string temp(const std::string& name) { return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-" + name; }

TEST(GenerateCommand, ListShowsFamiliesAndRanges) {
  const auto r = testing::run_command(kBin + " generate --list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const FamilyInfo& f : generator_families()) EXPECT_NE(r.out.find(f.name), std::string::npos) << f.name;
  EXPECT_NE(r.out.find("angle_deg = 10  in [1, 90]"), std::string::npos) << r.out;
}

TEST(GenerateCommand, WritesAValidDeterministicFile) {
  const std::string a = temp("gen-a.psc.json"), b = temp("gen-b.psc.json");
  const std::string cmd = kBin + " generate book --seed 5 --set pages=4 --set jitter=0.3 -o ";
  const auto r = testing::run_command(cmd + a);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 patches, 0 volumes"), std::string::npos) << r.out;
  ASSERT_EQ(testing::run_command(cmd + b).exit_code, 0);
  EXPECT_EQ(testing::slurp(a), testing::slurp(b));
  const Psc psc = read_psc_json(a);
  EXPECT_TRUE(validate(psc).ok());
  EXPECT_EQ(psc_to_json_text(psc), psc_to_json_text(generate_psc("book", 5, {{"pages", 4}, {"jitter", 0.3}})));
}

TEST(GenerateCommand, BadRequestsExitWithTwoAndWriteNothing) {
  const std::string out = temp("gen-bad.psc.json");
  std::remove(out.c_str());
  for (const std::string& args : std::vector<std::string>{"generate no-such-family -o " + out, "generate wedge --set angle_deg=0.1 -o " + out,
                                 "generate wedge --set bogus=1 -o " + out, "generate wedge --set angle_deg -o " + out,
                                 std::string("generate wedge"), "generate -o " + out}) {
    const auto r = testing::run_command(kBin + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_TRUE(testing::slurp(out).empty()) << args;
  }
}

// Each MANIFEST line: FILE FAMILY SEED [key=value ...]; the file must be
// exactly what the generator writes today (regenerate.sh refreshes them).
TEST(Fixtures, MatchTheGenerators) {
  const std::string dir = std::string(DELPSC_FIXTURES) + "/generated/";
  std::ifstream manifest(dir + "MANIFEST");
  ASSERT_TRUE(manifest.good());
  std::string line;
  int checked = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string file, family, kv;
    std::uint64_t seed = 0;
    in >> file >> family >> seed;
    ParamValues params;
    while (in >> kv) parse_param_assignment(kv, params);
    const std::string text = testing::slurp(dir + file);
    EXPECT_EQ(text, psc_to_json_text(generate_psc(family, seed, params)))
        << file << " is stale: run tests/fixtures/generated/regenerate.sh";
    EXPECT_TRUE(validate(parse_psc_json(text, file)).ok()) << file;
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

}  // namespace
}  // namespace delpsc
