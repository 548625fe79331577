// RapidCheck properties of the mesher and the checkers over generated PSCs
// (issue 5). A short budget by default (RC_PARAMS="max_success=N" raises it;
// `delpsc fuzz` runs long campaigns). Shrinking moves each parameter toward
// its default, the family toward the simplest and the seed toward 1; the
// final counterexample is written as .psc.json + .case.json (with the
// RC_PARAMS reproduce string) under $DELPSC_FUZZ_OUT (default:
// fuzz-counterexamples/ in the test's directory); `delpsc fuzz --replay` judges
// it again, and copying both files to corpus/regression/ (or letting
// `delpsc fuzz` keep its own) makes it a regression case.
#include <chrono>
#include <cstdlib>
#include <sstream>

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "fuzz/counterexample.h"
#include "fuzz/fuzz.h"
#include "harness/sanitized_build.h"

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

// The .case.json the newest failure was written to (the smallest so far:
// every smaller failure found while shrinking overwrites it).
std::string last_counterexample;

// Judges one case; a failure is written as rc-PROPERTY.*.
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
    last_counterexample = write_counterexample(outcome, f.property, options, out_dir(), "", "rc-" + f.property);
    RC_FAIL(f.property + " fails for `" + generator_command(c) + "`: " + f.message + "\n  written: " +
            last_counterexample);
  }
}

// RC_GTEST_PROP, and on failure RapidCheck's reproduce string goes into the
// counterexample's .case.json, so the kept case can be replayed under
// RapidCheck (RC_PARAMS) as well as by `delpsc fuzz --replay`.
template <typename Property>
void check_property(Property property) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  rc::detail::TestMetadata metadata;
  metadata.id = std::string(info->test_suite_name()) + "/" + info->name();
  metadata.description = info->name();
  last_counterexample.clear();
  const auto result = rc::detail::checkTestable(property, metadata);
  if (result.template is<rc::detail::SuccessResult>()) return;
  std::ostringstream message;
  rc::detail::printResultMessage(result, message);
  if (result.template is<rc::detail::FailureResult>() && !last_counterexample.empty()) {
    rc::detail::Configuration config = rc::detail::configuration();
    config.reproduce[metadata.id] = result.template get<rc::detail::FailureResult>().reproduce;
    const std::string rc_params = rc::detail::configToMinimalString(config);
    set_rc_params(last_counterexample, rc_params);
    message << "\nkept: " << last_counterexample << "\nreproduce: RC_PARAMS=\"" << rc_params << "\"";
  }
  FAIL() << message.str();
}

#define DELPSC_FUZZ_PROP(Name)                            \
  void fuzz_property_##Name();                            \
  TEST(Fuzz, Name) { check_property(&fuzz_property_##Name); } \
  void fuzz_property_##Name()

FuzzOptions quick_options() {
  FuzzOptions o;
  o.lambda_rel = 0.25;
  o.halvings = 1;
  o.max_vertices = 40000;
  o.time_limit_s = 30 * kSanitizerSlowdown;  // thin-slab s208 took ~30 s under ASan
  return o;
}

DELPSC_FUZZ_PROP(GeneratedInputsHoldTheirTruth) {
  static std::chrono::steady_clock::time_point first_failure;
  FuzzOptions o = quick_options();
  o.halvings = -1;  // no meshing: validity and the checkers on the input only
  judge(*arbitrary_case(), o, {"generator-valid", "expected-on-input", "no-exception"}, first_failure);
}

DELPSC_FUZZ_PROP(MesherTerminatesWithT1AndT2) {
  static std::chrono::steady_clock::time_point first_failure;
  FuzzOptions o = quick_options();
  o.check_determinism = false;
  judge(*arbitrary_case(), o, {"generator-valid", "terminates", "t1-t2", "no-exception"}, first_failure);
}

// Edelsbrunner-Shah at every lambda: a mesh whose Voronoi diagram has the
// topological ball property is homeomorphic to the input; and meshing twice
// gives the same mesh. Both hold however coarse lambda is.
DELPSC_FUZZ_PROP(TbpImpliesHomeomorphicAndDeterministic) {
  static std::chrono::steady_clock::time_point first_failure;
  judge(*arbitrary_case(), quick_options(), {"tbp-implies-homeomorphic", "deterministic"}, first_failure);
}

// DISABLED_ in the default ctest run: certifying (halving lambda until every
// check passes) costs more meshes than ctest's short budget affords. Run it
// with --gtest_also_run_disabled_tests, or `delpsc fuzz` for a campaign.
DELPSC_FUZZ_PROP(DISABLED_EveryCaseCertifies) {
  static std::chrono::steady_clock::time_point first_failure;
  judge(*arbitrary_case(), quick_options(), {"certify"}, first_failure);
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
