// The mesh checks decide exactly (issue 11, item 1): inside a DelPSC mesh of
// the box, one tetrahedron is split at a point 1e-14 from the corner at the
// origin, almost in the plane of one of its faces, so that one of the four
// new tetrahedra is positively oriented with a volume below 1e-30, while
// the floating orient3d of psc/geometry.h gets its sign wrong. Its exact
// sign and volume come from GMP rationals in this test, not from verify.
#include <gtest/gtest.h>

#include <CGAL/Exact_rational.h>

#include "delpsc_cases.h"
#include "fixtures.h"
#include "psc/geometry.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

using Q = CGAL::Exact_rational;
using testing::describe;

// det[b - a, c - a, d - a], exactly.
Q det(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  Q u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) u[k] = Q(b[k]) - Q(a[k]), v[k] = Q(c[k]) - Q(a[k]), w[k] = Q(d[k]) - Q(a[k]);
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

struct Sliver {
  testing::Case c;
  int tet = -1;  // index of the sliver in c.mesh.tets
};

// The box's mesh with a tetrahedron (o, b, c, d) at the origin corner o split
// at p = 1e-14 (alpha c + beta d): the sliver is (o, p, c, d). Tried over the
// tetrahedra at o and the choices of (c, d) until the floats get the sign wrong.
Sliver make_sliver() {
  Sliver s;
  s.c = testing::delpsc_case("box", 0.1);
  auto& m = s.c.mesh;
  for (size_t t0 = 0; t0 < m.tets.size(); ++t0) {
    const auto w = m.tets[t0].v;
    int slot = -1;
    for (int j = 0; j < 4; ++j)
      if (m.points[w[j]] == Point3{0, 0, 0}) slot = j;
    if (slot < 0) continue;
    // (o, b, c, d) by a double transposition, then the three cyclic turns of (b, c, d): same orientation.
    const std::array<std::array<int, 4>, 4> even = {{{w[0], w[1], w[2], w[3]}, {w[1], w[0], w[3], w[2]},
                                                      {w[2], w[3], w[0], w[1]}, {w[3], w[2], w[1], w[0]}}};
    for (int turn = 0; turn < 3; ++turn) {
      std::array<int, 4> v = even[slot];
      for (int k = 0; k < turn; ++k) v = {v[0], v[2], v[3], v[1]};
      const Point3 &o = m.points[v[0]], &c = m.points[v[2]], &d = m.points[v[3]];
      for (int trial = 0; trial < 2000; ++trial) {
        const double alpha = 0.3 + 1e-4 * trial, beta = 0.4;
        Point3 p;
        for (int k = 0; k < 3; ++k) p[k] = 1e-14 * (alpha * c[k] + beta * d[k]);
        const Q six_volume = det(o, p, c, d);
        // Exactly positive, below 1e-30, and wrongly signed by the floats.
        if (!(six_volume > 0) || !(six_volume < Q(6e-30)) || orient3d(o, p, c, d) >= 0) continue;
        const int n = static_cast<int>(m.points.size());
        m.points.push_back(p);
        m.weights.push_back(0);
        m.point_dimension.push_back(0);  // within the tolerance of the corner
        const int vol = m.tets[t0].volume;
        m.tets[t0] = {{n, v[1], v[2], v[3]}, vol};
        m.tets.push_back({{v[0], v[1], n, v[3]}, vol});
        m.tets.push_back({{v[0], v[1], v[2], n}, vol});
        m.tets.push_back({{v[0], n, v[2], v[3]}, vol});
        s.tet = static_cast<int>(m.tets.size()) - 1;
        for (int t : {static_cast<int>(t0), s.tet - 2, s.tet - 1, s.tet}) {
          const auto& x = m.tets[t].v;
          EXPECT_GT(det(m.points[x[0]], m.points[x[1]], m.points[x[2]], m.points[x[3]]), 0) << t;
        }
        return s;
      }
    }
  }
  ADD_FAILURE() << "no sliver found";
  return s;
}

VerifyReport judge(const testing::Case& c) {
  VerifyOptions o;
  o.checks = {"vertices", "manifold", "boundary", "topology"};
  o.max_findings = 1000;
  return verify_mesh(c.psc, c.mesh, o);
}

TEST(ExactDecisions, PositiveTetOfVolumeBelow1e30PassesInsideADelpscMesh) {
  const Sliver s = make_sliver();
  ASSERT_GE(s.tet, 0);
  const auto r = judge(s.c);
  for (const auto& chk : r.checks) EXPECT_EQ(chk.status, CheckStatus::Pass) << chk.name << "\n" << describe(chk);
}

TEST(ExactDecisions, ItsMirrorImageIsInverted) {
  Sliver s = make_sliver();
  ASSERT_GE(s.tet, 0);
  auto& v = s.c.mesh.tets[s.tet].v;
  std::swap(v[2], v[3]);
  const auto& m = s.c.mesh;
  ASSERT_LT(det(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]), 0);
  ASSERT_GT(orient3d(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]), 0);  // the floats say positive
  const auto r = judge(s.c);
  const CheckResult& man = *r.find("manifold");
  ASSERT_EQ(man.count("inverted-tet"), 1) << describe(man);
  for (const auto& f : man.findings) {
    if (f.kind == "inverted-tet") {
      EXPECT_EQ(f.simplex, std::vector<int>(v.begin(), v.end()));
    }
  }
  EXPECT_EQ(man.count("inconsistent-orientation"), 4) << describe(man);
}

TEST(ExactDecisions, FlatTetIsDegenerate) {
  Sliver s = make_sliver();
  ASSERT_GE(s.tet, 0);
  // Its point moved exactly into the plane of (o, c, d): p = 0 is o itself, so use c's multiple.
  auto& m = s.c.mesh;
  const auto& v = m.tets[s.tet].v;
  m.points[v[1]] = {m.points[v[2]][0] * 0.5, m.points[v[2]][1] * 0.5, m.points[v[2]][2] * 0.5};
  ASSERT_EQ(det(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]), 0);
  const auto r = judge(s.c);
  EXPECT_GE(r.find("manifold")->count("degenerate-tet"), 1) << describe(*r.find("manifold"));
}

}  // namespace
}  // namespace delpsc
