// Sweeps every generator family over its parameter ranges and seeds: the PSC
// is valid, deterministic, and its `expected` truth agrees with facts this test
// computes on its own from the triangles (Euler characteristics, boundary
// loops, orientability, components, enclosed volume signs).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "generators/generators.h"
#include "psc/errors.h"
#include "psc/psc_json.h"
#include "psc/validate.h"

namespace delpsc {
namespace {

using Edge = std::pair<int, int>;
Edge edge(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

struct UnionFind {
  std::map<int, int> parent;
  int find(int x) {
    parent.emplace(x, x);
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
  int components() {
    int n = 0;
    for (auto& [v, p] : parent)
      if (find(v) == v) ++n;
    return n;
  }
};

// Euler characteristic of the union of the given triangles, curve edges and points.
int euler(const std::vector<std::array<int, 3>>& tris, const std::set<Edge>& extra_edges = {},
          const std::set<int>& extra_points = {}) {
  std::set<int> verts(extra_points);
  std::set<Edge> edges(extra_edges);
  for (Edge e : extra_edges) verts.insert({e.first, e.second});
  for (const auto& t : tris)
    for (int i = 0; i < 3; ++i) {
      verts.insert(t[i]);
      edges.insert(edge(t[i], t[(i + 1) % 3]));
    }
  return static_cast<int>(verts.size()) - static_cast<int>(edges.size()) + static_cast<int>(tris.size());
}

int alternating(const std::vector<int>& betti) {
  int s = 0;
  for (std::size_t i = 0; i < betti.size(); ++i) s += (i % 2 ? -1 : 1) * betti[i];
  return s;
}

// Can the triangles be oriented consistently? (Flip-propagation over shared edges.)
bool orientable(const std::vector<std::array<int, 3>>& tris) {
  std::map<Edge, std::vector<int>> by_edge;
  for (int t = 0; t < static_cast<int>(tris.size()); ++t)
    for (int i = 0; i < 3; ++i) by_edge[edge(tris[t][i], tris[t][(i + 1) % 3])].push_back(t);
  std::vector<int> flip(tris.size(), -1);
  auto directed = [&](int t, Edge e) {  // +1 if t traverses e as (first, second) after its flip
    for (int i = 0; i < 3; ++i)
      if (tris[t][i] == e.first && tris[t][(i + 1) % 3] == e.second) return flip[t] ? -1 : 1;
    return flip[t] ? 1 : -1;
  };
  for (std::size_t s = 0; s < tris.size(); ++s) {
    if (flip[s] >= 0) continue;
    flip[s] = 0;
    std::vector<int> stack{static_cast<int>(s)};
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const Edge e = edge(tris[t][i], tris[t][(i + 1) % 3]);
        for (int u : by_edge[e]) {
          if (u == t) continue;
          if (flip[u] < 0) {
            flip[u] = 0;
            if (directed(u, e) == directed(t, e)) flip[u] = 1;
            stack.push_back(u);
          } else if (directed(u, e) == directed(t, e)) {
            return false;
          }
        }
      }
    }
  }
  return true;
}

void check_expected(const Psc& psc, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(psc.expected.has_value());
  const Expected& ex = *psc.expected;
  ASSERT_EQ(ex.curves.size(), psc.curves.size());
  ASSERT_EQ(ex.patches.size(), psc.patches.size());
  ASSERT_EQ(ex.volumes.size(), psc.volumes.size());
  for (std::size_t c = 0; c < psc.curves.size(); ++c) {
    EXPECT_EQ(ex.curves[c].closed, psc.curves[c].closed);
    // A polyline is a path (b1 = 0) unless it closes up.
    const auto& vs = psc.curves[c].vertices;
    const bool circle = psc.curves[c].closed || vs.front() == vs.back();
    EXPECT_EQ(ex.curves[c].betti, circle ? std::vector<int>({1, 1}) : std::vector<int>({1, 0})) << "curve:" << c;
  }

  for (std::size_t p = 0; p < psc.patches.size(); ++p) {
    SCOPED_TRACE("patch:" + std::to_string(p));
    const auto& tris = psc.patches[p].triangles;
    const ExpectedElement& e = ex.patches[p];
    ASSERT_TRUE(e.betti && e.boundary_loops && e.orientable);
    ASSERT_EQ(e.betti->size(), 3u);
    EXPECT_EQ(euler(tris), alternating(*e.betti));
    UnionFind comps, loops;
    std::map<Edge, int> uses;
    for (const auto& t : tris) {
      comps.join(t[0], t[1]);
      comps.join(t[0], t[2]);
      for (int i = 0; i < 3; ++i) ++uses[edge(t[i], t[(i + 1) % 3])];
    }
    EXPECT_EQ(comps.components(), (*e.betti)[0]);
    for (const auto& [ed, n] : uses)
      if (n == 1) loops.join(ed.first, ed.second);
    EXPECT_EQ(loops.components(), *e.boundary_loops);
    EXPECT_EQ(orientable(tris), *e.orientable);
    // A connected surface is closed iff b2 = 1 (Z/2 coefficients).
    if ((*e.betti)[0] == 1) {
      EXPECT_EQ((*e.betti)[2], *e.boundary_loops == 0 ? 1 : 0);
    }
  }

  // Each volume: the outward-oriented boundary encloses positive volume, and
  // chi(volume) = chi(its boundary surface) / 2 (compact 3-manifold in R^3).
  for (std::size_t v = 0; v < psc.volumes.size(); ++v) {
    SCOPED_TRACE("volume:" + std::to_string(v));
    ASSERT_TRUE(ex.volumes[v].betti);
    ASSERT_EQ(ex.volumes[v].betti->size(), 4u);
    double signed_volume = 0;
    std::vector<std::array<int, 3>> frontier;
    for (const Patch& patch : psc.patches) {
      const int vi = static_cast<int>(v);
      const int sign = (patch.volumes[1] == vi ? 1 : 0) - (patch.volumes[0] == vi ? 1 : 0);
      if (sign == 0) continue;
      for (const auto& t : patch.triangles) {
        const Point3 &a = psc.vertices[t[0]], &b = psc.vertices[t[1]], &c = psc.vertices[t[2]];
        signed_volume += sign * (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                                 a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
        frontier.push_back(t);
      }
    }
    EXPECT_GT(signed_volume, 0);
    EXPECT_EQ(euler(frontier), 2 * alternating(*ex.volumes[v].betti));
  }

  // The whole complex: chi(|D|) = chi(2-skeleton) + sum over volumes of
  // (chi(volume) - chi(the patches in it)); b0 from the 2-skeleton's components.
  ASSERT_TRUE(ex.complex_betti);
  ASSERT_EQ(ex.complex_betti->size(), 4u);
  std::vector<std::array<int, 3>> all;
  std::set<Edge> curve_edges;
  std::set<int> corner_points(psc.corners.begin(), psc.corners.end());
  UnionFind whole;
  for (int c : psc.corners) whole.find(psc.vertices.empty() ? 0 : c);
  for (const Curve& c : psc.curves)
    for (int i = 0; i < c.edge_count(); ++i) {
      const int a = c.vertices[i], b = c.vertices[(i + 1) % c.vertices.size()];
      curve_edges.insert(edge(a, b));
      whole.join(a, b);
    }
  for (const Patch& patch : psc.patches)
    for (const auto& t : patch.triangles) {
      all.push_back(t);
      whole.join(t[0], t[1]);
      whole.join(t[0], t[2]);
    }
  int chi = euler(all, curve_edges, corner_points);
  for (std::size_t v = 0; v < psc.volumes.size(); ++v) {
    std::vector<std::array<int, 3>> inside;
    for (const Patch& patch : psc.patches)
      if (patch.volumes[0] == static_cast<int>(v) || patch.volumes[1] == static_cast<int>(v))
        inside.insert(inside.end(), patch.triangles.begin(), patch.triangles.end());
    chi += alternating(*ex.volumes[v].betti) - euler(inside);
    // A connected volume joins everything on its boundary and inside it.
    if ((*ex.volumes[v].betti)[0] == 1)
      for (const auto& t : inside) whole.join(t[0], inside.front()[0]);
  }
  EXPECT_EQ(chi, alternating(*ex.complex_betti));
  EXPECT_EQ(whole.components(), (*ex.complex_betti)[0]);
}

void check_case(const std::string& family, std::uint64_t seed, const ParamValues& params) {
  std::string what = family + " seed " + std::to_string(seed);
  for (const auto& [k, v] : params) what += " " + k + "=" + std::to_string(v);
  SCOPED_TRACE(what);
  const Psc psc = generate_psc(family, seed, params);
  const ValidationResult verdict = validate(psc);
  for (const Violation& v : verdict.violations) ADD_FAILURE() << v.rule << " " << v.element << ": " << v.message;
  EXPECT_TRUE(verdict.ok());
  EXPECT_EQ(psc_to_json_text(psc), psc_to_json_text(generate_psc(family, seed, params))) << "not deterministic";
  check_expected(psc, what);
}

class FamilySweep : public ::testing::TestWithParam<std::string> {};

TEST_P(FamilySweep, DefaultsAndSeeds) {
  for (std::uint64_t seed : {1u, 2u, 3u, 12345u}) check_case(GetParam(), seed, {});
}

TEST_P(FamilySweep, EachParameterAtItsEnds) {
  const FamilyInfo* f = find_generator_family(GetParam());
  ASSERT_NE(f, nullptr);
  for (const ParamSpec& p : f->params)
    for (double value : {p.min, p.max}) check_case(f->name, 7, {{p.name, value}});
}

TEST_P(FamilySweep, RandomParameterCombinations) {
  const FamilyInfo* f = find_generator_family(GetParam());
  ASSERT_NE(f, nullptr);
  std::mt19937_64 engine(2024);
  for (int round = 0; round < 3; ++round) {
    ParamValues values;
    for (const ParamSpec& p : f->params) {
      const double u = static_cast<double>(engine() >> 11) * 0x1.0p-53;
      double x = p.min + u * (p.max - p.min);
      if (p.integer) x = std::round(x);
      values[p.name] = x;
    }
    check_case(f->name, 100 + round, values);
  }
}

std::vector<std::string> family_names() {
  std::vector<std::string> names;
  for (const FamilyInfo& f : generator_families()) names.push_back(f.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllFamilies, FamilySweep, ::testing::ValuesIn(family_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

TEST(Generators, TableIsWellFormed) {
  std::set<std::string> names;
  for (const FamilyInfo& f : generator_families()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_FALSE(f.description.empty());
    for (const ParamSpec& p : f.params) {
      EXPECT_LE(p.min, p.default_value) << f.name << "." << p.name;
      EXPECT_LE(p.default_value, p.max) << f.name << "." << p.name;
      if (p.integer) {
        EXPECT_EQ(p.default_value, std::round(p.default_value)) << f.name << "." << p.name;
      }
    }
  }
  for (const char* paper : {"metaball", "part", "wedge"}) EXPECT_TRUE(names.count(paper)) << paper;
  EXPECT_NE(describe_generator_families().find("angle_deg"), std::string::npos);
}

TEST(Generators, SeedsChangeTheOutput) {
  EXPECT_NE(psc_to_json_text(generate_psc("convex-polytope", 1)), psc_to_json_text(generate_psc("convex-polytope", 2)));
}

TEST(Generators, RejectsBadRequests) {
  EXPECT_THROW(generate_psc("no-such-family", 1), InputError);
  EXPECT_THROW(generate_psc("wedge", 1, {{"angle_deg", 0.5}}), InputError);
  EXPECT_THROW(generate_psc("wedge", 1, {{"no_such_param", 1}}), InputError);
  EXPECT_THROW(generate_psc("book", 1, {{"pages", 2.5}}), InputError);
  ParamValues v;
  parse_param_assignment("pages=4", v);
  EXPECT_EQ(v["pages"], 4);
  EXPECT_THROW(parse_param_assignment("pages", v), InputError);
  EXPECT_THROW(parse_param_assignment("pages=four", v), InputError);
}

}  // namespace
}  // namespace delpsc

namespace delpsc {
namespace {

// A small fuzz of the generators themselves: random families and parameters.
TEST(Generators, RandomCasesAreValidAndReproducible) {
  const ParamValues caps = {{"cells", 24}, {"cells_per_tube", 3}, {"nu", 48}, {"nv", 24}, {"rings", 8},
                            {"around", 24}, {"grid", 12}, {"subdivision", 8}};
  std::set<std::string> seen;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const GeneratorCase c = random_generator_case(seed, {}, caps);
    seen.insert(c.family);
    EXPECT_EQ(c.family, random_generator_case(seed, {}, caps).family);
    check_case(c.family, c.seed, c.params);
    // The reproduce command carries every parameter exactly.
    std::istringstream words(generator_command(c));
    std::string w;
    ParamValues parsed;
    while (words >> w)
      if (w == "--set" && words >> w) parse_param_assignment(w, parsed);
    EXPECT_EQ(parsed, c.params) << generator_command(c);
  }
  EXPECT_GE(seen.size(), 10u);
  EXPECT_FALSE(seen.count("composite"));
}

TEST(Generators, SideBySideAddsTheTruth) {
  const Psc a = generate_psc("torus", 1, {{"solid", 0}}), b = generate_psc("book", 1);
  const Psc ab = combine_side_by_side({a, b}, "pair");
  EXPECT_TRUE(validate(ab).ok());
  EXPECT_EQ(ab.patches.size(), a.patches.size() + b.patches.size());
  EXPECT_EQ(*ab.expected->complex_betti, (std::vector<int>{2, 2, 1, 0}));
  EXPECT_LT(bounding_box(a.vertices).max[0], bounding_box({ab.vertices.begin() + a.vertices.size(), ab.vertices.end()}).min[0]);
}

}  // namespace
}  // namespace delpsc
