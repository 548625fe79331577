// RapidCheck: on the DelPSC mesh of a random generated PSC (at most 5000
// vertices), tbp's restricted Delaunay complex is the oracle's
// (verify/oracle), simplex for simplex. A failure names the disagreeing
// simplices and the `delpsc generate` command of the input.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "fuzz/fuzz.h"
#include "generators/generators.h"
#include "mesher/delpsc_mesher.h"
#include "verify/oracle/restricted_delaunay_oracle.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

// A ctest-sized budget, fixed seed (RC_PARAMS in the environment wins).
const bool kShortBudget = [] { return setenv("RC_PARAMS", "max_success=12 seed=3", 0) == 0; }();

RC_GTEST_PROP(OracleProperty, TbpComplexIsTheOraclesOnDelpscMeshes, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000000);
  const GeneratorCase c = random_generator_case(seed, default_fuzz_families(), default_fuzz_caps());
  RC_TAG(c.family);
  const Psc psc = generate_case(c);
  MeshParameters mp;
  mp.criteria.lambda_rel = *rc::gen::element(0.25, 0.125);
  mp.budgets.max_vertices = 5000;
  mp.budgets.time_limit_s = 30;
  const MeshResult meshed = mesh_psc(psc, mp);
  RC_PRE(meshed.status == MeshStatus::Ok);
  const auto& m = meshed.mesh;
  const OracleComparison cmp =
      compare_with_oracle(restricted_delaunay_oracle(psc, m.points, m.weights), restricted_delaunay_complex(psc, m.points, m.weights));
  if (cmp.agree()) return;
  std::string message = generator_command(c) + " at lambda_rel " + std::to_string(mp.criteria.lambda_rel) + ": " +
                        std::to_string(cmp.disagreements.size()) + " disagreements of tbp with the oracle";
  for (size_t i = 0; i < cmp.disagreements.size() && i < 10; ++i) message += "\n  " + cmp.disagreements[i].describe();
  RC_FAIL(message);
}

}  // namespace
}  // namespace delpsc
