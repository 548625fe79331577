#include "reports/report.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include <CGAL/version.h>

#include "harness/child_process.h"
#include "psc/atomic_file.h"
#include "psc/version.h"
#include "psc/errors.h"
#include "reports/run_files.h"
#include "reports/case_runner.h"
#include "reports/history.h"
#include "reports/shard_costs.h"
#include "reports/html_report.h"
#include "reports/manifest.h"

namespace delpsc {
namespace {

using nlohmann::json;

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string dirname_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string basename_of(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The newest other report beside out_dir (folders sort by their date names).
json previous_results(const std::string& out_dir) {
  std::string clean = out_dir;
  while (clean.size() > 1 && clean.back() == '/') clean.pop_back();
  const std::string parent = dirname_of(clean), self = basename_of(clean);
  DIR* d = ::opendir(parent.c_str());
  if (!d) return nullptr;
  std::vector<std::string> names;
  while (dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != ".." && n != self && n < self) names.push_back(n);
  }
  ::closedir(d);
  std::sort(names.rbegin(), names.rend());
  for (const std::string& n : names)
    if (json j = read_json_file(parent + "/" + n + "/results.json"); !j.is_null()) return j;
  return nullptr;
}

json versions() {
  auto package = [](const std::string& name) -> std::string {
    const ChildResult r = run_child({"dpkg-query", "-W", "-f=${Version}", name});
    return r.outcome == ChildResult::Outcome::Exited && r.exit_code == 0 ? r.out : "?";
  };
  return {{"delpsc", delpsc_version()}, {"cgal", CGAL_VERSION_STR}, {"tetgen", package("tetgen")}, {"gmsh", package("gmsh")}};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A whole night (not a shard's slice) also joins the history beside it.
void write_results(const json& results, const std::string& dir, const json& comparison, bool whole) {
  write_text_atomically(dir + "/results.json", results.dump(1) + "\n");
  write_html_report(results, comparison, dir);
  if (whole) {
    const NightPlace place = night_place(dir);
    update_history(place.parent, place.night, results);
  }
}

}  // namespace

json verdict_summary(const json& cases) {
  json s = json::object();
  for (const json& c : cases) {
    const std::string v = c.value("verdict", "?");
    s[v] = s.value(v, 0) + 1;
  }
  return s;
}

json run_report(const ReportOptions& options) {
  if (options.out_dir.empty()) throw InputError("report-output", "-o", "the report needs an output folder (-o DIR)");
  if (options.jobs < 1) throw InputError("report-jobs", "--jobs", "--jobs must be at least 1");
  const Manifest manifest = read_manifest(options.manifest);
  std::vector<CorpusCase> cases =
      options.shard_costs.empty()
          ? select_cases(manifest, options.tags, options.shard)
          : balanced_slice(select_cases(manifest, options.tags), options.shard, read_run_costs(options.shard_costs));
  if (!options.cases.empty()) {
    std::vector<CorpusCase> named;
    for (const std::string& name : options.cases) {
      bool found = false;
      for (const CorpusCase& c : cases)
        if (c.name == name) named.push_back(c), found = true;
      if (!found) throw InputError("report-case", name, "no case '" + name + "' in " + options.manifest + " (after tags and shard)");
    }
    cases = named;
  }
  make_dirs(options.out_dir + "/cases");
  const auto start = std::chrono::steady_clock::now();

  RunContext ctx;
  ctx.delpsc_binary = options.delpsc_binary.empty() ? self_executable() : options.delpsc_binary;
  ctx.report_dir = options.out_dir;
  ctx.cad_dir = options.cad_dir;
  ctx.manifest_dir = dirname_of(options.manifest);
  ctx.render = options.render;

  // Every (case, parameter set) is one run; workers take them in order and
  // results land in their slot, so the output order never depends on timing.
  std::vector<std::pair<const CorpusCase*, const ParamSet*>> runs;
  for (const CorpusCase& c : cases)
    for (const ParamSet& p : c.params) runs.push_back({&c, &p});
  std::vector<json> records(runs.size());
  std::atomic<size_t> next{0};
  std::mutex print;
  auto worker = [&] {
    for (size_t i; (i = next++) < runs.size();) {
      records[i] = run_case(*runs[i].first, *runs[i].second, ctx);
      std::lock_guard<std::mutex> lock(print);
      std::cerr << "report: [" << i + 1 << "/" << runs.size() << "] " << records[i].value("id", "?") << ": "
                << records[i].value("verdict", "?") << "\n";
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(options.jobs, std::max<size_t>(1, runs.size())); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();

  json results = {{"format", "delpsc-report"},
                  {"version", 1},
                  {"created", now_text()},
                  {"versions", versions()},
                  {"selection",
                   {{"manifest", options.manifest},
                    {"tags", options.tags},
                    {"cases", options.cases},
                    {"shard", std::to_string(options.shard[0]) + "/" + std::to_string(options.shard[1])},
                    {"shard_costs", options.shard_costs}}},
                  {"cases", records}};
  if (options.fuzz_minutes > 0) {
    // The campaign prints its figures (cases, cases per minute, failures by
    // property, counterexample paths); the report keeps them as printed. The
    // report never edits the corpus: `delpsc fuzz --keep` takes one in.
    const std::string fuzz_dir = options.out_dir + "/fuzz";
    ChildLimits limits;
    limits.seconds = options.fuzz_minutes * 60 + 300;
    const ChildResult r = run_child({ctx.delpsc_binary, "fuzz", "--minutes", number_text(options.fuzz_minutes),
                                     "--out", fuzz_dir, "--no-manifest"},
                                    limits);
    results["fuzz"] = {{"outcome", r.describe()}, {"minutes", options.fuzz_minutes}, {"summary", r.out},
                       {"counterexamples_dir", fuzz_dir}};
    if (r.outcome != ChildResult::Outcome::Exited || r.exit_code > 1) results["fuzz"]["stderr"] = r.err.substr(0, 1000);
  }
  results["summary"] = verdict_summary(results["cases"]);
  results["wall_seconds"] = seconds_since(start);
  const bool whole = options.shard[0] == 1 && options.shard[1] == 1;
  // A shard's neighbours are other slices, not an earlier night: no comparison.
  const json previous = whole ? previous_results(options.out_dir) : json(nullptr);
  write_results(results, options.out_dir, compare_results(results, previous), whole);
  return results;
}

json merge_reports(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  make_dirs(out_dir + "/cases");
  json merged = {{"format", "delpsc-report"}, {"version", 1}, {"created", now_text()}, {"cases", json::array()}};
  json shards = json::array();
  double wall = 0;
  for (const std::string& dir : shard_dirs) {
    const json part = read_json_file(dir + "/results.json");
    if (part.is_null()) throw InputError("report-merge", dir, dir + " holds no readable results.json");
    if (!merged.contains("versions")) merged["versions"] = part.value("versions", json::object());
    shards.push_back(part.value("selection", json::object()));
    wall = std::max(wall, part.value("wall_seconds", 0.0));
    for (const json& c : part["cases"]) {
      merged["cases"].push_back(c);
      // Pictures live in cases/<id>/: copy them beside the merged pages.
      const std::string id = c.value("id", "");
      if (c.contains("pictures") && dir != out_dir) {
        make_dirs(out_dir + "/cases/" + id);
        for (const json& p : c["pictures"]) {
          std::ifstream src(dir + "/cases/" + id + "/" + p.get<std::string>(), std::ios::binary);
          std::ofstream dst(out_dir + "/cases/" + id + "/" + p.get<std::string>(), std::ios::binary);
          dst << src.rdbuf();
        }
      }
    }
  }
  // Sort by id so that the merged report does not depend on the shard order.
  std::vector<json> all = merged["cases"].get<std::vector<json>>();
  std::sort(all.begin(), all.end(), [](const json& a, const json& b) { return a.value("id", "") < b.value("id", ""); });
  merged["cases"] = all;
  merged["selection"] = {{"merged_from", shards}};
  merged["summary"] = verdict_summary(merged["cases"]);
  // The shards ran side by side: the night took as long as the slowest.
  if (wall > 0) merged["wall_seconds"] = wall;
  write_results(merged, out_dir, compare_results(merged, previous_results(out_dir)), true);
  return merged;
}

}  // namespace delpsc
