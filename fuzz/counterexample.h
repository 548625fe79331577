// A kept counterexample: the shrunk input (STEM.psc.json) and what is needed to
// judge it again (STEM.case.json: the generator identity, the fuzz options,
// the property that failed, its status and RapidCheck's RC_PARAMS string).
// corpus/regression/ holds the kept ones; each is a ctest test
// (`delpsc fuzz --replay`) and a case of the nightly report.
#pragma once

#include <string>
#include <vector>

#include "fuzz/fuzz.h"

namespace delpsc {

struct Counterexample {
  GeneratorCase input;        // how the input was generated
  std::string property;       // the property that failed
  std::string message;        // its first finding when it was kept
  // Every property that failed when it was kept (sorted; holds `property`):
  // a replay of an open case must fail exactly these, of a fixed one exactly
  // these but `property` (known failures recorded beside the fixed one).
  std::vector<std::string> failing;
  FuzzOptions options;        // lambda sequence and budgets it was judged with
  // "open": the property still fails (the replay expects the failure);
  // "fixed": it holds now and must keep holding.
  std::string status = "open";
  std::string rc_params;      // RC_PARAMS="..." reproduce string, when RapidCheck found it
  std::string psc_path;       // the input beside the .case.json
};

// Writes DIR/STEM.psc.json (the input) and DIR/STEM.case.json. STEM defaults
// to fuzz-PROPERTY-FAMILY-sSEED-HASH (HASH of the reproduce command).
// Returns the .case.json path. Both files are written atomically.
std::string write_counterexample(const FuzzOutcome& outcome, const std::string& property,
                                 const FuzzOptions& options, const std::string& dir,
                                 const std::string& rc_params = "", const std::string& stem = "");

// Reads a .case.json; throws InputError naming the file and the key.
Counterexample read_counterexample(const std::string& case_json_path);

// Records RapidCheck's reproduce string in an existing .case.json.
void set_rc_params(const std::string& case_json_path, const std::string& rc_params);

// Adds the counterexample to a corpus manifest as a case tagged "regression"
// and "fuzz" (name = STEM; source = the .psc.json, relative to the manifest;
// one parameter set per lambda of the recorded sequence, T1/T2 at each and
// topology + tbp at the finest when the property is about homeomorphism).
// Returns false, changing nothing, when a case of that name is there already.
bool add_to_manifest(const std::string& case_json_path, const std::string& manifest_path);

struct ReplayResult {
  bool property_holds = false;
  // "pass" (fixed: every property holds), "xfail" (exactly the recorded
  // properties fail: all of them when open, all but the fixed one when
  // fixed), "undecided" (a property the verdict rests on
  // could not be judged) or "fail" (anything else: a new failure, a recorded
  // one that now holds, or a fixed case failing again).
  std::string verdict;
  bool as_expected = false;   // verdict is "pass" or "xfail"
  std::string summary;        // one line a person can act on
};

// The verdict of a replay whose outcome is known: its failing properties
// against the recorded ones and the status.
ReplayResult judge_replay(const Counterexample& k, const FuzzOutcome& outcome, const std::string& case_json_path);

// Judges the kept input again with the recorded options and compares the
// whole set of failing properties with the recorded one.
ReplayResult replay_counterexample(const std::string& case_json_path);

}  // namespace delpsc
