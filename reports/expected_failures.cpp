#include "reports/expected_failures.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "reports/run_files.h"

namespace delpsc {

ExpectedFailure expected_failure(const CorpusCase& c, const ParamSet& p, const std::string& input_path) {
  ExpectedFailure out;
  const std::string suffix = ".psc.json";
  if (!c.has_tag("regression") || input_path.size() < suffix.size() ||
      input_path.compare(input_path.size() - suffix.size(), suffix.size(), suffix) != 0)
    return out;
  const std::string case_json = input_path.substr(0, input_path.size() - suffix.size()) + ".case.json";
  const nlohmann::json k = read_json_file(case_json);
  if (k.is_null()) return out;
  double finest = p.lambda_rel;
  for (const ParamSet& q : c.params) finest = std::min(finest, q.lambda_rel);
  // Open: every recorded failure. Fixed: the recorded ones beside the fixed property.
  const bool open = k.value("status", "") == "open";
  std::vector<std::string> properties;
  if (open) properties.push_back(k.value("property", ""));
  for (const auto& f : k.value("failures", nlohmann::json::array()))
    if (open || f.value("property", "") != k.value("property", "")) properties.push_back(f.value("property", ""));
  for (const std::string& property : properties) {
    const bool about_topology = property == "certify" || property == "homeomorphic" || property == "tbp-implies-homeomorphic";
    if (about_topology && p.lambda_rel == finest)
      out.checks.insert(out.checks.end(), {"topology", "tbp"});
    if (property == "t1-t2") out.checks.insert(out.checks.end(), {"vertices", "manifold", "boundary"});
    if (property == "terminates") out.checks.push_back("mesh"), out.judged_here = false;
  }
  std::sort(out.checks.begin(), out.checks.end());
  out.checks.erase(std::unique(out.checks.begin(), out.checks.end()), out.checks.end());
  out.case_json = case_json;
  return out;
}

std::string expectation_verdict(const std::vector<std::pair<std::string, std::string>>& unmet,
                                const ExpectedFailure& expected, bool still_failing) {
  if (unmet.empty()) {
    if (expected.checks.empty()) return "pass";
    if (still_failing) return "xfail";
    return expected.judged_here ? "fail" : "pass";  // fail: an open case that passes must be marked fixed
  }
  const auto is_expected = [&](const std::string& check) {
    return std::find(expected.checks.begin(), expected.checks.end(), check) != expected.checks.end();
  };
  bool undecided = false;
  for (const auto& [check, found] : unmet) {
    if (found == "undecided") undecided = true;
    else if (!is_expected(check)) return "fail";
  }
  return undecided ? "undecided" : "xfail";
}

}  // namespace delpsc
