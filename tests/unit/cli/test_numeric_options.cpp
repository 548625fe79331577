// Numeric options everywhere (mesh, generate --set, fuzz, bench, report,
// peer, verify): NaN, infinity, negative and out-of-range values are refused
// with exit 2, the option named, before any work starts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace delpsc {
namespace {

struct Refusal {
  std::string args;   // after `delpsc`; IN is replaced by a valid input file
  std::string names;  // stderr must contain this (the option, or the parameter)
};

TEST(NumericOptions, BadValuesAreRefusedNamingTheOption) {
  const std::string in = ::testing::TempDir() + "numeric-" + std::to_string(::getpid()) + ".off";
  std::ofstream(in) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const std::string out = ::testing::TempDir() + "numeric-out-" + std::to_string(::getpid());
  const std::vector<Refusal> cases = {
      {"mesh IN -o X.vtu --lambda nan", "--lambda nan: the value must be a finite number"},
      {"mesh IN -o X.vtu --lambda-rel inf", "--lambda-rel"},
      {"mesh IN -o X.vtu --lambda -0.1", "--lambda"},
      {"mesh IN -o X.vtu --rho -NaN", "--rho"},
      {"mesh IN -o X.vtu --rho 0.5", "--rho"},
      {"mesh IN -o X.vtu --exude-share Infinity", "--exude-share"},
      {"mesh IN -o X.vtu --sliver-bound 91", "--sliver-bound"},
      {"mesh IN -o X.vtu --ball-normal-deg nan", "--ball-normal-deg"},
      {"mesh IN -o X.vtu --ball-normal-deg 181", "--ball-normal-deg"},
      {"mesh IN -o X.vtu --max-vertices -5", "--max-vertices"},
      {"mesh IN -o X.vtu --time-limit 0", "--time-limit"},
      {"mesh IN -o X.vtu --certify --max-refinements -1", "--max-refinements"},
      {"generate wedge --set angle_deg=nan -o X.psc.json", "angle_deg"},
      {"generate wedge --set angle_deg=-5 -o X.psc.json", "angle_deg"},
      {"generate wedge --set angle_deg=inf -o X.psc.json", "angle_deg"},
      {"fuzz --minutes nan", "--minutes"},
      {"fuzz --minutes -1", "--minutes"},
      {"fuzz --case-seconds -3 --minutes 0.01 --no-manifest", "--case-seconds"},
      {"fuzz --lambda-rel 0 --minutes 0.01 --no-manifest", "--lambda-rel"},
      {"bench -o OUT --rho 0.5", "--rho"},
      {"bench -o OUT --time-limit -1", "--time-limit"},
      {"bench -o OUT --lambda-rel 0.1,nan", "--lambda-rel"},
      {"bench -o OUT --lambda-rel -0.1", "--lambda-rel"},
      {"bench -o OUT --repeats 0", "--repeats"},
      {"report -o OUT --fuzz-minutes -2", "--fuzz-minutes"},
      {"report -o OUT --jobs 0", "--jobs"},
      {"peer tetgen IN -o X.mesh --time-limit -5", "--time-limit"},
      {"peer cgal IN -o X.mesh --lambda-rel nan", "--lambda-rel"},
      {"verify IN X.vtu --tolerance -1", "--tolerance"},
      {"verify IN X.vtu --min-dihedral 200", "--min-dihedral"},
      {"verify IN X.vtu --max-hausdorff -0.5", "--max-hausdorff"},
      {"import IN -o X.psc.json --angle 500", "--angle"},
      {"render X.vtu -o X.png --azimuth nan", "--azimuth"},
  };
  for (const Refusal& c : cases) {
    std::string args = c.args;
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"IN", in}, {"OUT", out}, {"X.", out + "."}})
      for (size_t at = args.find(from); at != std::string::npos; at = args.find(from, at + to.size()))
        args.replace(at, from.size(), to);
    const auto r = testing::run_command(std::string(DELPSC_BINARY) + " " + args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << ": the message names " << c.names << "\n" << r.err;
  }
}

}  // namespace
}  // namespace delpsc
