// `delpsc bench [--cases ...] [--lambda-rel R,...] [--tools ...] -o DIR`
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "reports/bench.h"

namespace delpsc::cli {
namespace {

int run_bench_command(const BenchOptions& options) {
  const nlohmann::json bench = run_bench(options);
  std::cout << bench_table(bench) << "\nratios are tool / DelPSC (time: below 1 the tool is faster; "
            << "vertices per second: above 1 the tool is faster; KB per vertex: above 1 the tool uses more)\n"
            << "medians of " << options.repeats << " runs; wrote " << options.out_dir << "/bench.json and "
            << options.out_dir << "/bench.html\n";
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand("bench", "Compare DelPSC, TetGen and CGAL Mesh_3 on the same inputs in one run "
                                              "(child processes, medians), verifying every output");
  sub->add_option("-o,--output", options->out_dir, "output folder (bench.json, bench.html, the meshes)")->required();
  sub->add_option("--cases", options->cases, "corpus case names")->delimiter(',')->capture_default_str();
  sub->add_option("--manifest", options->manifest, "corpus manifest")->capture_default_str();
  sub->add_option("--lambda-rel", options->lambda_rel, "size bounds (fractions of the diagonal); several = a sweep")
      ->delimiter(',')
      ->check(CLI::Range(1e-6, 10.0))
      ->capture_default_str();
  sub->add_option("--rho", options->rho, "radius-edge bound for every tool")
      ->capture_default_str()
      ->check(CLI::Range(1.0001, 100.0));
  sub->add_option("--repeats", options->repeats, "runs per measurement (medians)")->capture_default_str()->check(CLI::Range(1, 50));
  sub->add_option("--tools", options->tools, bench_tool_list())->delimiter(',')->capture_default_str();
  sub->add_option("--time-limit", options->time_limit_s, "seconds per run")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--cad-dir", options->cad_dir, "the extracted libcgal-demo models")->capture_default_str();
  auto* no_verify = sub->add_flag("--no-verify", "skip the checkers");
  sub->callback([&action, options, no_verify] {
    options->verify = no_verify->count() == 0;
    action = [options] { return run_bench_command(*options); };
  });
}

}  // namespace delpsc::cli
