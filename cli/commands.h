// The subcommands of `delpsc`. Each add_*_command registers its options on
// `app`; when CLI11 selects it, it stores in `action` the work to run, which
// returns the exit code (psc/errors.h ExitCode). main.cpp maps exceptions:
// InputError -> 2, anything else -> 3.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace delpsc::cli {

using Action = std::function<int()>;

void add_import_command(CLI::App& app, Action& action);
void add_info_command(CLI::App& app, Action& action);
void add_peer_command(CLI::App& app, Action& action);
void add_render_command(CLI::App& app, Action& action);
void add_report_command(CLI::App& app, Action& action);
void add_bench_command(CLI::App& app, Action& action);
void add_generate_command(CLI::App& app, Action& action);
void add_fuzz_command(CLI::App& app, Action& action);
void add_verify_command(CLI::App& app, Action& action);
void add_mesh_command(CLI::App& app, Action& action);

}  // namespace delpsc::cli
