// Z/2 Betti numbers (verify/homology.h: collapses, then PHAT) against GUDHI's persistent
// cohomology over Z/2 on complexes of known topology; and the surface
// analysis that tells apart what Betti numbers cannot (torus / Klein bottle,
// annulus / Moebius band).
#include <gtest/gtest.h>

#include <random>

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

// Random pieces of a 4x4x4 grid of cubes (six tets each), plus random
// triangles, edges and points of it: holes, tunnels, cavities and dangling
// faces, where the collapses stop early and PHAT ranks the rest.
std::vector<std::vector<int>> random_grid_complex(unsigned seed) {
  std::mt19937 rng(seed);
  const int n = 4;
  auto id = [&](int x, int y, int z) { return (x * (n + 1) + y) * (n + 1) + z; };
  std::vector<std::vector<int>> s;
  const double keep = std::uniform_real_distribution<double>(0.2, 0.9)(rng);
  std::bernoulli_distribution take(keep), extra(0.02);
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) {
        const int c[8] = {id(x, y, z), id(x + 1, y, z), id(x, y + 1, z), id(x + 1, y + 1, z),
                          id(x, y, z + 1), id(x + 1, y, z + 1), id(x, y + 1, z + 1), id(x + 1, y + 1, z + 1)};
        // Kuhn's six tets of the cube: paths 0 -> 7 through the corners.
        const int paths[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
        for (const auto& p : paths) {
          if (take(rng)) s.push_back({c[p[0]], c[p[1]], c[p[2]], c[p[3]]});
          else if (extra(rng)) s.push_back({c[p[0]], c[p[1]], c[p[3]]});
          else if (extra(rng)) s.push_back({c[p[1]], c[p[2]]});
          else if (extra(rng)) s.push_back({c[p[2]]});
        }
      }
  return s;
}

TEST(Homology, AgreesWithGudhiOnRandomGridComplexes) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const auto s = random_grid_complex(seed);
    EXPECT_EQ(ours(s, 4), gudhi_betti(s, 4)) << "seed " << seed;
    const SimplicialComplex c = closure(s);
    long long chi = 0;
    const auto b = c.z2_betti_numbers();
    for (size_t d = 0; d < b.size(); ++d) chi += d % 2 ? -b[d] : b[d];
    EXPECT_EQ(c.euler_characteristic(), chi) << "seed " << seed;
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
