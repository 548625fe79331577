// `delpsc report [--tags T] [--shard i/n] [--fuzz-minutes M] -o reports/<date>/`
// `delpsc report merge DIR... -o OUT`
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "psc/errors.h"
#include "reports/manifest.h"
#include "reports/report.h"

namespace delpsc::cli {
namespace {

struct ReportArgs {
  ReportOptions options;
  std::string shard = "1/1";
  bool no_pictures = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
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
  sub->add_option("--fuzz-minutes", args->options.fuzz_minutes, "add a fuzzing campaign of this length")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1440.0));
  sub->add_option("--jobs", args->options.jobs, "cases run at once")->capture_default_str()->check(CLI::Range(1, 64));
  sub->add_option("--cad-dir", args->options.cad_dir, "the extracted libcgal-demo models")->capture_default_str();
  sub->add_flag("--no-pictures", args->no_pictures, "skip the VTK pictures");

  CLI::App* merge = sub->add_subcommand("merge", "Join the results of several shards into one report");
  merge->add_option("dirs", args->merge_dirs, "shard report folders")->required();
  merge->add_option("-o,--output", args->merge_out, "merged report folder")->required();

  sub->callback([&action, args, merge] {
    if (merge->parsed()) action = [args] { return run_merge_command(*args); };
    else action = [args] { return run_report_command(*args); };
  });
}

}  // namespace delpsc::cli
