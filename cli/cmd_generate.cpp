// `delpsc generate FAMILY [--seed N] [--set key=value ...] -o OUT.psc.json`
// `delpsc generate --list`
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "generators/generators.h"
#include "psc/errors.h"
#include "psc/psc_json.h"
#include "psc/validate.h"

namespace delpsc::cli {
namespace {

struct GenerateArgs {
  std::string family;
  std::uint64_t seed = 1;
  std::vector<std::string> sets;
  std::string output;
  bool list = false;
};

int run_generate(const GenerateArgs& args) {
  if (args.list) {
    std::cout << describe_generator_families();
    return kExitOk;
  }
  if (args.family.empty())
    throw InputError("usage", "generate", "generate needs a FAMILY (delpsc generate --list shows them)");
  if (args.output.empty()) throw InputError("usage", "generate", "generate needs -o OUT.psc.json");
  ParamValues overrides;
  for (const std::string& s : args.sets) parse_param_assignment(s, overrides);
  const Psc psc = generate_psc(args.family, args.seed, overrides);
  // A generator's output must be valid; if not, that is our bug, not the user's.
  const ValidationResult verdict = validate(psc);
  if (!verdict.ok()) {
    std::cerr << "delpsc: internal error: generator '" << args.family << "' produced an invalid PSC:\n";
    for (const Violation& v : verdict.violations) std::cerr << "  " << v.rule << " " << v.element << ": " << v.message << "\n";
    return kExitInternal;
  }
  write_psc_json(psc, args.output);
  std::size_t triangles = 0;
  for (const Patch& p : psc.patches) triangles += p.triangles.size();
  std::cout << psc.name << ": " << psc.corners.size() << " corners, " << psc.curves.size() << " curves, "
            << psc.patches.size() << " patches, " << psc.volumes.size() << " volumes, " << psc.vertices.size()
            << " vertices, " << triangles << " triangles\n  wrote " << args.output << "\n";
  return kExitOk;
}

}  // namespace

void add_generate_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* sub = app.add_subcommand(
      "generate", "Generate a parametric or random PSC with known topology (its `expected` ground truth)");
  sub->add_option("family", args->family, "generator family (see --list)");
  sub->add_flag("--list", args->list, "list the families and their parameters with ranges");
  sub->add_option("--seed", args->seed, "random seed (same seed, same file)")->capture_default_str();
  sub->add_option("--set", args->sets, "parameter override key=value (repeatable)");
  sub->add_option("-o,--output", args->output, "output .psc.json");
  sub->callback([&action, args] { action = [args] { return run_generate(*args); }; });
}

}  // namespace delpsc::cli
