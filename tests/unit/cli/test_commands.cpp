// The happy paths of `delpsc import` and `delpsc info`, through the binary.
#include <gtest/gtest.h>

#include "psc/psc_json.h"
#include "support/run_command.h"

namespace delpsc {
namespace {

const std::string kBin = DELPSC_BINARY;
std::string cad(const std::string& name) { return std::string(DELPSC_CGAL_DATA) + "/" + name; }

TEST(Commands, ImportWritesAValidPscAndSaysWhatItFound) {
  const std::string out = ::testing::TempDir() + "/fandisk.psc.json";
  const auto r = testing::run_command(kBin + " import " + cad("fandisk.off") + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("25 corners, 35 curves, 12 patches, 1 volumes"), std::string::npos) << r.out;
  const Psc psc = read_psc_json(out);
  EXPECT_EQ(psc.patches.size(), 12u);

  const auto info = testing::run_command(kBin + " info " + out);
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("valid"), std::string::npos);
  EXPECT_NE(info.out.find("patches (D2): 12"), std::string::npos) << info.out;
}

TEST(Commands, ImportIsDeterministic) {
  const std::string a = ::testing::TempDir() + "/anchor-a.psc.json", b = ::testing::TempDir() + "/anchor-b.psc.json";
  ASSERT_EQ(testing::run_command(kBin + " import " + cad("anchor.off") + " -o " + a).exit_code, 0);
  ASSERT_EQ(testing::run_command(kBin + " import " + cad("anchor.off") + " -o " + b).exit_code, 0);
  EXPECT_EQ(testing::slurp(a), testing::slurp(b));
}

TEST(Commands, InfoJsonOnASurface) {
  const auto r = testing::run_command(kBin + " info --json " + cad("cube.off"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"curves\": 12"), std::string::npos) << r.out;
}

TEST(Commands, HelpListsExitCodes) {
  const auto r = testing::run_command(kBin + " --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos);
  const auto sub = testing::run_command(kBin + " import --help");
  EXPECT_EQ(sub.exit_code, 0);
  EXPECT_NE(sub.out.find("--angle"), std::string::npos);
}

}  // namespace
}  // namespace delpsc
