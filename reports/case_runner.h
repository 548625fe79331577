// Runs one corpus case with one parameter set: materialises its input, then
// meshes, verifies and draws it, each step in a child process under the
// case's time and memory limits, so that a crash or a hang is an outcome.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reports/manifest.h"

namespace delpsc {

struct RunContext {
  std::string delpsc_binary;  // this executable, for the child processes
  std::string report_dir;     // the report being written (cases/ below it)
  std::string cad_dir;        // the extracted libcgal-demo models (data/cgal)
  std::string manifest_dir;   // File sources are relative to it
  bool render = true;         // pictures (xvfb-run when there is no display)
};

// Writes or finds the case's input file (generated ones go into `dir`);
// returns its path, or "" with `error` saying why not.
std::string materialise_input(const CorpusCase& c, const std::string& dir, const RunContext& ctx, std::string& error);

// "fandisk/coarse" -> "fandisk-coarse": a file-name-safe case id.
std::string case_id(const CorpusCase& c, const ParamSet& p);

// The case's record for results.json: identity (source, parameters),
// outcome of each step (ok, budget_exhausted, bad_input, failed, crash,
// timeout), the checks' statuses and figures, expectations met or not,
// pictures, and an overall verdict ("pass", "fail", "undecided" (a check
// could not decide; never a pass), "xfail" (an open regression case failing
// as recorded, expected_failures.h), "crash", "timeout", "error"). Never
// throws for what a case does.
nlohmann::json run_case(const CorpusCase& c, const ParamSet& p, const RunContext& ctx);

}  // namespace delpsc
