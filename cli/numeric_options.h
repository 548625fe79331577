// Every floating-point option must be a finite number. CLI11's range checks
// let NaN through (every comparison with NaN is false), so `--lambda nan`
// would mesh at the default lambda; this refuses it, naming the option.
#pragma once

#include <CLI/CLI.hpp>

namespace delpsc::cli {

// Throws InputError("option-not-finite") for the first NaN or infinite value
// given to a floating-point option of the selected subcommands.
void refuse_non_finite_options(const CLI::App& app);

}  // namespace delpsc::cli
