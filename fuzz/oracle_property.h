// The fuzz property oracle-agrees (issue 11, item 4): on a mesh below
// kOracleMaxVertices, tbp's restricted Delaunay complex of the mesh's
// weighted points is the independent oracle's (verify/oracle), simplex for
// simplex. Pairs the oracle leaves undecided (degenerate positions, where it
// does not perturb) are not compared.
#pragma once

#include <string>

#include "psc/psc.h"
#include "psc/stratified_mesh.h"
#include "verify/oracle/restricted_delaunay_oracle.h"

namespace delpsc {

// The oracle is brute force: above this many mesh vertices it is not run.
constexpr long kOracleMaxVertices = 5000;

// "" when the comparison agrees, else how many disagreements and the first few.
std::string oracle_disagreements(const OracleComparison& cmp);

// The oracle against tbp's complex (restricted_delaunay_complex) of
// mesh.points and mesh.weights; "" when they agree.
std::string oracle_property_message(const Psc& psc, const StratifiedMesh& mesh);

}  // namespace delpsc
