// The independent checks on a mesher test's output: a move that keeps the
// certificate must leave each named check passing (tests linking
// delpsc_verify only).
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "verify/verify.h"

namespace delpsc::testing {

inline void expect_checks_pass(const Psc& psc, const StratifiedMesh& mesh, const std::vector<std::string>& checks) {
  VerifyOptions o;
  o.checks = checks;
  const VerifyReport r = verify_mesh(psc, mesh, o);
  for (const auto& c : r.checks)
    EXPECT_EQ(c.status, CheckStatus::Pass) << c.name << ": " << (c.findings.empty() ? "" : c.findings[0].message);
}

}  // namespace delpsc::testing
