// `delpsc mesh` as a newcomer runs it: no -o, a log instead of a terminal,
// and the verify table they read next.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "support/run_command.h"

namespace delpsc {
namespace {

const std::string kBin = DELPSC_BINARY;
std::string cad(const std::string& name) { return std::string(DELPSC_CGAL_DATA) + "/" + name; }

// A copy of fandisk in a folder of its own, so the default output lands there.
std::string fandisk_copy(const std::string& folder) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / folder;
  std::filesystem::create_directories(dir);
  const auto to = dir / "fandisk.off";
  std::filesystem::copy_file(cad("fandisk.off"), to, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(dir / "fandisk.vtu");
  return to.string();
}

TEST(MeshFirstRun, WithoutOutputWritesTheInputsNameWithVtuNextToIt) {
  const std::string in = fandisk_copy("mesh-no-o");
  const auto r = testing::run_command(kBin + " mesh " + in + " --lambda-rel 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string out = std::filesystem::path(in).replace_extension(".vtu").string();
  EXPECT_TRUE(std::filesystem::exists(out)) << r.out;
  EXPECT_NE(r.out.find("wrote " + out + " (no -o: next to the input)"), std::string::npos) << r.out;
}

TEST(MeshFirstRun, ProgressInALogIsOnePlainLinePerPhase) {
  const std::string in = fandisk_copy("mesh-log");
  // stderr is a file here, not a terminal: no carriage returns, no repeated phase.
  const auto r = testing::run_command(kBin + " mesh " + in + " --lambda-rel 0.01");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  std::istringstream lines(r.err);
  std::string line, previous_phase;
  int shown = 0;
  while (std::getline(lines, line)) {
    ASSERT_EQ(line.rfind("delpsc mesh: ", 0), 0u) << line;
    std::istringstream words(line.substr(13));
    std::string phase;
    words >> phase;
    EXPECT_NE(phase, previous_phase) << r.err;
    EXPECT_NE(line.find(" vertices "), std::string::npos) << line;
    EXPECT_NE(line.find("/s"), std::string::npos) << line;
    previous_phase = phase;
    ++shown;
  }
  EXPECT_GE(shown, 1) << "a 1-second run logs at least its first phase\n" << r.err;
}

TEST(MeshFirstRun, TheVerifyTableFitsAHundredColumns) {
  const std::string in = fandisk_copy("verify-width");
  ASSERT_EQ(testing::run_command(kBin + " mesh " + in + " --lambda-rel 0.05 --quiet").exit_code, 0);
  const std::string mesh = std::filesystem::path(in).replace_extension(".vtu").string();
  const std::string json = ::testing::TempDir() + "/verify-width.json";
  const auto r = testing::run_command(kBin + " verify " + in + " " + mesh + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) EXPECT_LE(line.size(), 100u) << line;
  // The JSON keeps every figure the table wrapped.
  EXPECT_NE(testing::slurp(json).find("\"undecided_k3_j3\""), std::string::npos);
  EXPECT_NE(r.out.find("undecided_k3_j3="), std::string::npos) << r.out;
}

}  // namespace
}  // namespace delpsc
