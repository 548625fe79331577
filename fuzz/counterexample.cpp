#include "fuzz/counterexample.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "psc/psc_json.h"

namespace delpsc {
namespace {

using json = nlohmann::ordered_json;

std::string stem_of(const GeneratorCase& c, const std::string& property) {
  std::uint64_t hash = 1469598103934665603ULL;  // FNV-1a of the reproduce command
  for (unsigned char ch : generator_command(c)) hash = (hash ^ ch) * 1099511628211ULL;
  char tag[8];
  std::snprintf(tag, sizeof tag, "%06llx", static_cast<unsigned long long>(hash & 0xFFFFFF));
  return "fuzz-" + property + "-" + c.family + "-s" + std::to_string(c.seed) + "-" + tag;
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("file-readable", path, "cannot open " + path);
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError("json-syntax", path, path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

void write_json(const std::string& path, const json& j) { write_text_atomically(path, j.dump(1) + "\n"); }

}  // namespace

std::string write_counterexample(const FuzzOutcome& outcome, const std::string& property,
                                 const FuzzOptions& options, const std::string& dir, const std::string& rc_params,
                                 const std::string& stem_name) {
  std::filesystem::create_directories(dir);
  const GeneratorCase& c = outcome.input;
  const std::string stem = dir + "/" + (stem_name.empty() ? stem_of(c, property) : stem_name);
  Psc psc = generate_case(c);
  psc.name = "fuzz-" + property + "-" + c.family + "-s" + std::to_string(c.seed);
  write_file_atomically(stem + ".psc.json", [&](const std::string& tmp) { write_psc_json(psc, tmp); });
  json j;
  j["format"] = "delpsc-counterexample";
  j["property"] = property;
  j["status"] = "open";
  j["family"] = c.family;
  j["seed"] = c.seed;
  j["params"] = c.params;
  j["reproduce"] = generator_command(c);
  j["input"] = std::filesystem::path(stem).filename().string() + ".psc.json";
  j["options"] = {{"lambda_rel", options.lambda_rel},
                  {"halvings", options.halvings},
                  {"max_vertices", options.max_vertices},
                  {"time_limit_s", options.time_limit_s},
                  {"check_determinism", options.check_determinism},
                  {"certify_halvings", options.certify_halvings}};
  if (!rc_params.empty()) j["rc_params"] = rc_params;
  json failures = json::array();
  for (const auto& f : outcome.failures) failures.push_back({{"property", f.property}, {"message", f.message}});
  j["failures"] = failures;
  write_json(stem + ".case.json", j);
  return stem + ".case.json";
}

Counterexample read_counterexample(const std::string& path) {
  const json j = read_json(path);
  Counterexample k;
  try {
    if (j.value("format", "") != "delpsc-counterexample")
      throw InputError("counterexample", path, path + ": \"format\" must be \"delpsc-counterexample\"");
    k.property = j.at("property").get<std::string>();
    k.status = j.value("status", "open");
    if (k.status != "open" && k.status != "fixed")
      throw InputError("counterexample", path, path + ": \"status\" must be \"open\" or \"fixed\", got " + k.status);
    k.input.family = j.at("family").get<std::string>();
    k.input.seed = j.at("seed").get<std::uint64_t>();
    k.input.params = j.at("params").get<ParamValues>();
    const json& o = j.at("options");
    k.options.lambda_rel = o.at("lambda_rel").get<double>();
    k.options.halvings = o.at("halvings").get<int>();
    k.options.max_vertices = o.at("max_vertices").get<long>();
    k.options.time_limit_s = o.at("time_limit_s").get<double>();
    k.options.check_determinism = o.at("check_determinism").get<bool>();
    k.options.certify_halvings = o.value("certify_halvings", k.options.certify_halvings);
    k.rc_params = j.value("rc_params", "");
    for (const json& f : j.value("failures", json::array())) {
      if (f.value("property", "") == k.property) k.message = f.value("message", "");
      k.failing.push_back(f.value("property", ""));
    }
    k.failing.push_back(k.property);
    std::sort(k.failing.begin(), k.failing.end());
    k.failing.erase(std::unique(k.failing.begin(), k.failing.end()), k.failing.end());
    k.psc_path = (std::filesystem::path(path).parent_path() / j.at("input").get<std::string>()).string();
  } catch (const json::exception& e) {
    throw InputError("counterexample", path, path + ": malformed counterexample (" + std::string(e.what()) + ")");
  }
  return k;
}

void set_rc_params(const std::string& path, const std::string& rc_params) {
  json j = read_json(path);
  j["rc_params"] = rc_params;
  write_json(path, j);
}

bool add_to_manifest(const std::string& case_json_path, const std::string& manifest_path) {
  const Counterexample k = read_counterexample(case_json_path);
  json manifest = read_json(manifest_path);
  const std::string name = std::filesystem::path(case_json_path).filename().string();
  const std::string stem = name.substr(0, name.size() - std::string(".case.json").size());
  for (const json& c : manifest.at("cases"))
    if (c.value("name", "") == stem) return false;
  const auto manifest_dir = std::filesystem::absolute(manifest_path).parent_path();
  const std::string input =
      std::filesystem::relative(std::filesystem::absolute(k.psc_path), manifest_dir).generic_string();
  const bool about_topology = k.property == "certify" || k.property == "tbp-implies-homeomorphic";
  // A certify case is judged down to the last lambda its property may reach.
  const int last = std::max(0, k.options.halvings) + (k.property == "certify" ? k.options.certify_halvings : 0);
  json params = json::array();
  for (int h = 0; h <= last; ++h) {
    json checks = {"vertices", "manifold", "boundary"};
    if (about_topology && h == last) checks.insert(checks.end(), {"topology", "tbp"});
    params.push_back({{"name", "lambda" + std::to_string(h)},
                      {"lambda_rel", k.options.lambda_rel / (1 << h)},
                      {"time_limit_s", 2 * k.options.time_limit_s + 60},  // meshing and judging
                      {"must_pass", checks}});
  }
  std::string message = k.message;
  while (!message.empty() && (message.back() == ' ' || message.back() == ';')) message.pop_back();
  std::string note = "fuzz counterexample of " + k.property + " (" + k.status + "): " + message +
                     ". Reproduce: `" + generator_command(k.input) + "`; judge: `delpsc fuzz --replay " +
                     std::filesystem::relative(std::filesystem::absolute(case_json_path), manifest_dir.parent_path())
                         .generic_string() + "`";
  if (!k.rc_params.empty()) note += "; RapidCheck: RC_PARAMS=\"" + k.rc_params + "\"";
  manifest["cases"].push_back({{"name", stem},
                               {"source", {{"file", input}}},
                               {"tags", {"regression", "fuzz", "nightly"}},
                               {"params", params},
                               {"note", note}});
  write_json(manifest_path, manifest);
  return true;
}

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

constexpr const char* kRetiredHomeomorphic = "homeomorphic";

std::vector<std::string> minus(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

ReplayResult judge_replay(const Counterexample& k, const FuzzOutcome& outcome, const std::string& path) {
  ReplayResult r;
  r.property_holds = !outcome.fails(k.property) && !outcome.undecided_on(k.property);
  const std::vector<std::string> failing = outcome.failing_properties();
  // Open: the recorded set. Fixed: the recorded set without the property that was fixed
  // (other recorded failures are known ones, kept in "failures").
  std::vector<std::string> expected = k.failing;
  if (k.status == "fixed") expected.erase(std::remove(expected.begin(), expected.end(), k.property), expected.end());
  // "homeomorphic" (topology and tbp at the finest lambda) is no longer a
  // property: certify replaced it. A record of it is history, not an expectation.
  expected.erase(std::remove(expected.begin(), expected.end(), std::string(kRetiredHomeomorphic)), expected.end());
  const auto added = minus(failing, expected), gone = minus(expected, failing);
  std::string found;  // the first message of the kept property, else of the first failure
  for (const auto& f : outcome.failures)
    if (f.property == k.property || found.empty()) found = f.property + ": " + f.message;
  std::string undecided;
  for (const auto& u : outcome.undecided) undecided += (undecided.empty() ? "" : "; ") + u.property + ": " + u.message;
  if (added.empty() && gone.empty() && undecided.empty()) {
    r.verdict = expected.empty() ? "pass" : "xfail";
    r.summary = expected.empty() ? k.property + " holds (fixed), and every other property"
                                 : "XFAIL (" + k.status + "): " + joined(failing) + " fail as recorded: " + found;
  } else if (added.empty() && !undecided.empty()) {
    r.verdict = "undecided";
    r.summary = "UNDECIDED: " + undecided;
  } else {
    r.verdict = "fail";
    if (k.status == "fixed")
      r.summary = "REGRESSION: " + joined(added) + " fail on " + k.psc_path + " (fixed; recorded as failing: " +
                  joined(expected) + "): " + found;
    else if (!added.empty())
      r.summary = "NEW FAILURE on an open case: " + joined(added) + " (recorded: " + joined(expected) + ")";
    else
      r.summary = joined(gone) + " now hold on " + k.psc_path +
                  (r.property_holds ? ": set \"status\": \"fixed\" in " + path : ": update \"failures\" in " + path) +
                  " (still failing: " + joined(failing) + ")";
    if (!undecided.empty()) r.summary += "; undecided: " + undecided;
  }
  r.as_expected = r.verdict == "pass" || r.verdict == "xfail";
  return r;
}

ReplayResult replay_counterexample(const std::string& path) {
  const Counterexample k = read_counterexample(path);
  // The kept file, not the generator: a later change of a family must not
  // silently change a regression case.
  // A loaded machine must not turn a kept case into a time-budget failure
  // (which would stop the lambda sequence before the property is judged):
  // ten times the campaign's time budget, except where the budget is the point.
  FuzzOptions options = k.options;
  if (k.property != "terminates") options.time_limit_s *= 10;
  const FuzzOutcome outcome = run_fuzz_input(read_psc_json(k.psc_path), k.input, options);
  return judge_replay(k, outcome, path);
}

}  // namespace delpsc
