// RapidCheck properties of the mesher and the checkers over generated PSCs
// (issue 5). A short budget by default (RC_PARAMS="max_success=N" raises it;
// `delpsc fuzz` runs long campaigns). Shrinking moves each parameter toward
// its default, the family toward the simplest and the seed toward 1; the
// final counterexample is written as .psc.json + .case.json under
// $DELPSC_FUZZ_OUT (default: fuzz-counterexamples/ in the test's directory),
// ready to be copied into corpus/.
#include <chrono>
#include <cstdlib>

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "fuzz/fuzz.h"

namespace delpsc {
namespace {

// Before RapidCheck first reads its configuration: a ctest-sized budget.
// A fixed seed keeps ctest reproducible; RC_PARAMS in the environment wins.
const bool kShortBudget = [] { return setenv("RC_PARAMS", "max_success=12 seed=3", 0) == 0; }();

// Simplest first: shrinking the family index moves toward these.
const std::vector<std::string> kFamilies = {"box", "wedge", "thin-slab", "sharp-corner", "book", "fan", "cone",
                                            "multi-volume", "touching", "fin", "sheets", "extruded-polygon",
                                            "convex-polytope", "box-with-holes", "part", "ellipsoid", "torus",
                                            "band", "nested", "metaball"};

// A parameter knob: 0 is the default; odd values move toward min, even
// toward max, by knob/1000 of the way (so shrinking heads for the default).
double knob_value(const ParamSpec& p, int knob, const ParamValues& caps) {
  double x = p.default_value;
  if (knob > 0) {
    const double t = knob / 1000.0;
    x = knob % 2 ? p.default_value - t * (p.default_value - p.min) : p.default_value + t * (p.max - p.default_value);
  }
  if (auto cap = caps.find(p.name); cap != caps.end()) x = std::min(x, std::max(p.min, cap->second));
  if (p.integer) x = std::round(x);
  return std::max(p.min, std::min(p.max, x));
}

rc::Gen<GeneratorCase> arbitrary_case() {
  return rc::gen::exec([] {
    const ParamValues caps = default_fuzz_caps();
    const auto& name = kFamilies[*rc::gen::inRange<std::size_t>(0, kFamilies.size())];
    const FamilyInfo* f = find_generator_family(name);
    GeneratorCase c;
    c.family = name;
    c.seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
    for (const ParamSpec& p : f->params) {
      const double x = knob_value(p, *rc::gen::inRange(0, 1001), caps);
      if (x != p.default_value) c.params[p.name] = x;
    }
    return c;
  });
}

std::string out_dir() {
  const char* env = std::getenv("DELPSC_FUZZ_OUT");
  return env ? env : "fuzz-counterexamples";
}

// Judges one case; a failure is written as rc-PROPERTY.*: every smaller
// failure found while shrinking overwrites it, so the file left is the
// shrunk counterexample.
// Shrinking is time-boxed: once a property has failed, runs after
// kShrinkSeconds pass trivially, so RapidCheck keeps the smallest failure
// found so far (a candidate that passes is never accepted as smaller).
constexpr double kShrinkSeconds = 60;

void judge(const GeneratorCase& c, const FuzzOptions& options, const std::vector<std::string>& properties,
           std::chrono::steady_clock::time_point& first_failure) {
  RC_TAG(c.family);
  if (first_failure != std::chrono::steady_clock::time_point{} &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - first_failure).count() > kShrinkSeconds)
    RC_SUCCEED("shrinking time is up");
  const FuzzOutcome outcome = run_fuzz_case(c, options);
  for (const PropertyFailure& f : outcome.failures) {
    bool watched = false;
    for (const auto& p : properties) watched = watched || p == f.property;
    if (!watched) continue;
    if (first_failure == std::chrono::steady_clock::time_point{}) first_failure = std::chrono::steady_clock::now();
    const std::string path = write_counterexample(outcome, f.property, out_dir(), "", "rc-" + f.property);
    RC_FAIL(f.property + " fails for `" + generator_command(c) + "`: " + f.message + "\n  written: " + path);
  }
}

FuzzOptions quick_options() {
  FuzzOptions o;
  o.lambda_rel = 0.25;
  o.halvings = 1;
  o.max_vertices = 40000;
  o.time_limit_s = 30;
  return o;
}

RC_GTEST_PROP(Fuzz, GeneratedInputsHoldTheirTruth, ()) {
  static std::chrono::steady_clock::time_point first_failure;
  FuzzOptions o = quick_options();
  o.halvings = -1;  // no meshing: validity and the checkers on the input only
  judge(*arbitrary_case(), o, {"generator-valid", "expected-on-input", "no-exception"}, first_failure);
}

RC_GTEST_PROP(Fuzz, MesherTerminatesWithT1AndT2, ()) {
  static std::chrono::steady_clock::time_point first_failure;
  FuzzOptions o = quick_options();
  o.check_determinism = false;
  judge(*arbitrary_case(), o, {"generator-valid", "terminates", "t1-t2", "no-exception"}, first_failure);
}

// DISABLED_ in the default ctest run: at the short halving sequence ctest can
// afford (lambda_rel 0.25, 0.125) the mesh is often not yet homeomorphic, as
// the paper only promises for lambda small enough. Run it with
// --gtest_also_run_disabled_tests, or `delpsc fuzz --halvings N` for a campaign.
RC_GTEST_PROP(Fuzz, DISABLED_FinestLambdaIsHomeomorphicAndDeterministic, ()) {
  static std::chrono::steady_clock::time_point first_failure;
  judge(*arbitrary_case(), quick_options(), {"homeomorphic", "deterministic"}, first_failure);
}

}  // namespace
}  // namespace delpsc

namespace delpsc {
namespace {

// Deterministic companion of the first property: every family, defaults and
// two seeds, judged by the checkers on the input itself.
TEST(Fuzz, CheckersConfirmExpectedOnEveryFamily) {
  FuzzOptions o;
  o.halvings = -1;
  for (const FamilyInfo& f : generator_families())
    for (std::uint64_t seed : {1u, 2u}) {
      GeneratorCase c;
      c.family = f.name;
      c.seed = seed;
      const FuzzOutcome outcome = run_fuzz_case(c, o);
      for (const auto& failure : outcome.failures)
        ADD_FAILURE() << generator_command(c) << ": " << failure.property << ": " << failure.message;
    }
}

}  // namespace
}  // namespace delpsc
