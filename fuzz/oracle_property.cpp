#include "fuzz/oracle_property.h"

#include "verify/verify.h"

namespace delpsc {

std::string oracle_disagreements(const OracleComparison& cmp) {
  if (cmp.agree()) return "";
  std::string out = std::to_string(cmp.disagreements.size()) + " disagreements of tbp's restricted Delaunay complex with "
                    "the oracle's (" + std::to_string(cmp.agreed) + " of " + std::to_string(cmp.compared) + " pairs agree)";
  for (size_t i = 0; i < cmp.disagreements.size() && i < 5; ++i) out += "; " + cmp.disagreements[i].describe();
  return out;
}

std::string oracle_property_message(const Psc& psc, const StratifiedMesh& mesh) {
  const OracleComplex oracle = restricted_delaunay_oracle(psc, mesh.points, mesh.weights);
  return oracle_disagreements(compare_with_oracle(oracle, restricted_delaunay_complex(psc, mesh.points, mesh.weights)));
}

}  // namespace delpsc
