#include "harnesses.h"

#include <algorithm>
#include <string>

#include "fuzz/fuzz.h"
#include "generators/generators.h"
#include "mesher/delpsc_mesher.h"
#include "psc/errors.h"
#include "verify/verify.h"

namespace delpsc::fuzz_readers {

// Bytes pick a family and its parameters (each in its range, fineness capped as
// the fuzz campaign caps it); the PSC is meshed coarsely under a small vertex
// budget and every check runs on the result. Failing checks are no finding
// (coarse meshes may fail topology); throwing anything but InputError, or a
// sanitizer report, is.
void fuzz_mesh_tiny(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return;
  std::size_t at = 0;
  auto byte = [&]() -> unsigned { return at < size ? data[at++] : 0u; };
  const std::vector<std::string> families = default_fuzz_families();
  GeneratorCase c;
  c.family = families[byte() % families.size()];
  c.seed = 1 + byte();
  const FamilyInfo* info = find_generator_family(c.family);
  const ParamValues caps = default_fuzz_caps();
  for (const ParamSpec& p : info->params) {
    double hi = p.max;
    if (auto cap = caps.find(p.name); cap != caps.end() && cap->second < hi) hi = std::max(p.min, cap->second);
    const double t = ((byte() << 8) | byte()) / 65535.0;
    double v = p.min + t * (hi - p.min);
    if (p.integer) v = static_cast<double>(static_cast<long long>(v + 0.5));
    if (v > hi) v = hi;
    c.params[p.name] = v;
  }
  expect_input_error_only([&] {
    const Psc psc = generate_case(c);
    MeshParameters params;
    params.criteria.lambda_rel = 0.25;
    params.budgets.max_vertices = 1500;
    params.budgets.time_limit_s = 5;
    const MeshResult result = mesh_psc(psc, params);
    VerifyOptions vo;
    (void)verify_mesh(psc, result.mesh, vo);
  });
}

}  // namespace delpsc::fuzz_readers
