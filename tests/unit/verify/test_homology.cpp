// PHAT's Z/2 Betti numbers (verify/homology.h) against GUDHI's persistent
// cohomology over Z/2 on complexes of known topology; and the surface
// analysis that tells apart what Betti numbers cannot (torus / Klein bottle,
// annulus / Moebius band).
#include <gtest/gtest.h>

#include <gudhi/Persistent_cohomology.h>
#include <gudhi/Simplex_tree.h>

#include "complexes.h"
#include "verify/homology.h"
#include "verify/surface_topology.h"

namespace delpsc {
namespace {

using testing::grid_surface;

template <size_t N>
std::vector<std::vector<int>> as_lists(const std::vector<std::array<int, N>>& s) {
  std::vector<std::vector<int>> out;
  for (const auto& a : s) out.emplace_back(a.begin(), a.end());
  return out;
}

// GUDHI's Betti numbers over Z/2, padded to `dims` entries.
std::vector<int> gudhi_betti(const std::vector<std::vector<int>>& simplices, size_t dims) {
  using ST = Gudhi::Simplex_tree<>;
  using Field = Gudhi::persistent_cohomology::Field_Zp;
  ST st;
  for (const auto& s : simplices) st.insert_simplex_and_subfaces(s);
  st.initialize_filtration();
  Gudhi::persistent_cohomology::Persistent_cohomology<ST, Field> pcoh(st, true);
  pcoh.init_coefficients(2);
  pcoh.compute_persistent_cohomology();
  auto b = pcoh.betti_numbers();
  b.resize(dims, 0);
  return b;
}

std::vector<int> ours(const std::vector<std::vector<int>>& s, size_t dims) {
  auto b = z2_betti_numbers(s);
  b.resize(dims, 0);
  return b;
}

struct Case {
  const char* name;
  std::vector<std::vector<int>> simplices;
  std::vector<int> betti;
};

TEST(Homology, AgreesWithGudhiOnKnownComplexes) {
  const std::vector<Case> cases = {
      {"sphere", as_lists(testing::sphere_surface()), {1, 0, 1}},
      {"torus", as_lists(testing::torus_surface()), {1, 2, 1}},
      {"klein bottle", as_lists(testing::klein_surface()), {1, 2, 1}},  // over Z/2
      {"annulus", as_lists(testing::annulus_surface()), {1, 1, 0}},
      {"moebius band", as_lists(testing::moebius_surface()), {1, 1, 0}},
      {"solid torus", as_lists(testing::solid_torus()), {1, 1, 0, 0}},
  };
  for (const auto& c : cases) {
    const size_t dims = c.betti.size();
    EXPECT_EQ(ours(c.simplices, dims), c.betti) << c.name;
    EXPECT_EQ(ours(c.simplices, dims), gudhi_betti(c.simplices, dims)) << c.name;
  }
}

TEST(Homology, EulerCharacteristic) {
  EXPECT_EQ(euler_characteristic(as_lists(testing::sphere_surface())), 2);
  EXPECT_EQ(euler_characteristic(as_lists(testing::torus_surface())), 0);
  EXPECT_EQ(euler_characteristic(as_lists(testing::solid_torus())), 0);
  EXPECT_EQ(euler_characteristic({{0, 1, 2, 3}}), 1);
}

TEST(Homology, RejectsRepeatedVertex) { EXPECT_THROW(z2_betti_numbers({{0, 0, 1}}), std::invalid_argument); }

TEST(Homology, DisjointUnionAndPoints) {
  EXPECT_EQ(z2_betti_numbers({{0}, {1}, {2, 3}}), (std::vector<int>{3, 0}));
  EXPECT_TRUE(z2_betti_numbers({}).empty());
}

TEST(SurfaceTopology, TellsTorusFromKleinAndAnnulusFromMoebius) {
  const auto torus = analyze_surface(testing::torus_surface());
  const auto klein = analyze_surface(testing::klein_surface());
  const auto annulus = analyze_surface(testing::annulus_surface());
  const auto moebius = analyze_surface(testing::moebius_surface());
  ASSERT_EQ(torus.size(), 1u);
  ASSERT_EQ(klein.size(), 1u);
  ASSERT_EQ(annulus.size(), 1u);
  ASSERT_EQ(moebius.size(), 1u);
  EXPECT_TRUE(torus[0].orientable);
  EXPECT_FALSE(klein[0].orientable);
  EXPECT_EQ(torus[0].euler, 0);
  EXPECT_EQ(klein[0].euler, 0);
  EXPECT_TRUE(annulus[0].orientable);
  EXPECT_FALSE(moebius[0].orientable);
  EXPECT_EQ(annulus[0].boundary_loops, 2);
  EXPECT_EQ(moebius[0].boundary_loops, 1);
}

TEST(SurfaceTopology, OrientabilityIgnoresHowTrianglesAreWritten) {
  auto t = testing::torus_surface();
  for (size_t i = 0; i < t.size(); i += 3) std::swap(t[i][1], t[i][2]);  // scramble orientations
  const auto c = analyze_surface(t);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].orientable);
}

}  // namespace
}  // namespace delpsc
