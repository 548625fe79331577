// The fuzz property oracle-agrees (fuzz/oracle_property.h): it holds on a
// DelPSC mesh, and a complex that differs from the oracle's by one triangle,
// one edge or one tet is reported, naming the simplex.
#include <algorithm>

#include <gtest/gtest.h>

#include "fuzz/fuzz.h"
#include "fuzz/oracle_property.h"
#include "generators/generators.h"
#include "mesher/delpsc_mesher.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

struct Meshed {
  Psc psc;
  StratifiedMesh mesh;
};

Meshed box_mesh() {
  GeneratorCase c;
  c.family = "box";
  c.seed = 1;
  Meshed m{generate_case(c), {}};
  MeshParameters mp;
  mp.criteria.lambda_rel = 0.25;
  mp.budgets.max_vertices = kOracleMaxVertices;
  const MeshResult r = mesh_psc(m.psc, mp);
  EXPECT_EQ(r.status, MeshStatus::Ok);
  m.mesh = r.mesh;
  return m;
}

TEST(FuzzOracle, IsAFuzzProperty) {
  const auto& names = fuzz_property_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "oracle-agrees"), names.end());
}

TEST(FuzzOracle, HoldsOnADelpscMesh) {
  const Meshed m = box_mesh();
  ASSERT_LT(static_cast<long>(m.mesh.points.size()), kOracleMaxVertices);
  EXPECT_EQ(oracle_property_message(m.psc, m.mesh), "");
}

TEST(FuzzOracle, AMismatchedComplexIsReported) {
  const Meshed m = box_mesh();
  const OracleComplex oracle = restricted_delaunay_oracle(m.psc, m.mesh.points, m.mesh.weights);
  const StratifiedMesh tbp = restricted_delaunay_complex(m.psc, m.mesh.points, m.mesh.weights);
  ASSERT_EQ(oracle_disagreements(compare_with_oracle(oracle, tbp)), "");
  ASSERT_FALSE(tbp.triangles.empty());
  ASSERT_FALSE(tbp.edges.empty());
  ASSERT_FALSE(tbp.tets.empty());

  StratifiedMesh missing_triangle = tbp;
  missing_triangle.triangles.pop_back();
  const std::string t = oracle_disagreements(compare_with_oracle(oracle, missing_triangle));
  EXPECT_NE(t.find("1 disagreements"), std::string::npos) << t;
  EXPECT_NE(t.find("triangle"), std::string::npos) << t;

  // An edge of one curve given to another: missing from the first, extra on the second.
  ASSERT_GT(m.psc.curves.size(), 1u);
  StratifiedMesh moved_edge = tbp;
  moved_edge.edges[0].curve = (moved_edge.edges[0].curve + 1) % static_cast<int>(m.psc.curves.size());
  const std::string e = oracle_disagreements(compare_with_oracle(oracle, moved_edge));
  EXPECT_NE(e.find("2 disagreements"), std::string::npos) << e;

  StratifiedMesh missing_tet = tbp;
  missing_tet.tets.erase(missing_tet.tets.begin());
  EXPECT_NE(oracle_disagreements(compare_with_oracle(oracle, missing_tet)).find("tet"), std::string::npos);
}

}  // namespace
}  // namespace delpsc
