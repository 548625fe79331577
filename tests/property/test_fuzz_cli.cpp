// `delpsc fuzz` through the binary: a few seconds of campaign, its summary.
#include <gtest/gtest.h>

#include <unistd.h>

#include "support/run_command.h"

namespace delpsc {
namespace {

TEST(FuzzCommand, ShortCampaignPrintsItsFigures) {
  const std::string out = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-fuzz";
  const auto r = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --minutes 0.05 --jobs 1 --families box " +
                                      "--halvings 0 --lambda-rel 0.5 --out " + out);
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.exit_code << "\n" << r.err;
  EXPECT_NE(r.out.find("cases/min"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("failures by property:"), std::string::npos) << r.out;
}

TEST(FuzzCommand, UnknownFamilyIsBadUsage) {
  const auto r = testing::run_command(std::string(DELPSC_BINARY) + " fuzz --minutes 0.01 --families nope");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
}

}  // namespace
}  // namespace delpsc
