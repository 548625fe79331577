// Expected failures of the report (verdict "xfail"): a kept fuzz
// counterexample (its .case.json beside its .psc.json) is expected to fail
// the checks its recorded properties rest on, and only those: every recorded
// property while "status" is "open", the ones recorded beside the fixed
// property once it is "fixed".
#pragma once

#include <string>
#include <vector>

#include "reports/manifest.h"

namespace delpsc {

struct ExpectedFailure {
  // What may fail in this run: check names, or "mesh" for the mesher's budget.
  // Empty when nothing is expected to fail.
  std::vector<std::string> checks;
  std::string case_json;  // the .case.json that says so
  // Whether the report can tell that the case no longer fails: not for
  // terminates, which the case's own budgets judge (`delpsc fuzz --replay`),
  // while the report meshes with the manifest's.
  bool judged_here = true;
};

// For the run of case c with parameters p whose input is input_path.
// homeomorphic and tbp-implies-homeomorphic are judged at the finest lambda
// (topology, tbp), t1-t2 and terminates at every one.
ExpectedFailure expected_failure(const CorpusCase& c, const ParamSet& p, const std::string& input_path);

// The verdict from the unmet expectations ({check, found}): "xfail" when every
// unmet one is expected, "undecided" when every other unmet one was found
// undecided, "fail" when another is unmet. When all are met: "pass" with
// nothing expected; "xfail" when an expected check outside them still fails
// (`still_failing`); else the open case passes: "fail" (mark it fixed) where
// the report judges it, "pass" where it cannot.
std::string expectation_verdict(const std::vector<std::pair<std::string, std::string>>& unmet_check_and_found,
                                const ExpectedFailure& expected, bool still_failing = false);

}  // namespace delpsc
