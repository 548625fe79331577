// The boxes that cover a Voronoi edge must hold every point of the exact
// edge inside the domain: points of the exact segment (rational
// orthocenters) are tested against them exactly, on random edges and on the
// hard ones (near-flat cells with orthocenters far away, rays, thin
// triangles).
#include <gtest/gtest.h>

#include <CGAL/Gmpq.h>

#include <array>
#include <random>

#include "verify/voronoi_edge_cover.h"

namespace delpsc {
namespace {

using Q = CGAL::Gmpq;
using QV = std::array<Q, 3>;

QV centre(const PowerSite& s) { return {Q(s.x), Q(s.y), Q(s.z)}; }
Q dot(const QV& a, const QV& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
QV sub(const QV& a, const QV& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
QV cross(const QV& a, const QV& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Q lift(const PowerSite& s) { const QV c = centre(s); return dot(c, c) - Q(s.w); }

// The point of equal power to the four sites: 2 x.(u - p) = lift(u) - lift(p).
QV orthocenter(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s) {
  const QV P = centre(p);
  const std::array<QV, 3> m{sub(centre(q), P), sub(centre(r), P), sub(centre(s), P)};
  const std::array<Q, 3> h{(lift(q) - lift(p)) / 2, (lift(r) - lift(p)) / 2, (lift(s) - lift(p)) / 2};
  const QV c12 = cross(m[1], m[2]), c20 = cross(m[2], m[0]), c01 = cross(m[0], m[1]);
  const Q d = dot(m[0], c12);
  QV x;
  for (int k = 0; k < 3; ++k) x[k] = (h[0] * c12[k] + h[1] * c20[k] + h[2] * c01[k]) / d;
  return x;
}

// power(x, p) - power(x, s).
Q power_difference(const QV& x, const PowerSite& p, const PowerSite& s) {
  const QV a = sub(x, centre(p)), b = sub(x, centre(s));
  return dot(a, a) - Q(p.w) - dot(b, b) + Q(s.w);
}

bool in_box(const QV& x, const Box3& b) {
  for (int k = 0; k < 3; ++k)
    if (x[k] < Q(b.min[k]) || x[k] > Q(b.max[k])) return false;
  return true;
}

// Points of the exact edge at parameters along it; each one in the domain
// must be in some box. Returns how many were in the domain.
int expect_covered(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s0,
                   const PowerSite* s1, const Box3& domain) {
  const std::vector<Box3> boxes = voronoi_edge_cover(p, q, r, s0, s1, domain, domain.diagonal() / 64);
  EXPECT_LE(static_cast<int>(boxes.size()), kMaxPieces);
  const QV o0 = orthocenter(p, q, r, s0);
  QV dir;
  if (s1) {
    dir = sub(orthocenter(p, q, r, *s1), o0);
  } else {  // the ray runs away from s0
    const QV P = centre(p), n = cross(sub(centre(q), P), sub(centre(r), P));
    const bool flip = dot(n, sub(centre(s0), P)) > 0;
    for (int k = 0; k < 3; ++k) dir[k] = flip ? -n[k] : n[k];
  }
  // Parameters along the whole edge, and densely where it passes the domain.
  std::vector<Q> ts;
  const int steps = 256;
  for (int i = 0; i <= steps; ++i) ts.push_back(s1 ? Q(i) / Q(steps) : Q(i) * Q(i) * Q(i) / Q(steps));
  QV mid;
  for (int k = 0; k < 3; ++k) mid[k] = (Q(domain.min[k]) + Q(domain.max[k])) / 2;
  const Q centre_t = dot(sub(mid, o0), dir) / dot(dir, dir);
  Q largest = 0;
  for (const Q& c : dir) largest = std::max(largest, c < 0 ? -c : c);
  for (int j = -256; j <= 256; ++j) ts.push_back(centre_t + Q(j) * Q(4) / (Q(256) * largest));
  int inside = 0;
  for (const Q& t : ts) {
    if (t < 0 || (s1 && t > 1)) continue;
    const QV x{o0[0] + t * dir[0], o0[1] + t * dir[1], o0[2] + t * dir[2]};
    if (!in_box(x, domain)) continue;
    // Only the points no site is nearer to in power than p (all of them on a Delaunay edge).
    if (power_difference(x, p, s0) > 0 || (s1 && power_difference(x, p, *s1) > 0)) continue;
    ++inside;
    bool covered = false;
    for (const Box3& b : boxes) covered |= in_box(x, b);
    EXPECT_TRUE(covered) << "an edge point is in no box (" << boxes.size() << " boxes)";
    if (!covered) return inside;
  }
  return inside;
}

const Box3 kDomain{{-1, -1, -1}, {2, 2, 2}};

TEST(VoronoiEdgeCover, CoversRandomEdges) {
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> u(0, 1), w(0, 0.01);
  int checked = 0, inside = 0;
  for (int n = 0; n < 80; ++n) {
    const PowerSite p{u(rng), u(rng), 0.1 * u(rng), w(rng)}, q{u(rng), u(rng), 0.1 * u(rng), w(rng)},
        r{u(rng), u(rng), 0.1 * u(rng), w(rng)};
    const PowerSite s0{u(rng), u(rng), 0.3 + u(rng), w(rng)}, s1{u(rng), u(rng), -0.3 - u(rng), w(rng)};
    // A Delaunay edge only when s1 is no nearer in power at s0's orthocenter.
    if (power_difference(orthocenter(p, q, r, s0), p, s1) > 0) continue;
    ++checked;
    inside += expect_covered(p, q, r, s0, &s1, kDomain);
    inside += expect_covered(p, q, r, s0, nullptr, kDomain);
  }
  EXPECT_GT(checked, 30);
  EXPECT_GT(inside, 5000);
}

// s0 a hair off the plane of p, q, r: its orthocenter is about 1e12 away,
// where rounding alone would put the edge anywhere; the part through the
// domain must still be covered, and by a bounded number of boxes.
TEST(VoronoiEdgeCover, CoversEdgesOfNearFlatCells) {
  const PowerSite p{0, 0, 0, 0}, q{1, 0, 0, 0}, r{0, 1, 0, 0};
  for (const double h : {1e-6, 1e-9, 1e-12, 1e-15}) {
    const PowerSite s0{2, 2, h, 0}, s1{0.2, 0.2, -0.5, 0};  // edge: z from 0.07 to 2 / h
    EXPECT_GT(expect_covered(p, q, r, s0, &s1, kDomain), 0) << h;
    EXPECT_GT(expect_covered(p, q, r, s0, nullptr, kDomain), 0) << h;
  }
}

// A thin right triangle (its normal from a tiny cross product, its
// circumcentre near the domain), weighted.
TEST(VoronoiEdgeCover, CoversEdgesOfThinTriangles) {
  const PowerSite p{-0.5, 0.5, 0.5, 0.001}, q{1.5, 0.5, 0.5, 0}, r{1.5, 0.5 + 1e-9, 0.5, 0};  // q, r 1e-9 apart: equal weights, or their bisector is far
  const PowerSite s0{0.5, 0.5, 1.5, 0}, s1{0.5, 0.5, -0.5, 0};
  EXPECT_GT(expect_covered(p, q, r, s0, &s1, kDomain) + expect_covered(p, q, r, s0, nullptr, kDomain), 0);
}

// An edge far from the domain gets no box; a short one inside gets one.
TEST(VoronoiEdgeCover, BoxesOnlyWhereTheEdgeCanBe) {
  const PowerSite p{10, 10, 10, 0}, q{11, 10, 10, 0}, r{10, 11, 10, 0}, s0{10, 10, 11, 0}, s1{10, 10, 9, 0};
  const Box3 small{{0, 0, 0}, {1, 1, 1}};
  EXPECT_TRUE(voronoi_edge_cover(p, q, r, s0, &s1, small, 0.1).empty());
  const PowerSite a{0.4, 0.5, 0.5, 0}, b{0.6, 0.5, 0.5, 0}, c{0.5, 0.6, 0.5, 0}, d0{0.5, 0.5, 0.6, 0},
      d1{0.5, 0.5, 0.4, 0};
  const auto boxes = voronoi_edge_cover(a, b, c, d0, &d1, small, 0.5);
  ASSERT_EQ(boxes.size(), 1u);
  for (int k = 0; k < 3; ++k) EXPECT_LT(boxes[0].max[k] - boxes[0].min[k], 0.25);
}

}  // namespace
}  // namespace delpsc
