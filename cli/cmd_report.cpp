// `delpsc report [--tags T] [--shard i/n] [--fuzz-minutes M] -o reports/<date>/`
// `delpsc report merge DIR... -o OUT`
// `delpsc report --slurm N [--partition P] [--account A] [--wait] -o OUT`
// `delpsc report history DIR`
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "reports/manifest.h"
#include "reports/history.h"
#include "reports/report.h"
#include "reports/run_files.h"
#include "reports/shard_costs.h"
#include "reports/slurm.h"

namespace delpsc::cli {
namespace {

struct ReportArgs {
  ReportOptions options;
  std::string shard = "1/1";
  bool no_pictures = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  std::string history_dir;
  int slurm_tasks = 0;
  SlurmReport slurm;
};

int print_summary(const nlohmann::json& results, const std::string& dir) {
  const nlohmann::json& s = results["summary"];
  std::cout << "report: " << results["cases"].size() << " runs:";
  for (const auto& [verdict, n] : s.items()) std::cout << " " << n.get<int>() << " " << verdict;
  std::cout << "\n  " << dir << "/index.html\n  " << dir << "/results.json\n";
  // pass and xfail (an open regression case failing as recorded) are green;
  // undecided is never a pass but not a failure either.
  bool failed = false, undecided = false;
  for (const auto& [verdict, n] : s.items()) {
    if (verdict == "undecided") undecided = true;
    else if (verdict != "pass" && verdict != "xfail") failed = true;
  }
  return failed ? kExitCheckFailed : (undecided ? kExitUndecided : kExitOk);
}

int run_report_command(ReportArgs args) {
  args.options.shard = parse_shard(args.shard);
  args.options.render = !args.no_pictures;
  if (args.options.out_dir.empty()) throw InputError("usage", "-o", "delpsc report needs -o DIR (e.g. reports/2026-12-12)");
  return print_summary(run_report(args.options), args.options.out_dir);
}

// The shards get the same selection as a local run would.
std::vector<std::string> shard_args(const ReportArgs& a) {
  std::vector<std::string> out = {"--manifest", a.options.manifest, "--cad-dir", a.options.cad_dir};
  auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
  };
  if (!a.options.tags.empty()) out.insert(out.end(), {"--tags", joined(a.options.tags)});
  if (!a.options.cases.empty()) out.insert(out.end(), {"--cases", joined(a.options.cases)});
  if (a.no_pictures) out.push_back("--no-pictures");
  if (!a.options.shard_costs.empty()) out.insert(out.end(), {"--shard-costs", a.options.shard_costs});
  return out;
}

// The run times the shards balance by: --shard-costs, else the history of
// the folder the night goes into, copied to OUT/slurm/costs.json so that
// every task reads the same costs (a partition from differing files would
// lose or repeat cases). "" when there is none: every n-th case.
std::string frozen_shard_costs(const ReportOptions& options) {
  const std::string source =
      options.shard_costs.empty() ? night_place(options.out_dir).parent + "/history.json" : options.shard_costs;
  if (options.shard_costs.empty() && read_json_file(source).is_null()) return "";
  read_run_costs(source);  // refuses a file of the wrong kind, naming it, before anything is submitted
  const std::string frozen = options.out_dir + "/slurm/costs.json";
  make_dirs(options.out_dir + "/slurm");
  write_text_atomically(frozen, read_json_file(source).dump() + "\n");
  return frozen;
}

int run_slurm_command(ReportArgs args) {
  if (args.options.out_dir.empty()) throw InputError("usage", "-o", "delpsc report --slurm needs -o DIR");
  if (args.options.fuzz_minutes > 0 || args.shard != "1/1")
    throw InputError("usage", "--slurm", "--slurm makes its own shards and runs no fuzz campaign (run `delpsc fuzz "
                                         "--shard i/n` as its own array)");
  SlurmReport& job = args.slurm;
  job.tasks = args.slurm_tasks;
  job.out_dir = args.options.out_dir;
  job.delpsc_binary = self_executable();
  job.cpus_per_task = args.options.jobs;
  args.options.shard_costs = frozen_shard_costs(args.options);
  job.shard_args = shard_args(args);
  const SlurmSubmitted s = submit_slurm_report(job);
  std::cout << "report: submitted shard array " << s.array_job << " (" << job.tasks << " tasks) and merge job "
            << s.merge_job << "; scripts and logs in " << job.out_dir << "/slurm/\n";
  if (!job.wait) return kExitOk;
  const nlohmann::json merged = read_json_file(job.out_dir + "/results.json");
  if (s.merge_exit < 0 || s.merge_exit == kExitBadInput || s.merge_exit == kExitInternal || merged.is_null() || !merged.contains("summary")) {
    std::cerr << "report: the merge job exited " << s.merge_exit << " (see " << job.out_dir << "/slurm/merge.out)\n";
    return kExitInternal;
  }
  return print_summary(merged, job.out_dir);
}

int run_history_command(const ReportArgs& args) {
  const nlohmann::json h = rebuild_history(args.history_dir);
  std::cout << "report history: " << h["nights"].size() << " nights\n  " << args.history_dir << "/history.html\n  "
            << args.history_dir << "/history.json\n";
  return kExitOk;
}

int run_merge_command(const ReportArgs& args) {
  return print_summary(merge_reports(args.merge_dirs, args.merge_out), args.merge_out);
}

}  // namespace

void add_report_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand(
      "report", "Mesh, verify and draw every selected corpus case (each in a child process with time and memory "
                "limits); write results.json and index.html, compared with the previous report beside it. "
                "Exit 1 when any run fails (xfail, an open regression case failing as recorded, does not), 4 when none fails but one is undecided");
  sub->add_option("-o,--output", args->options.out_dir, "report folder, e.g. reports/2026-12-12");
  sub->add_option("--manifest", args->options.manifest, "corpus manifest")->capture_default_str();
  sub->add_option("--tags", args->options.tags, "run only cases with one of these tags (smoke, nightly, cad, ...)")
      ->delimiter(',');
  sub->add_option("--cases", args->options.cases, "run only these cases, by name")->delimiter(',');
  sub->add_option("--shard", args->shard, "run slice i of n (i/n), for job arrays; join with 'report merge'")
      ->capture_default_str();
  sub->add_option("--shard-costs", args->options.shard_costs,
                  "with --shard: balance the slices by the run times in this history.json or results.json "
                  "(--slurm uses the history beside -o)");
  sub->add_option("--fuzz-minutes", args->options.fuzz_minutes, "add a fuzzing campaign of this length")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1440.0));
  sub->add_option("--jobs", args->options.jobs, "cases run at once")->capture_default_str()->check(CLI::Range(1, 64));
  sub->add_option("--cad-dir", args->options.cad_dir, "the extracted libcgal-demo models")->capture_default_str();
  sub->add_flag("--no-pictures", args->no_pictures, "skip the VTK pictures");
  sub->add_option("--slurm", args->slurm_tasks,
                  "submit the report to Slurm as an N-task job array (one shard each, --jobs CPUs a task) and a "
                  "merge job into -o; -o, the manifest and the CAD models must be on a folder every node sees")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--partition", args->slurm.partition, "with --slurm: the Slurm partition");
  sub->add_option("--account", args->slurm.account, "with --slurm: the Slurm account charged");
  sub->add_option("--sbatch-args", args->slurm.sbatch_args, "with --slurm: more sbatch options, e.g. --time=2:00:00")
      ->delimiter(' ')
      ->allow_extra_args(false);
  sub->add_flag("--wait", args->slurm.wait, "with --slurm: wait for the merge job and print the merged summary");

  CLI::App* merge = sub->add_subcommand("merge", "Join the results of several shards into one report");
  merge->add_option("dirs", args->merge_dirs, "shard report folders")->required();
  merge->add_option("-o,--output", args->merge_out, "merged report folder")->required();

  CLI::App* history = sub->add_subcommand(
      "history", "Rebuild DIR/history.json and DIR/history.html from the nights' DIR/*/results.json");
  history->add_option("dir", args->history_dir, "the folder holding one report folder per night")->required();

  sub->callback([&action, args, merge, history] {
    if (merge->parsed()) action = [args] { return run_merge_command(*args); };
    else if (history->parsed()) action = [args] { return run_history_command(*args); };
    else if (args->slurm_tasks > 0) action = [args] { return run_slurm_command(*args); };
    else action = [args] { return run_report_command(*args); };
  });
}

}  // namespace delpsc::cli
