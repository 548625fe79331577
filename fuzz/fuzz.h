// Property-based fuzzing of the mesher and the checkers over the generator
// families (issue 5): one case is a generator call; its properties are judged
// by the checkers (verify/), never by what the mesher says about itself.
// Used by tests/property (RapidCheck, short budget) and `delpsc fuzz`.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "generators/generators.h"

namespace delpsc {

struct FuzzOptions {
  // Families drawn from; empty = default_fuzz_families().
  std::vector<std::string> families;
  // Upper bounds on fineness parameters so inputs stay small (default_fuzz_caps()).
  ParamValues caps;
  // The halving sequence lambda_rel, lambda_rel/2, ... (halvings + 1 runs);
  // homeomorphism and the topological ball property are judged at the finest.
  double lambda_rel = 0.2;
  int halvings = 1;  // < 0: no meshing (input properties only)
  // Budgets of every mesher run.
  long max_vertices = 60000;
  double time_limit_s = 60;
  // Mesh the coarsest lambda twice and compare the outputs.
  bool check_determinism = true;
  // `certify` may refine this many more rounds after the finest lambda (as
  // `delpsc mesh --certify --refine local` does).
  int certify_halvings = 3;
};

// The properties, in the order they are judged.
//   generator-valid    the generated PSC passes validate()
//   expected-on-input  the topology checker, run on the input itself, agrees with `expected`
//   terminates         the mesher ends within its budget at every lambda
//   t1-t2              vertices, manifold and boundary checks pass at every lambda
//   tbp-implies-homeomorphic  at every lambda: when tbp passes, topology passes
//                      (Edelsbrunner-Shah; holds however coarse the mesh)
//   certify            every check (vertices, manifold, boundary, topology,
//                      tbp) passes at the finest lambda or within
//                      certify_halvings further refinement rounds: what
//                      `delpsc mesh --certify` delivers. DelPSC's theorem promises a
//                      homeomorphic mesh only for lambda small enough, so a
//                      coarse mesh that is not yet homeomorphic is no failure.
//   oracle-agrees      at every lambda whose mesh has fewer than 5000 vertices:
//                      tbp's restricted Delaunay complex is the oracle's
//                      (fuzz/oracle_property.h)
//   deterministic      meshing twice gives identical output
//   no-exception       nothing threw (a message names the exception)
const std::vector<std::string>& fuzz_property_names();

struct PropertyFailure {
  std::string property;
  std::string message;
};

struct FuzzOutcome {
  GeneratorCase input;
  std::vector<PropertyFailure> failures;  // empty when every property held
  // Properties the checkers could not judge (a check they rest on was
  // undecided and none failed): never counted as holding, nor as failing.
  std::vector<PropertyFailure> undecided;
  double seconds = 0;
  long mesh_vertices = 0;  // at the finest lambda reached
  bool ok() const { return failures.empty() && undecided.empty(); }
  bool fails(const std::string& property) const;
  bool undecided_on(const std::string& property) const;
  // Failing properties, sorted ("failures" of a kept case are compared with it).
  std::vector<std::string> failing_properties() const;
};

FuzzOutcome run_fuzz_case(const GeneratorCase& c, const FuzzOptions& options);
// The same on an input already generated (a kept counterexample); `c` names it.
FuzzOutcome run_fuzz_input(const Psc& psc, const GeneratorCase& c, const FuzzOptions& options);

// Greedy shrinking: moves parameters toward their defaults and the seed
// toward 1, one change at a time, keeping a change when `property` still
// fails; at most `max_runs` runs and about `max_seconds` (0 = no limit).
// Returns the smallest failing case found.
GeneratorCase shrink_case(const GeneratorCase& c, const std::string& property, const FuzzOptions& options,
                          int max_runs = 24, double max_seconds = 0);

// "delpsc generate ..." for RapidCheck's counterexample printout.
void showValue(const GeneratorCase& c, std::ostream& os);

std::vector<std::string> default_fuzz_families();
ParamValues default_fuzz_caps();

}  // namespace delpsc
