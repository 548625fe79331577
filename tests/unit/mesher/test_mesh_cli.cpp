// `delpsc mesh` end to end: exit codes, byte-identical reruns, the report.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "fixtures.h"
#include "psc/psc_json.h"

namespace {

std::string temp(const std::string& name) {
  return "/tmp/delpsc-mesh-cli-" + std::to_string(getpid()) + "-" + name;
}

int run(const std::string& args) {
  const int status = std::system((std::string(DELPSC_BINARY) + " mesh " + args + " 2>/dev/null >/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(MeshCommand, MeshesACubeTwiceIdentically) {
  const std::string in = temp("cube.psc.json");
  delpsc::write_psc_json(delpsc::testing::unit_cube(), in);
  for (const char* ext : {".vtu", ".mesh"}) {
    const std::string a = temp(std::string("a") + ext), b = temp(std::string("b") + ext);
    const std::string rep = temp("report.json");
    ASSERT_EQ(run(in + " -o " + a + " --lambda-rel 0.1 --report " + rep + " --quiet"), 0);
    ASSERT_EQ(run(in + " -o " + b + " --lambda-rel 0.1 --quiet"), 0);
    EXPECT_FALSE(slurp(a).empty());
    EXPECT_EQ(slurp(a), slurp(b)) << ext;
    const auto j = nlohmann::json::parse(slurp(rep));
    EXPECT_EQ(j["status"], "ok");
    EXPECT_GT(j["counts"]["tetrahedra"].get<long>(), 0);
    EXPECT_EQ(j["counts"]["corners"].get<long>(), 8);
    // The total is the sum of its phases, building the AABB trees included.
    const auto& sec = j["seconds"];
    ASSERT_TRUE(sec.contains("setup"));
    EXPECT_GT(sec["setup"].get<double>(), 0);
    double sum = 0;
    for (const char* phase : {"setup", "protection", "surface", "volume", "surface_slivers", "relocate", "steiner", "exude", "output"})
      sum += sec[phase].get<double>();
    EXPECT_NEAR(sec["total"].get<double>(), sum, 1e-9);
    // The peak before meshing, for the bench's memory without the start-up.
    ASSERT_TRUE(j.contains("peak_rss_start_kb"));
    EXPECT_GT(j["peak_rss_start_kb"].get<double>(), 0);
    EXPECT_GE(j["peak_memory_mib"].get<double>() * 1024, j["peak_rss_start_kb"].get<double>());
    std::remove(a.c_str());
    std::remove(b.c_str());
    std::remove(rep.c_str());
  }
  std::remove(in.c_str());
}

TEST(MeshCommand, BudgetIsExitOneWithTheMeshWritten) {
  const std::string in = temp("cube2.psc.json"), out = temp("budget.vtu");
  delpsc::write_psc_json(delpsc::testing::unit_cube(), in);
  EXPECT_EQ(run(in + " -o " + out + " --lambda-rel 0.01 --max-vertices 300 --quiet"), 1);
  EXPECT_FALSE(slurp(out).empty());
  std::remove(in.c_str());
  std::remove(out.c_str());
}

TEST(MeshCommand, BadInputIsExitTwo) {
  EXPECT_EQ(run(temp("missing.psc.json") + " -o " + temp("x.vtu")), 2);
  const std::string in = temp("cube3.psc.json");
  delpsc::write_psc_json(delpsc::testing::unit_cube(), in);
  EXPECT_EQ(run(in + " -o " + temp("x.txt")), 2);
  EXPECT_EQ(run(in + " -o " + temp("x.vtu") + " --rho 0.5"), 2);
  std::remove(in.c_str());
}
