// `delpsc fuzz --minutes M [--jobs J] [--out DIR] [--families a,b] [--seed S]`
// A campaign of random generator cases. Each case runs in a child process
// (`delpsc fuzz --case N`, under a time limit), so a crash or a hang is a
// finding, not the end of the campaign. A failing case is shrunk by the child
// and written to DIR (corpus/regression) as .psc.json + .case.json, then added
// to the corpus manifest as a regression case.
// `delpsc fuzz --replay FILE.case.json...` judges kept counterexamples again.
// `delpsc fuzz --shard i/n --summary FILE` runs the cases i-1, i-1+n, ... of a
// campaign (an array task); `delpsc fuzz --merge FILE...` joins the shards.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/fuzz_summary.h"
#include "fuzz/counterexample.h"
#include "fuzz/fuzz.h"
#include "harness/child_process.h"
#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "reports/manifest.h"

namespace delpsc::cli {
namespace {

struct FuzzArgs {
  double minutes = 1;
  int jobs = 0;
  std::string out = "corpus/regression";
  std::string manifest = "corpus/manifest.json";
  bool no_manifest = false;
  std::vector<std::string> replay;
  std::vector<std::string> keep;
  std::string shard = "1/1";
  std::string summary;              // write the campaign's figures here (JSON)
  std::vector<std::string> merge;   // summaries of shards to join
  std::string families;
  std::uint64_t seed = 1;
  double lambda_rel = 0.2;
  int halvings = 1;
  int certify_halvings = 3;
  double case_seconds = 120;
  long case_number = -1;  // internal: run one case in this process
  double shrink_seconds = 0;  // internal: time the child may spend shrinking
};

FuzzOptions options_of(const FuzzArgs& a) {
  FuzzOptions o;
  std::stringstream list(a.families);
  for (std::string f; std::getline(list, f, ',');)
    if (!f.empty()) o.families.push_back(f);
  if (o.families.empty()) o.families = default_fuzz_families();
  for (const auto& f : o.families)
    if (!find_generator_family(f)) throw InputError("fuzz-family", f, "unknown family '" + f + "' in --families");
  o.caps = default_fuzz_caps();
  o.lambda_rel = a.lambda_rel;
  o.halvings = a.halvings;
  o.certify_halvings = a.certify_halvings;
  o.time_limit_s = a.case_seconds / 4;  // room for every lambda and the determinism rerun
  return o;
}

GeneratorCase case_of(const FuzzArgs& a, const FuzzOptions& o, long n) {
  return random_generator_case(a.seed * 1000003 + static_cast<std::uint64_t>(n), o.families, o.caps);
}

// The child: one case, shrunk and written when it fails; JSON on stdout.
int run_one(const FuzzArgs& a) {
  const FuzzOptions o = options_of(a);
  const GeneratorCase c = case_of(a, o, a.case_number);
  const FuzzOutcome outcome = run_fuzz_case(c, o);
  nlohmann::json j{{"family", c.family}, {"reproduce", generator_command(c)}, {"seconds", outcome.seconds}};
  nlohmann::json failures = nlohmann::json::array();
  for (const auto& f : outcome.failures) {
    const GeneratorCase small = shrink_case(c, f.property, o, 24, a.shrink_seconds);
    FuzzOutcome shrunk = run_fuzz_case(small, o);
    if (!shrunk.fails(f.property)) shrunk = outcome;  // flaky: keep the original
    const std::string path = write_counterexample(shrunk, f.property, o, a.out);
    failures.push_back({{"property", f.property}, {"message", f.message}, {"path", path}});
  }
  j["failures"] = failures;
  nlohmann::json undecided = nlohmann::json::array();
  for (const auto& u : outcome.undecided) undecided.push_back({{"property", u.property}, {"message", u.message}});
  j["undecided"] = undecided;
  std::cout << j.dump() << "\n";
  return kExitOk;
}

void check_manifest(const FuzzArgs& a) {
  if (!a.no_manifest && !std::ifstream(a.manifest))
    throw InputError("file-readable", a.manifest,
                     "cannot open the corpus manifest " + a.manifest + " (give --manifest PATH or --no-manifest)");
}

// Prints the summary and its counterexamples; a shard of several leaves the
// manifest to the merge (array tasks writing one manifest at once would race).
int finish(const FuzzSummary& sum, const FuzzArgs& a, bool add_to_corpus) {
  print_figures(sum, std::cout);
  if (!a.summary.empty()) {
    std::ofstream out(a.summary);
    out << to_json(sum).dump(1) << "\n";
    if (!out) throw InputError("file-writable", a.summary, "cannot write the summary " + a.summary);
  }
  for (const auto& p : sum.paths) {
    std::cout << "  counterexample: " << p;
    if (add_to_corpus) std::cout << (add_to_manifest(p, a.manifest) ? " (added to " : " (already in ") << a.manifest << ")";
    std::cout << "\n";
  }
  if (!sum.paths.empty())
    std::cout << (!add_to_corpus ? "  keep one as a regression case with `delpsc fuzz --keep FILE.case.json`\n"
                                 : "  each is judged again by `delpsc fuzz --replay FILE.case.json` (a ctest test "
                                   "once committed)\n");
  if (sum.failed > 0) return kExitCheckFailed;
  return sum.undecided > 0 ? kExitUndecided : kExitOk;
}

int run_campaign(const FuzzArgs& a) {
  const FuzzOptions o = options_of(a);  // checks --families before starting
  const std::array<int, 2> shard = parse_shard(a.shard);
  const bool whole = shard[1] == 1;
  if (whole) check_manifest(a);
  const int jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  const auto start = std::chrono::steady_clock::now();
  const double budget_s = a.minutes * 60;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::atomic<long> next{0};
  std::mutex mu;
  FuzzSummary sum;
  long& tried = sum.tried;
  long& failed_cases = sum.failed;
  long& undecided_cases = sum.undecided;
  auto& by_property = sum.by_property;
  auto& undecided_by_property = sum.undecided_by_property;
  auto& by_family = sum.by_family;
  std::vector<std::string>& paths = sum.paths;

  auto worker = [&] {
    while (elapsed() < budget_s) {
      const long n = (shard[0] - 1) + shard[1] * next++;  // this shard's slice of the case numbers
      std::vector<std::string> argv = {"/proc/self/exe", "fuzz", "--case", std::to_string(n),
                                       "--seed", std::to_string(a.seed), "--out", a.out,
                                       "--lambda-rel", std::to_string(a.lambda_rel), "--halvings",
                                       std::to_string(a.halvings), "--certify-halvings",
                                       std::to_string(a.certify_halvings), "--case-seconds", std::to_string(a.case_seconds),
                                       "--shrink-seconds", std::to_string(std::max(10.0, budget_s - elapsed()))};
      if (!a.families.empty()) argv.insert(argv.end(), {"--families", a.families});
      ChildLimits limits;
      limits.seconds = a.case_seconds * 8;  // the case, its shrinking and rewriting
      const ChildResult r = run_child(argv, limits);
      // A child killed while writing a counterexample leaves its NAME.tmp.PID
      // in --out, which live children share: only its own are removed.
      const std::vector<std::string> partial =
          r.outcome == ChildResult::Outcome::Exited ? std::vector<std::string>{} : remove_partial_outputs(a.out, r.pid);
      std::lock_guard<std::mutex> lock(mu);
      ++tried;
      const std::string family = case_of(a, o, n).family;
      ++by_family[family];
      if (r.outcome != ChildResult::Outcome::Exited || r.exit_code != 0) {
        ++failed_cases;
        ++by_property[r.outcome == ChildResult::Outcome::TimedOut ? "terminates (child timed out)" : "no-crash"];
        std::cerr << "delpsc fuzz: case " << n << " (" << generator_command(case_of(a, o, n)) << "): child "
                  << r.describe() << "\n";
        for (const std::string& name : partial)
          std::cerr << "delpsc fuzz: case " << n << ": removed its partial output " << a.out << "/" << name << "\n";
        continue;
      }
      try {
        const auto j = nlohmann::json::parse(r.out);
        if (!j["failures"].empty()) ++failed_cases;
        // Undecided is counted apart: never a pass, never a failure.
        if (j["failures"].empty() && !j.value("undecided", nlohmann::json::array()).empty()) ++undecided_cases;
        for (const auto& u : j.value("undecided", nlohmann::json::array())) {
          ++undecided_by_property[u["property"].get<std::string>()];
          std::cerr << "delpsc fuzz: " << u["property"].get<std::string>() << " undecided: "
                    << j["reproduce"].get<std::string>() << "\n  " << u["message"].get<std::string>() << "\n";
        }
        for (const auto& f : j["failures"]) {
          ++by_property[f["property"].get<std::string>()];
          paths.push_back(f["path"].get<std::string>());
          std::cerr << "delpsc fuzz: " << f["property"].get<std::string>() << " fails: "
                    << j["reproduce"].get<std::string>() << "\n  " << f["message"].get<std::string>() << "\n  -> "
                    << f["path"].get<std::string>() << "\n";
        }
      } catch (const std::exception& e) {
        ++failed_cases;
        ++by_property["no-crash"];
        std::cerr << "delpsc fuzz: case " << n << ": unreadable child output (" << e.what() << ")\n";
      }
    }
  };
  std::vector<std::thread> threads;
  for (int i = 0; i < jobs; ++i) threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  sum.minutes = elapsed() / 60;
  sum.jobs = jobs;
  std::sort(paths.begin(), paths.end());
  paths.erase(std::unique(paths.begin(), paths.end()), paths.end());
  return finish(sum, a, whole && !a.no_manifest);
}

// Joins the summaries of a campaign's shards; the counterexamples they kept
// (in the shared --out) join the manifest here, once.
int run_merge(const FuzzArgs& a) {
  check_manifest(a);
  FuzzSummary total;
  for (const std::string& path : a.merge) {
    std::ifstream in(path);
    try {
      merge_into(total, fuzz_summary_of(nlohmann::json::parse(in)));
    } catch (const nlohmann::json::exception& e) {
      throw InputError("fuzz-summary", path, path + " is not a fuzz summary (" + e.what() + ")");
    }
  }
  return finish(total, a, !a.no_manifest);
}

// Copies counterexamples found elsewhere (by the ctest properties) into the
// corpus and adds them to the manifest.
int run_keep(const FuzzArgs& a) {
  for (const std::string& path : a.keep) {
    const Counterexample k = read_counterexample(path);
    FuzzOutcome outcome;
    outcome.input = k.input;
    outcome.failures = {{k.property, k.message}};
    // Renamed to the campaign's fuzz-PROPERTY-FAMILY-sSEED-HASH, so kept cases never collide.
    const std::string kept = write_counterexample(outcome, k.property, k.options, a.out, k.rc_params);
    const bool added = add_to_manifest(kept, a.manifest);
    std::cout << kept << (added ? ": added to " : ": already in ") << a.manifest << "\n";
  }
  return kExitOk;
}

// Judges kept counterexamples again: exit 0 when every one is as its status
// says (open: exactly the recorded properties fail, an xfail; fixed: every
// property holds), 4 when one could not be judged, 1 otherwise.
int run_replay(const FuzzArgs& a) {
  bool failed = false, undecided = false;
  for (const std::string& path : a.replay) {
    const ReplayResult r = replay_counterexample(path);
    std::cout << path << ": " << r.verdict << ": " << r.summary << "\n";
    failed = failed || r.verdict == "fail";
    undecided = undecided || r.verdict == "undecided";
  }
  return failed ? kExitCheckFailed : (undecided ? kExitUndecided : kExitOk);
}

}  // namespace

void add_fuzz_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<FuzzArgs>();
  CLI::App* sub = app.add_subcommand("fuzz", "Property-based fuzzing: random generated PSCs through the mesher, "
                                             "judged by the checkers; failing cases are shrunk and kept");
  sub->add_option("--minutes", args->minutes, "length of the campaign")->capture_default_str()->check(CLI::Range(0.0, 1e6));
  sub->add_option("--jobs", args->jobs, "parallel cases (default: every core)")->check(CLI::Range(0, 256));
  sub->add_option("--out", args->out, "where shrunk counterexamples are written (.psc.json + .case.json)")
      ->capture_default_str();
  sub->add_option("--manifest", args->manifest, "corpus manifest that gets a 'regression' case per counterexample")
      ->capture_default_str();
  sub->add_flag("--no-manifest", args->no_manifest, "keep counterexamples out of the manifest");
  sub->add_option("--replay", args->replay,
                  "judge kept counterexamples (.case.json) again instead of a campaign; exit 0 when each is as "
                  "its status says (open: exactly the recorded properties fail, fixed: every one holds), 4 when "
                  "one could not be judged")
      ->check(CLI::ExistingFile);
  sub->add_option("--keep", args->keep,
                  "copy counterexamples (.case.json, e.g. from the ctest properties) into --out and add them to "
                  "--manifest")
      ->check(CLI::ExistingFile);
  sub->add_option("--families", args->families, "comma-separated families (default: all but composite)");
  sub->add_option("--seed", args->seed, "campaign seed: case n is drawn from (seed, n)")->capture_default_str();
  sub->add_option("--lambda-rel", args->lambda_rel, "coarsest lambda, relative to the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 10.0));
  sub->add_option("--halvings", args->halvings, "halvings of lambda; topology is judged at the finest")
      ->capture_default_str()
      ->check(CLI::Range(0, 6));
  sub->add_option("--certify-halvings", args->certify_halvings,
                  "property certify: further refinement rounds after the finest lambda (as mesh --certify makes them), until every check passes")
      ->capture_default_str()
      ->check(CLI::Range(0, 6));
  sub->add_option("--case-seconds", args->case_seconds, "time budget of one case")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--shard", args->shard,
                  "run slice i of n (i/n) of the campaign's case numbers, for job arrays; the manifest is left to "
                  "--merge")
      ->capture_default_str();
  sub->add_option("--summary", args->summary, "also write the campaign's figures to this JSON file");
  sub->add_option("--merge", args->merge,
                  "join the --summary files of a campaign's shards into one summary and add their counterexamples "
                  "to --manifest")
      ->check(CLI::ExistingFile);
  sub->add_option("--case", args->case_number, "run only case N of the campaign, in this process (internal)")
      ->group("");
  sub->add_option("--shrink-seconds", args->shrink_seconds, "time a failing case may spend shrinking (internal)")
      ->group("");
  sub->callback([&action, args] {
    action = [args] {
      if (!args->replay.empty()) return run_replay(*args);
      if (!args->keep.empty()) return run_keep(*args);
      if (!args->merge.empty()) return run_merge(*args);
      return args->case_number >= 0 ? run_one(*args) : run_campaign(*args);
    };
  });
}

}  // namespace delpsc::cli
