// The nightly correctness report: every selected corpus case meshed,
// verified and drawn (each step a child process), written as results.json
// and an HTML page, compared with the previous report beside it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace delpsc {

struct ReportOptions {
  std::string manifest = "corpus/manifest.json";
  std::string out_dir;                  // e.g. reports/2026-12-12
  std::vector<std::string> tags;        // empty = every case
  std::vector<std::string> cases;       // by name; empty = every case (after tags)
  std::array<int, 2> shard{1, 1};       // this slice of n
  std::string shard_costs;              // history.json or results.json: slices balanced by its times
  double fuzz_minutes = 0;              // > 0: a `delpsc fuzz` campaign joins the report
  bool render = true;
  int jobs = 2;                         // cases run at once
  std::string cad_dir = "data/cgal";
  std::string delpsc_binary;            // "" = this executable
};

// Runs the report; returns the results object (also in out_dir/results.json).
// Throws InputError for a bad manifest or options.
nlohmann::json run_report(const ReportOptions& options);

// Joins the results.json of several shard folders into out_dir (results.json
// and index.html; case pages and pictures are copied). Throws InputError
// when a folder has no results.json.
nlohmann::json merge_reports(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

// The counts of verdicts: {"pass": n, "fail": n, ...}.
nlohmann::json verdict_summary(const nlohmann::json& cases);

}  // namespace delpsc
