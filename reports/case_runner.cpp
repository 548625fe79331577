#include "reports/case_runner.h"

#include "reports/expected_failures.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "generators/generators.h"
#include "harness/child_process.h"
#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "reports/expected_failures.h"
#include "reports/run_files.h"
#include "psc/mesh_io.h"
#include "psc/psc_json.h"

namespace delpsc {
namespace {

using nlohmann::json;

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string outcome_of(const ChildResult& r) {
  if (r.out_of_memory) return "out_of_memory";
  switch (r.outcome) {
    case ChildResult::Outcome::Crashed: return "crash";
    case ChildResult::Outcome::TimedOut: return "timeout";
    case ChildResult::Outcome::NotStarted: return "error";
    case ChildResult::Outcome::Exited: break;
  }
  switch (r.exit_code) {
    case 0: return "ok";
    case 1: return "failed";
    case 2:  // the writers' InputError (psc/atomic_file.h): a full disk, a read-only folder
      return r.err.find("cannot write ") != std::string::npos ? "write_failed" : "bad_input";
    case 4: return "undecided";  // a check could not decide: never a pass, never a crash
    default: return "error";
  }
}

// Every NAME.tmp.PID left in a case's folder once its step is over is a
// partial output (one child per folder): removed and named in the step's record.
json partial_outputs_removed(const std::string& dir) { return json(remove_partial_outputs(dir)); }

// The first line of a child's standard error (what a full disk says).
std::string first_line(const std::string& text) { return text.substr(0, std::min(text.find('\n'), size_t{300})); }

json step_record(const ChildResult& r, const std::vector<std::string>& argv) {
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  json j = {{"outcome", outcome_of(r)}, {"describe", r.describe()}, {"seconds", r.seconds},
            {"peak_rss_kb", r.peak_rss_kb}, {"command", command}};
  // The last lines a person needs to see why a step went wrong.
  if (r.outcome != ChildResult::Outcome::Exited || r.exit_code != 0) j["stderr"] = r.err.substr(0, 2000);
  return j;
}

std::string fill(std::string s, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values)
    for (size_t pos = 0; (pos = s.find(key, pos)) != std::string::npos; pos += value.size()) s.replace(pos, key.size(), value);
  return s;
}

}  // namespace

std::string materialise_input(const CorpusCase& c, const std::string& dir, const RunContext& ctx, std::string& error) {
  switch (c.source.kind) {
    case CaseSource::Kind::Cad: {
      const std::string path = ctx.cad_dir + "/" + c.source.path;
      if (!file_exists(path)) error = "CAD model " + path + " is missing (run scripts/setup.sh)";
      return error.empty() ? path : "";
    }
    case CaseSource::Kind::File: {
      const std::string path = c.source.path[0] == '/' ? c.source.path : ctx.manifest_dir + "/" + c.source.path;
      if (!file_exists(path)) error = "input file " + path + " is missing";
      return error.empty() ? path : "";
    }
    case CaseSource::Kind::Generator: {
      const std::string path = dir + "/input.psc.json";
      try {
        write_psc_json(generate_psc(c.source.family, c.source.seed, c.source.params), path);
      } catch (const std::exception& e) {
        error = std::string("generator failed: ") + e.what();
        return "";
      }
      return path;
    }
  }
  return "";
}

namespace {

// Pictures by a child `delpsc render`, under xvfb-run when no display is set.
json render_pictures(const std::string& mesh, const std::string& dir, const RunContext& ctx, bool has_tets) {
  json pictures = json::array();
  const bool display = std::getenv("DISPLAY") != nullptr;
  for (int cut = 0; cut <= (has_tets ? 1 : 0); ++cut) {
    const std::string name = cut ? "cut.png" : "surface.png";
    std::vector<std::string> argv;
    if (!display) argv = {"xvfb-run", "-a"};
    for (const std::string& a : {ctx.delpsc_binary, std::string("render"), mesh, std::string("-o"), dir + "/" + name,
                                 std::string("--size"), std::string("640")})
      argv.push_back(a);
    if (cut) argv.push_back("--cut");
    ChildLimits limits;
    limits.seconds = 120;
    const ChildResult r = run_child(argv, limits);
    remove_partial_outputs(dir);  // a picture half-written when the renderer died
    if (r.outcome == ChildResult::Outcome::Exited && r.exit_code == 0) pictures.push_back(name);
  }
  return pictures;
}

}  // namespace

std::string case_id(const CorpusCase& c, const ParamSet& p) {
  std::string id = c.name + "-" + p.name;
  for (char& ch : id)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.') ch = '_';
  return id;
}

json run_case(const CorpusCase& c, const ParamSet& p, const RunContext& ctx) {
  const std::string id = case_id(c, p);
  const std::string dir = ctx.report_dir + "/cases/" + id;
  make_dirs(dir);
  json rec = {{"id", id},
              {"case", c.name},
              {"params", {{"name", p.name}, {"lambda_rel", p.lambda_rel}, {"rho", p.rho}, {"surface_only", p.surface_only},
                          {"time_limit_s", p.time_limit_s}, {"memory_mb", p.memory_mb}}},
              {"source", c.source.describe()},
              {"tags", c.tags},
              {"must_pass", p.must_pass}};
  auto finish = [&](const std::string& verdict, const std::string& why) {
    rec["verdict"] = verdict;
    if (!why.empty()) rec["why"] = why;
    return rec;
  };

  std::string error;
  const std::string input = materialise_input(c, dir, ctx, error);
  if (input.empty()) return finish("error", error);
  rec["input"] = input;

  // Mesh.
  const std::string mesh = dir + "/mesh.vtu", mesh_report = dir + "/mesh.json";
  std::vector<std::string> argv;
  const std::map<std::string, std::string> values = {{"{input}", input},         {"{output}", mesh},
                                                     {"{report}", mesh_report},  {"{lambda_rel}", number_text(p.lambda_rel)},
                                                     {"{rho}", number_text(p.rho)},
                                                     {"{delpsc}", ctx.delpsc_binary}};
  if (!c.mesh_command.empty()) {
    for (const std::string& a : c.mesh_command) argv.push_back(fill(a, values));
  } else {
    argv = {ctx.delpsc_binary, "mesh", input, "-o", mesh, "--lambda-rel", number_text(p.lambda_rel), "--rho", number_text(p.rho),
            "--report", mesh_report, "--time-limit", number_text(p.time_limit_s), "--quiet"};
    if (p.surface_only) argv.push_back("--surface-only");
  }
  ChildLimits limits;
  // The mesher's own budget ends first; the grace catches a hang.
  limits.seconds = p.time_limit_s + std::min(30.0, std::max(3.0, 0.25 * p.time_limit_s));
  limits.memory_mb = p.memory_mb;
  // Outputs of an earlier run into the same folder must not pass for this one's.
  for (const std::string& stale : {mesh, mesh_report, dir + "/verify.json"}) std::remove(stale.c_str());
  const ChildResult meshed = run_child(argv, limits);
  rec["mesh"] = step_record(meshed, argv);
  if (json removed = partial_outputs_removed(dir); !removed.empty()) rec["mesh"]["partial_outputs_removed"] = removed;
  if (json r = read_json_file(mesh_report); !r.is_null()) {
    rec["mesh"]["report"] = r;
    if (r.contains("status") && r["status"] == "budget_exhausted") rec["mesh"]["outcome"] = "budget_exhausted";
  }
  const std::string mesh_outcome = rec["mesh"]["outcome"];
  if (mesh_outcome == "crash" || mesh_outcome == "timeout" || mesh_outcome == "out_of_memory")
    return finish(mesh_outcome, "the mesher " + meshed.describe() +
                                    (mesh_outcome == "out_of_memory" ? " (limit " + std::to_string(p.memory_mb) + " MB)" : ""));
  if (mesh_outcome == "write_failed")
    return finish("error", "the mesher could not write its output: " + first_line(meshed.err));
  if (!file_exists(mesh)) return finish("error", "the mesher wrote no mesh (" + meshed.describe() + ")");

  // Counts, read back from the file the mesher wrote.
  bool has_tets = false;
  try {
    const json s = mesh_summary(read_mesh(mesh));
    rec["counts"] = {{"points", s["points"]}, {"edges", s["edges"]}, {"triangles", s["triangles"]},
                     {"tetrahedra", s["tetrahedra"]}};
    has_tets = s["tetrahedra"].get<long>() > 0;
  } catch (const std::exception& e) {
    return finish("error", std::string("the mesh cannot be read back: ") + e.what());
  }

  // Verify.
  const std::string verify_json = dir + "/verify.json";
  const std::vector<std::string> vargv = {ctx.delpsc_binary, "verify", input, mesh, "--json", verify_json};
  const ChildResult verified = run_child(vargv, limits);
  rec["verify"] = step_record(verified, vargv);
  if (json removed = partial_outputs_removed(dir); !removed.empty()) rec["verify"]["partial_outputs_removed"] = removed;
  json checks = json::object();
  if (json v = read_json_file(verify_json); !v.is_null() && v.contains("checks")) {
    for (const json& check : v["checks"]) {
      json summary = {{"status", check.value("status", "?")}, {"total_findings", check.value("total_findings", 0)}};
      if (check.contains("figures")) summary["figures"] = check["figures"];
      if (check.contains("findings")) {
        json first = json::array();
        for (size_t i = 0; i < check["findings"].size() && i < 20; ++i) first.push_back(check["findings"][i]);
        summary["findings"] = first;
      }
      // Histograms (quality) and Betti numbers expected and found per element
      // (topology) are what a reader of the report looks for.
      const std::string name = check.value("name", "");
      if (check.contains("details") && (name == "quality" || name == "topology")) summary["details"] = check["details"];
      checks[check.value("name", "?")] = summary;
    }
    if (v.contains("notes")) rec["verify"]["notes"] = v["notes"];
  }
  rec["checks"] = checks;

  // Expectations.
  json expectations = json::array();
  std::vector<std::pair<std::string, std::string>> unmet;  // (check, found)
  if (mesh_outcome != "ok") {
    expectations.push_back({{"what", "the mesher finishes with status ok"}, {"met", false}, {"found", mesh_outcome}});
    unmet.push_back({"mesh", mesh_outcome});
  }
  for (const std::string& check : p.must_pass) {
    const std::string status = checks.contains(check) ? checks[check]["status"].get<std::string>() : "not run";
    const bool met = status == "pass";
    if (!met) unmet.push_back({check, status});
    expectations.push_back({{"what", check + " passes"}, {"met", met}, {"found", status}});
  }
  for (const auto& [key, range] : p.counts) {
    const double n = rec["counts"].value(key, -1.0);
    const bool met = n >= range[0] && n <= range[1];
    if (!met) unmet.push_back({"counts", "out of range"});
    expectations.push_back({{"what", key + " in [" + number_text(range[0]) + ", " + number_text(range[1]) + "]"}, {"met", met},
                            {"found", n}});
  }
  rec["expectations"] = expectations;
  const ExpectedFailure expected = expected_failure(c, p, input);
  if (!expected.checks.empty()) rec["expected_to_fail"] = {{"checks", expected.checks}, {"case_json", expected.case_json}};
  if (ctx.render) {
    const auto start = std::chrono::steady_clock::now();
    rec["pictures"] = render_pictures(mesh, dir, ctx, has_tets);
    rec["render"] = {{"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
  }

  const std::string verify_outcome = rec["verify"]["outcome"];
  if (verify_outcome == "crash" || verify_outcome == "timeout" || verify_outcome == "out_of_memory")
    return finish(verify_outcome, "the checker " + verified.describe());
  if (verify_outcome != "ok" && verify_outcome != "failed" && verify_outcome != "undecided")
    return finish("error", "the checker " + verified.describe() + ": " + verified.err.substr(0, 300));
  bool still_failing = false;  // an expected check failing outside must_pass
  for (const std::string& check : expected.checks)
    still_failing = still_failing || (check == "mesh" ? mesh_outcome != "ok"
                                                      : checks.contains(check) && checks[check]["status"] == "fail");
  const std::string verdict = expectation_verdict(unmet, expected, still_failing);
  if (verdict == "fail" && unmet.empty())
    return finish(verdict, "an open regression case passes: set \"status\": \"fixed\" in " + expected.case_json);
  if (verdict == "xfail") return finish(verdict, "expected failure (recorded in " + expected.case_json + ")");
  if (!expected.checks.empty())
    return finish(verdict, "its recorded failure of terminates is judged by `delpsc fuzz --replay " + expected.case_json + "`");
  return finish(verdict, "");
}

}  // namespace delpsc
