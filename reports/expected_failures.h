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
};

// For the run of case c with parameters p whose input is input_path.
// homeomorphic and tbp-implies-homeomorphic are judged at the finest lambda
// (topology, tbp), t1-t2 and terminates at every one.
ExpectedFailure expected_failure(const CorpusCase& c, const ParamSet& p, const std::string& input_path);

// The verdict from the expectations (each {what, met, found, check}): "pass"
// when all are met, "xfail" when every unmet one is expected, "undecided" when
// every other unmet one was found undecided, else "fail".
std::string expectation_verdict(const std::vector<std::pair<std::string, std::string>>& unmet_check_and_found,
                                const ExpectedFailure& expected);

}  // namespace delpsc
