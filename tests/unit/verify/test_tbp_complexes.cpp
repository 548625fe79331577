// The tbp check's intersection complexes ((2,2), (2,3), (3,2), (3,3)) on
// hand-made weighted sites around a sphere and tori, where the intersection
// of one Voronoi face with one element is a loop, an annulus, a handle or a
// solid torus. No Voronoi edge crosses the input in most of them, so only the
// complexes built from the input edges' walks can see what is wrong.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"
#include "psc/validate.h"
#include "verify/oracle/restricted_delaunay_oracle.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

using testing::describe;

// Far, slightly irregular sites (bisectors with sites near the origin lie
// about 2 away), so every site set spans space and no cell reaches far.
const std::vector<Point3> kFar = {{0.1, 0.05, 4.0},  {-0.07, 0.03, -4.1}, {-4.0, 0.08, 0.1},
                                  {4.1, -0.05, 0.07}, {0.05, 4.0, 0.1},   {0.02, -4.2, -0.1}};

// A torus around the z axis: (R + r cos f) (cos t, sin t), r sin f, on an
// nt x nf grid. Grid quads with i in [i0, i1) and j in [j0, j1) (i taken mod
// nt) are left out and their boundary becomes a closed curve; without a
// hole the torus bounds a volume.
Psc make_torus(double R, double r, int nt, int nf, int i0 = 0, int i1 = 0, int j0 = 0, int j1 = 0) {
  Psc psc;
  auto vid = [&](int i, int j) { return ((i % nt + nt) % nt) * nf + ((j % nf + nf) % nf); };
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < nf; ++j) {
      const double t = 2 * M_PI * i / nt, f = 2 * M_PI * j / nf;
      psc.vertices.push_back({(R + r * std::cos(f)) * std::cos(t), (R + r * std::cos(f)) * std::sin(t), r * std::sin(f)});
    }
  const bool hole = i1 > i0;
  Patch patch;
  patch.volumes = hole ? std::array<int, 2>{-1, -1} : std::array<int, 2>{-1, 0};
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < nf; ++j) {
      const int ii = i >= nt + i0 ? i - nt : i;  // i0 may be negative
      if (hole && ii >= i0 && ii < i1 && j >= j0 && j < j1) continue;
      // d/dt x d/df points outward: (i,j) (i+1,j) (i+1,j+1) has the outward normal.
      patch.triangles.push_back({vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)});
      patch.triangles.push_back({vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)});
    }
  psc.patches.push_back(patch);
  if (hole) {
    Curve c;
    c.closed = true;
    for (int i = i0; i < i1; ++i) c.vertices.push_back(vid(i, j0));
    for (int j = j0; j < j1; ++j) c.vertices.push_back(vid(i1, j));
    for (int i = i1; i > i0; --i) c.vertices.push_back(vid(i, j1));
    for (int j = j1; j > j0; --j) c.vertices.push_back(vid(i0, j));
    psc.curves.push_back(c);
  } else {
    psc.volumes.push_back({"solid torus"});
  }
  require_valid(psc);
  return psc;
}

struct Sites {
  std::vector<Point3> points;
  std::vector<double> radii;
  void add(const Point3& p, double radius = 0) {
    points.push_back(p);
    radii.push_back(radius);
  }
};

CheckResult judge(const Psc& psc, const Sites& s) {
  const auto mesh = oracle_restricted_mesh(psc, s.points, s.radii);
  VerifyOptions o;
  o.checks = {"tbp"};
  o.max_findings = 200;
  return verify_mesh(psc, mesh, o).checks.at(0);
}

// Violation figures (k, j) that are present, as "kK_jJ=n" in name order.
std::string violations(const CheckResult& c) {
  std::string s;
  for (const auto& [k, v] : c.figures)
    if (k.rfind("violations_", 0) == 0) s += (s.empty() ? "" : " ") + k.substr(11) + "=" + std::to_string(static_cast<int>(v));
  return s;
}
double undecided(const CheckResult& c) {
  return c.figure("undecided_k2_j2") + c.figure("undecided_k2_j3") + c.figure("undecided_k3_j2") + c.figure("undecided_k3_j3");
}

// Two sites inside a sphere: their common Voronoi facet cuts the sphere in
// one circle and no Voronoi edge meets it. Each cell meets the patch in a
// disk (a hemisphere) and the ball in a ball, but the facet meets the patch
// in a loop, not an arc.
TEST(TbpComplexes, FacetCuttingASphereInALoopFails22Only) {
  const Psc psc = testing::make_blob(2, [](double, double, double) { return 1.0; }, {1.0, 1.0, 1.0});
  Sites s;
  s.add({-0.1, 0.01, 0.02});
  s.add({0.1, -0.01, 0.01});
  for (const auto& p : kFar) s.add(p);
  const auto t = judge(psc, s);
  EXPECT_EQ(violations(t), "k2_j2=1") << describe(t);
  EXPECT_EQ(undecided(t), 0.0) << describe(t);
  ASSERT_EQ(t.count("facet-meets-patch-in-a-loop", "patch:0"), 1) << describe(t);
  for (const auto& f : t.findings) {
    if (f.kind == "facet-meets-patch-in-a-loop") {
      EXPECT_EQ(f.simplex, (std::vector<int>{0, 1}));
    }
  }
  EXPECT_EQ(t.total_findings, 1) << describe(t);
}

// A torus with a hole (its boundary a closed curve) inside one cell but for
// a cap around the hole, which two weighted sites share: the big cell meets
// the patch in a torus minus a disk, one boundary loop yet Euler
// characteristic -1: a handle inside one cell. Everything else is a ball.
TEST(TbpComplexes, HandleInsideOneCellFails32Only) {
  // Hole: t in [-15, 15] degrees, f in [0, 60] degrees.
  const Psc psc = make_torus(1.0, 0.35, 48, 24, -2, 2, 0, 4);
  Sites s;
  s.add({0, 0, 0});
  // Bisectors with site 0 near 3x + 0.4y = 3.6 and 3x - 0.4y = 3.6; not
  // symmetric, so that no grid edge of the torus lies in a Voronoi facet.
  s.add({3, 0.4, 0.01}, 1.4);
  s.add({3.02, -0.41, 0.03}, 1.41);
  for (int k = 0; k < 3; ++k) s.add(kFar[k]);
  const auto t = judge(psc, s);
  EXPECT_EQ(violations(t), "k3_j2=1") << describe(t);
  EXPECT_EQ(undecided(t), 0.0) << describe(t);
  ASSERT_EQ(t.count("cell-meets-patch-not-in-a-disk", "patch:0"), 1) << describe(t);
  const Finding* f = nullptr;
  for (const auto& x : t.findings)
    if (x.kind == "cell-meets-patch-not-in-a-disk") f = &x;
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->simplex, std::vector<int>{0});
  EXPECT_NE(f->message.find("1 component(s), Euler characteristic -1, 1 boundary loop(s)"), std::string::npos) << f->message;
}

// The same torus with its hole inside one cell: the closed curve is a loop in one cell.
TEST(TbpComplexes, ClosedCurveInsideOneCellFails31) {
  const Psc psc = make_torus(1.0, 0.35, 48, 24, -2, 2, 0, 4);
  Sites s;
  s.add({0.01, 0.02, 0.03});
  for (const auto& p : kFar) s.add(p);
  const auto t = judge(psc, s);
  EXPECT_EQ(violations(t), "k3_j1=1 k3_j2=1") << describe(t);
  EXPECT_EQ(t.count("cell-meets-curve-in-a-loop", "curve:0"), 1) << describe(t);
  ASSERT_EQ(t.count("cell-meets-patch-not-in-a-disk", "patch:0"), 1) << describe(t);
  for (const auto& x : t.findings) {
    if (x.kind == "cell-meets-patch-not-in-a-disk") {
      EXPECT_NE(x.message.find("Euler characteristic -1, 1 boundary loop(s)"), std::string::npos) << x.message;
    }
  }
}

// A solid torus inside one cell: the cell meets the patch in a closed torus
// and the volume in a solid torus, whose boundary has Euler characteristic 0.
TEST(TbpComplexes, SolidTorusInsideOneCellFails33) {
  const Psc psc = make_torus(1.0, 0.35, 32, 16);
  Sites s;
  s.add({0.01, 0.02, 0.03});
  for (const auto& p : kFar) s.add(p);
  const auto t = judge(psc, s);
  EXPECT_EQ(violations(t), "k3_j2=1 k3_j3=1") << describe(t);
  EXPECT_EQ(undecided(t), 0.0) << describe(t);
  ASSERT_EQ(t.count("cell-meets-volume-not-in-a-ball", "volume:0"), 1) << describe(t);
  for (const auto& x : t.findings) {
    if (x.kind == "cell-meets-volume-not-in-a-ball") {
      EXPECT_EQ(x.simplex, std::vector<int>{0});
      EXPECT_NE(x.message.find("1 component(s) and Euler characteristic 0"), std::string::npos) << x.message;
    }
    if (x.kind == "cell-meets-patch-not-in-a-disk") {
      EXPECT_NE(x.message.find("Euler characteristic 0, 0 boundary loop(s)"), std::string::npos) << x.message;
    }
  }
}

// Two sites splitting a solid torus through its axis: their facet meets the
// volume in two disks (2,3) and the patch in two circles (2,2); each cell
// meets the patch in an annulus (3,2). Each cell's part of the volume is a
// ball, but with a facet that is not a disk (3,3) is left undecided.
TEST(TbpComplexes, FacetThroughASolidTorusFails23) {
  const Psc psc = make_torus(1.0, 0.35, 32, 16);
  Sites s;
  s.add({-0.1, 0.0, 0.0});
  s.add({0.1, 0.0, 0.0});
  for (const auto& p : kFar) s.add(p);
  const auto t = judge(psc, s);
  EXPECT_EQ(violations(t), "k2_j2=1 k2_j3=1 k3_j2=2") << describe(t);
  EXPECT_EQ(t.count("facet-meets-volume-not-in-a-disk", "volume:0"), 1) << describe(t);
  EXPECT_EQ(t.count("facet-meets-patch-in-several-arcs", "patch:0"), 1) << describe(t);
  EXPECT_EQ(t.figure("undecided_k3_j3"), 2.0) << describe(t);
  for (const auto& x : t.findings) {
    if (x.kind == "facet-meets-volume-not-in-a-disk") {
      EXPECT_EQ(x.simplex, (std::vector<int>{0, 1}));
      EXPECT_NE(x.message.find("bounded by 2 loops"), std::string::npos) << x.message;
    }
  }
}

}  // namespace
}  // namespace delpsc
