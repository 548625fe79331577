#include <fstream>

#include <gtest/gtest.h>

#include "psc/errors.h"
#include "reports/manifest.h"
#include "support/temp_dir.h"

namespace delpsc {
namespace {

using testing::write_temp;

TEST(Manifest, ReadsSourcesParamsAndDefaults) {
  const std::string path = write_temp("m1.json", R"({"format":"delpsc-corpus","version":1,
    "defaults":{"rho":1.8,"time_limit_s":50},
    "cases":[
      {"name":"a","source":{"cad":"fandisk.off"},"tags":["smoke","cad"],
       "params":[{"name":"coarse","lambda_rel":0.05,"must_pass":["manifold"]},{"name":"fine","lambda_rel":0.02,"rho":2.5}]},
      {"name":"b","source":{"generator":"wedge","seed":7,"set":{"angle_deg":3}},"params":[{"name":"p"}]}]})");
  const Manifest m = read_manifest(path);
  ASSERT_EQ(m.cases.size(), 2u);
  EXPECT_EQ(m.cases[0].source.describe(), "cad:fandisk.off");
  EXPECT_EQ(m.cases[1].source.describe(), "generator:wedge seed=7 angle_deg=3");
  EXPECT_DOUBLE_EQ(m.cases[0].params[0].rho, 1.8);  // from defaults
  EXPECT_DOUBLE_EQ(m.cases[0].params[1].rho, 2.5);  // overridden
  EXPECT_DOUBLE_EQ(m.cases[0].params[0].time_limit_s, 50);
  EXPECT_EQ(m.cases[0].params[0].must_pass, std::vector<std::string>{"manifold"});
  EXPECT_TRUE(m.cases[0].has_tag("cad"));
}

TEST(Manifest, RejectsBrokenManifestsNamingTheCase) {
  const char* bad[] = {
      R"({"format":"other","cases":[]})",
      R"({"format":"delpsc-corpus","cases":[{"name":"x","source":{"cad":"a.off"},"params":[{"name":"p"}]},
                                             {"name":"x","source":{"cad":"b.off"},"params":[{"name":"p"}]}]})",
      R"({"format":"delpsc-corpus","cases":[{"name":"y","source":{"web":"u"},"params":[{"name":"p"}]}]})",
      R"({"format":"delpsc-corpus","cases":[{"name":"z","source":{"cad":"a.off"},"params":[]}]})",
      R"({"format":"delpsc-corpus","cases":[{"name":"w","source":{"cad":"a.off"},"params":[{"name":"p","rho":"big"}]}]})",
      "not json",
  };
  for (const char* text : bad) EXPECT_THROW(read_manifest(write_temp("bad.json", text)), InputError) << text;
  try {
    read_manifest(write_temp("dup.json", bad[1]));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("case x: the name is used twice"), std::string::npos) << e.what();
  }
}

TEST(Manifest, TagsAndShardsSelectStableSlices) {
  Manifest m;
  for (int i = 0; i < 7; ++i) {
    CorpusCase c;
    c.name = "c" + std::to_string(i);
    c.tags = {i % 2 ? "odd" : "even"};
    c.params.push_back({});
    m.cases.push_back(c);
  }
  EXPECT_EQ(select_cases(m, {"odd"}).size(), 3u);
  EXPECT_EQ(select_cases(m, {}).size(), 7u);
  size_t total = 0;
  for (int i = 1; i <= 3; ++i) total += select_cases(m, {}, {i, 3}).size();
  EXPECT_EQ(total, 7u);  // the slices cover every case once
  EXPECT_EQ(select_cases(m, {}, {2, 3})[0].name, "c1");
  EXPECT_EQ(parse_shard("2/4"), (std::array<int, 2>{2, 4}));
  for (const char* bad : {"0/4", "5/4", "x", "1/0", "1/2/3"}) EXPECT_THROW(parse_shard(bad), InputError) << bad;
}

}  // namespace
}  // namespace delpsc
