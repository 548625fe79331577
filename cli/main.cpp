// `delpsc`: one executable, one subcommand per job.
#include <iostream>

#include "cli/commands.h"
#include "cli/numeric_options.h"
#include "psc/errors.h"

namespace {

constexpr const char* kExitCodes =
    "Exit codes: 0 success; 1 a check failed or a run did not converge; "
    "2 bad input or usage; 3 internal error; 4 undecided (a check could not decide: never a pass).";

}  // namespace

int main(int argc, char** argv) {
  using namespace delpsc;
  CLI::App app{"delpsc: the DelPSC reference mesher for piecewise smooth complexes, and its checkers"};
  app.footer(kExitCodes);
  app.require_subcommand(1);
  app.fallthrough();
  cli::Action action;
  cli::add_import_command(app, action);
  cli::add_info_command(app, action);
  cli::add_peer_command(app, action);
  cli::add_render_command(app, action);
  cli::add_report_command(app, action);
  cli::add_bench_command(app, action);
  cli::add_generate_command(app, action);
  cli::add_fuzz_command(app, action);
  cli::add_verify_command(app, action);
  cli::add_mesh_command(app, action);
  for (CLI::App* sub : app.get_subcommands({})) sub->footer(kExitCodes);

  // CLI11 would report a mistyped subcommand as a missing one; name it.
  auto known = [&](const std::string& name) {
    for (CLI::App* sub : app.get_subcommands({}))
      if (sub->get_name() == name) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::cerr << "delpsc: unknown subcommand '" << argv[1] << "'; run 'delpsc --help' for the list\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the usage error
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    cli::refuse_non_finite_options(app);
    return action ? action() : kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "delpsc: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "delpsc: internal error: " << e.what() << "\n(this is a bug in delpsc; please report it with the input)\n";
    return kExitInternal;
  }
}
