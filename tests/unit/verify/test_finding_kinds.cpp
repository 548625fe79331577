// Every finding kind of the registry (verify/finding_kinds.h) is provoked by a
// mutation or a fixture: Registry.EveryKindHasAProvoker fails when a kind has
// none, and Provoked/Kind.IsEmitted/<kind> runs each provoker and fails when
// its report does not contain the kind. Most mutations start from real DelPSC
// meshes of the generated fixtures (box, multi-volume-3).
#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "delpsc_cases.h"
#include "fixtures.h"
#include "provokers.h"
#include "verify/finding_kinds.h"

namespace delpsc {
namespace {

using testing::describe;

std::vector<std::string> registry_ids() {
  std::vector<std::string> ids;
  for (const auto& k : finding_kinds()) ids.push_back(k.id);
  return ids;
}

TEST(Registry, EveryKindHasAProvoker) {
  const auto& p = testing::provokers();
  for (const auto& k : finding_kinds()) EXPECT_EQ(p.count(k.id), 1u) << "no test provokes " << k.id;
  for (const auto& [id, run] : p) EXPECT_NE(find_finding_kind(id), nullptr) << id << " is provoked but not registered";
}

TEST(Registry, IdsAreUniqueAndNameTheirCheck) {
  std::map<std::string, int> seen;
  for (const auto& k : finding_kinds()) {
    EXPECT_EQ(++seen[k.id], 1) << k.id;
    const auto& names = all_check_names();
    EXPECT_NE(std::find(names.begin(), names.end(), std::string(k.check)), names.end()) << k.id;
  }
}

class Kind : public ::testing::TestWithParam<std::string> {};

TEST_P(Kind, IsEmitted) {
  const std::string id = GetParam();
  const auto& p = testing::provokers();
  const auto it = p.find(id);
  ASSERT_NE(it, p.end()) << "no provoker for " << id;
  const VerifyReport r = it->second();
  const FindingKind* kind = find_finding_kind(id);
  ASSERT_NE(kind, nullptr);
  const CheckResult* c = r.find(kind->check);
  ASSERT_NE(c, nullptr) << "the provoker of " << id << " did not run " << kind->check;
  EXPECT_EQ(c->status, CheckStatus::Fail) << describe(*c);
  EXPECT_GT(c->count(id), 0) << id << " not emitted:\n" << describe(*c);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& ch : s)
    if (ch == '-') ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Provoked, Kind, ::testing::ValuesIn(registry_ids()), test_name);

TEST(Registry, UnregisteredKindIsAnInternalError) {
  // Any check that emits a finding goes through add_finding; an unknown kind there is a bug.
  EXPECT_EQ(find_finding_kind("no-such-kind"), nullptr);
  EXPECT_NE(find_finding_kind("inverted-tet"), nullptr);
}

}  // namespace
}  // namespace delpsc
