// Exact power-diagram predicates, perturbed as power_predicates.h says.
//
// Walk steps. The power difference of sites u and c at x,
//   D_u(x) = (|u|^2 - w_u) - (|c|^2 - w_c) - g_u.x,   g_u = 2 (u - c),
// is affine in x, so along a->b it is D_u(a) + t (D_u(b) - D_u(a)). While the
// segment is in c's cell every D_u >= 0; it leaves through u's bisector where
// D_u turns negative, at t_u = D_u(a) / (D_u(a) - D_u(b)) for the u with
// D_u(b) < 0. The smallest t_u wins: t_u < t_v iff
//   S = D_v(a) D_u(b) - D_u(a) D_v(b) < 0
// (both denominators g.(b - a) are positive). Translating a and b by delta
// subtracts g.delta from each D; the quadratic terms of S cancel, leaving
//   S + [(g_u.(b - a)) g_v - (g_v.(b - a)) g_u] . delta.
// Every sign is taken in interval arithmetic and, when the interval holds 0,
// again exactly, where a zero goes to the perturbation. Every exact quantity
// here is a polynomial in the input doubles (no division), so the exact type
// is CGAL's Mpzf (a float with an unbounded integer mantissa: exact +, -, *,
// no gcd), much cheaper than rationals.
#include "verify/power_predicates.h"

#include <CGAL/Mpzf.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace delpsc {
namespace {

using I = CGAL::Interval_nt<false>;
using Q = CGAL::Mpzf;  // exact for the ring operations used below
template <typename N>
using V3 = std::array<N, 3>;

template <typename N>
V3<N> sub(const V3<N>& u, const V3<N>& v) { return {u[0] - v[0], u[1] - v[1], u[2] - v[2]}; }
template <typename N>
N dot(const V3<N>& u, const V3<N>& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
template <typename N>
V3<N> cross(const V3<N>& u, const V3<N>& v) {
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}
template <typename N>
V3<N> scale(const V3<N>& u, const typename V3<N>::value_type& k) { return {u[0] * k, u[1] * k, u[2] * k}; }
template <typename N>
V3<N> centre(const PowerSite& s) { return {N(s.x), N(s.y), N(s.z)}; }
template <typename N>
V3<N> point(const std::array<double, 3>& x) { return {N(x[0]), N(x[1]), N(x[2])}; }
template <typename N>
N lift(const PowerSite& s) { const V3<N> v = centre<N>(s); return dot(v, v) - N(s.w); }

// Sign of an interval, or 0 when it holds 0 (undecided).
int interval_sign(const I& v) { return v.inf() > 0 ? 1 : v.sup() < 0 ? -1 : 0; }

// Sign of f0 + g.delta for delta = (e, e^2, e^3), e -> 0+.
int perturbed_sign(const Q& f0, const V3<Q>& g, PredicateStats* stats) {
  if (const int s = CGAL::sign(f0)) return s;
  for (int k = 0; k < 3; ++k)
    if (const int s = CGAL::sign(g[k])) {
      if (stats) ++stats->perturbed;
      return s;
    }
  return 0;
}

template <typename N>
N power_difference(const PowerSite& u, const PowerSite& c, const std::array<double, 3>& x) {
  return lift<N>(u) - lift<N>(c) - N(2) * dot(point<N>(x), sub(centre<N>(u), centre<N>(c)));
}

template <typename N>
V3<N> gradient_site(const PowerSite& u, const PowerSite& c) { return scale(sub(centre<N>(u), centre<N>(c)), N(2)); }

// Sign of S (above), perturbed: negative when u's bisector comes first.
int compare_exits(const PowerSite& u, const PowerSite& v, const PowerSite& c, const std::array<double, 3>& a,
                  const std::array<double, 3>& b, PredicateStats* stats) {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const I s = power_difference<I>(v, c, a) * power_difference<I>(u, c, b) -
                power_difference<I>(u, c, a) * power_difference<I>(v, c, b);
    if (const int k = interval_sign(s)) return k;
  }
  const Q s = power_difference<Q>(v, c, a) * power_difference<Q>(u, c, b) -
              power_difference<Q>(u, c, a) * power_difference<Q>(v, c, b);
  const V3<Q> gu = gradient_site<Q>(u, c), gv = gradient_site<Q>(v, c), ab = sub(point<Q>(b), point<Q>(a));
  const V3<Q> g = sub(scale(gv, dot(gu, ab)), scale(gu, dot(gv, ab)));
  return perturbed_sign(s, g, stats);
}

// Voronoi edge against a triangle. The edge lies on the line of points y with
//   m0.y = h0, m1.y = h1   (m0 = 2 (q - p), m1 = 2 (r - p), h = l_q - l_p, l_r - l_p,
// l = |site|^2 - w), which meets the plane n.y = n.a (n = (b - a) x (c - a)) at
// y = Y / d by Cramer's rule (d = m0.(m1 x n), Y = h0 (m1 x n) + h1 (n x m0)
// + (n.a) c01, c01 = m0 x m1 the line's direction). y is in the triangle when
// ((e1 - e0) x (y - e0)).n >= 0 for its three edges, and on the Voronoi edge
// when D_s(y) = l_s - l_p - 2 y.(s - p) >= 0 for each apex s. Multiplying by d
// keeps everything polynomial; the signs are taken with d's sign. Translating
// the triangle by delta leaves n and d alone, moves Y by (n.delta) c01 and
// each corner by delta, so with m = n x (e1 - e0) the edge test gains
// [(c01.m) n - d m].delta and the apex test -2 (c01.(s - p)) n.delta. A line
// parallel to the plane (d = 0) misses the moved plane.
struct CrossingSigns {
  int det = 0;
  int edge[3] = {0, 0, 0};
  int apex[2] = {1, 1};
  bool perturbed = false;
  std::array<double, 3> x{};
};

template <typename N>
bool crossing_signs(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s0, const PowerSite* s1,
                    const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                    CrossingSigns& out) {
  constexpr bool exact = std::is_same<N, Q>::value;
  bool certain = true;
  // The sign of value + gradient().delta; intervals holding 0 defer to the exact pass.
  auto sgn = [&](const N& v, const auto& gradient) -> int {
    if constexpr (!exact) {
      const int s = interval_sign(v);
      certain = certain && s != 0;
      return s;
    } else {
      if (const int s = CGAL::sign(v)) return s;
      out.perturbed = true;
      return perturbed_sign(v, gradient(), nullptr);
    }
  };
  const V3<N> P = centre<N>(p), A = point<N>(a), B = point<N>(b), C = point<N>(c);
  const N lp = lift<N>(p);
  const V3<N> m0 = scale(sub(centre<N>(q), P), N(2)), m1 = scale(sub(centre<N>(r), P), N(2));
  const V3<N> n = cross(sub(B, A), sub(C, A));
  const N h0 = lift<N>(q) - lp, h1 = lift<N>(r) - lp, h2 = dot(n, A);
  const V3<N> c01 = cross(m0, m1), c1n = cross(m1, n), cn0 = cross(n, m0);
  const N d = dot(m0, c1n);
  V3<N> Y;
  for (int k = 0; k < 3; ++k) Y[k] = h0 * c1n[k] + h1 * cn0[k] + h2 * c01[k];
  if constexpr (exact) {
    out.det = CGAL::sign(d);
  } else {
    out.det = interval_sign(d);
    certain = out.det != 0;
  }
  if (!certain || out.det == 0) return certain;
  const V3<N>* corner[3] = {&A, &B, &C};
  for (int k = 0; k < 3; ++k) {
    const V3<N>& e0 = *corner[k];
    const V3<N> side = sub(*corner[(k + 1) % 3], e0);
    const auto gradient = [&] {
      const V3<N> m = cross(n, side);
      return sub(scale(n, dot(c01, m)), scale(m, d));
    };
    out.edge[k] = sgn(dot(cross(side, sub(Y, scale(e0, d))), n), gradient) * out.det;
  }
  const PowerSite* apices[2] = {&s0, s1};
  for (int k = 0; k < 2; ++k) {
    if (!apices[k]) continue;
    const V3<N> SP = sub(centre<N>(*apices[k]), P);
    const auto gradient = [&] { return scale(n, N(-2) * dot(c01, SP)); };
    out.apex[k] = sgn(d * (lift<N>(*apices[k]) - lp) - N(2) * dot(Y, SP), gradient) * out.det;
  }
  if (!certain) return false;
  for (int k = 0; k < 3; ++k) out.x[k] = CGAL::to_double(Y[k]) / CGAL::to_double(d);
  return true;
}

// Position along the line of p, q, r of its crossing with triangle t's plane,
// as a fraction num / den of (Y.c01) / d (above), with the perturbation's
// gradient of num: Y.c01 gains (n.delta) |c01|^2.
template <typename N>
void plane_position(const PowerSite& p, const PowerSite& q, const PowerSite& r, const std::array<std::array<double, 3>, 3>& t,
                    N& num, N& den, V3<N>& n, N& c01_squared) {
  const V3<N> P = centre<N>(p), A = point<N>(t[0]);
  const N lp = lift<N>(p);
  const V3<N> m0 = scale(sub(centre<N>(q), P), N(2)), m1 = scale(sub(centre<N>(r), P), N(2));
  n = cross(sub(point<N>(t[1]), A), sub(point<N>(t[2]), A));
  const V3<N> c01 = cross(m0, m1);
  den = dot(m0, cross(m1, n));
  c01_squared = dot(c01, c01);
  num = (lift<N>(q) - lp) * dot(cross(m1, n), c01) + (lift<N>(r) - lp) * dot(cross(n, m0), c01) + dot(n, A) * c01_squared;
}

// Sign of c01.(s0 - p): the edge runs from c0 against it.
template <typename N>
N apex_side(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s0) {
  const V3<N> P = centre<N>(p);
  return dot(cross(sub(centre<N>(q), P), sub(centre<N>(r), P)), sub(centre<N>(s0), P));
}

// Points of equal power to sites: solutions of three linear equations
// m_k . y = h_k, by Cramer's rule y = Y / d with Y = h_0 (m_1 x m_2) +
// h_1 (m_2 x m_0) + h_2 (m_0 x m_1) and d = m_0 . (m_1 x m_2). The rows, in
// coordinates relative to p (y = p + Y / d): the bisector of p and u is
// 2 y.(u - p) = |u - p|^2 - w_u + w_p; the plane through m across the Voronoi
// edge of p, q, r is n.y = n.(m - p) with n = (q - p) x (r - p). Relative
// coordinates keep the intervals narrow: the terms are of the size of the
// sites' distances, not of their coordinates.
template <typename N>
void power_center_fraction(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite* s,
                           const std::array<double, 3>& m_point, std::array<N, 3>& Y, N& d) {
  using V = std::array<N, 3>;
  auto diff = [&](const PowerSite& u) -> V { return V{N(u.x) - N(p.x), N(u.y) - N(p.y), N(u.z) - N(p.z)}; };
  auto height = [&](const V& u, const PowerSite& site) -> N { return u[0] * u[0] + u[1] * u[1] + u[2] * u[2] - N(site.w) + N(p.w); };
  auto cross = [](const V& a, const V& b) -> V {
    return V{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto twice = [](const V& a) -> V { return V{N(2) * a[0], N(2) * a[1], N(2) * a[2]}; };
  std::array<V, 3> m;
  std::array<N, 3> h;
  const V dq = diff(q), dr = diff(r);
  m[0] = twice(dq), h[0] = height(dq, q);
  m[1] = twice(dr), h[1] = height(dr, r);
  if (s) {
    const V ds = diff(*s);
    m[2] = twice(ds), h[2] = height(ds, *s);
  } else {
    m[2] = cross(dq, dr);
    h[2] = m[2][0] * (N(m_point[0]) - N(p.x)) + m[2][1] * (N(m_point[1]) - N(p.y)) + m[2][2] * (N(m_point[2]) - N(p.z));
  }
  const V c12 = cross(m[1], m[2]), c20 = cross(m[2], m[0]), c01 = cross(m[0], m[1]);
  d = m[0][0] * c12[0] + m[0][1] * c12[1] + m[0][2] * c12[2];
  for (int k = 0; k < 3; ++k) Y[k] = h[0] * c12[k] + h[1] * c20[k] + h[2] * c01[k];
}

// An enclosure of p + Y / d: from intervals when they are narrow (relative
// 1e-13 of the largest coordinate involved), else from exact Y and d (a few
// ulps wide).
PointBounds power_center_bounds(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite* s,
                                const std::array<double, 3>& m) {
  const double pc[3] = {p.x, p.y, p.z};
  PointBounds b;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    std::array<I, 3> Y;
    I d;
    power_center_fraction<I>(p, q, r, s, m, Y, d);
    if (d.inf() > 0 || d.sup() < 0) {
      double magnitude = 0, width = 0;
      for (int k = 0; k < 3; ++k) {
        const I y = I(pc[k]) + Y[k] / d;
        b.lo[k] = y.inf(), b.hi[k] = y.sup();
        width = std::max(width, y.sup() - y.inf());
        magnitude = std::max(magnitude, std::abs(0.5 * (y.inf() + y.sup())));
      }
      for (const PowerSite* u : {&p, &q, &r, s})
        if (u) magnitude = std::max({magnitude, std::abs(u->x), std::abs(u->y), std::abs(u->z)});
      if (!s) magnitude = std::max({magnitude, std::abs(m[0]), std::abs(m[1]), std::abs(m[2])});
      if (width <= 1e-13 * magnitude) return b;
    }
  }
  std::array<Q, 3> Y;
  Q d;
  power_center_fraction<Q>(p, q, r, s, m, Y, d);
  CGAL::Protect_FPU_rounding<true> guard;
  const I di(CGAL::to_interval(d));
  for (int k = 0; k < 3; ++k) {
    const I y = I(pc[k]) + I(CGAL::to_interval(Y[k])) / di;
    b.lo[k] = y.inf(), b.hi[k] = y.sup();
  }
  return b;
}

std::array<double, 3> power_center(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite* s,
                                   const std::array<double, 3>& m) {
  const PointBounds b = power_center_bounds(p, q, r, s, m);
  return {0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), 0.5 * (b.lo[2] + b.hi[2])};
}

// Component k of (b - a) x (c - a).
template <typename N>
N cross_component(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c, int k) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  return (N(b[i]) - N(a[i])) * (N(c[j]) - N(a[j])) - (N(b[j]) - N(a[j])) * (N(c[i]) - N(a[i]));
}

}  // namespace

int power_side(const PowerSite& u, const PowerSite& c, const std::array<double, 3>& x, PredicateStats* stats) {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    if (const int k = interval_sign(power_difference<I>(u, c, x))) return k;
  }
  return perturbed_sign(power_difference<Q>(u, c, x), scale(gradient_site<Q>(u, c), Q(-1)), stats);
}

int power_walk_step(const PowerSite& cur, const std::vector<PowerSite>& others, const std::array<double, 3>& a,
                    const std::array<double, 3>& b, PredicateStats* stats) {
  int best = -1;
  for (size_t i = 0; i < others.size(); ++i) {
    if (power_side(others[i], cur, b, stats) >= 0) continue;
    if (best < 0) {
      best = static_cast<int>(i);
      continue;
    }
    const int s = compare_exits(others[i], others[best], cur, a, b, stats);
    if (s < 0) best = static_cast<int>(i);
    if (s == 0 && stats) ++stats->ties;
  }
  return best;
}

EdgeTriangleCrossing voronoi_edge_meets_triangle(const PowerSite& p, const PowerSite& q, const PowerSite& r,
                                                 const PowerSite& s0, const PowerSite* s1, const std::array<double, 3>& a,
                                                 const std::array<double, 3>& b, const std::array<double, 3>& c) {
  CrossingSigns cs;
  bool done;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    done = crossing_signs<I>(p, q, r, s0, s1, a, b, c, cs);
  }
  if (!done) {
    cs = CrossingSigns{};
    crossing_signs<Q>(p, q, r, s0, s1, a, b, c, cs);
  }
  EdgeTriangleCrossing out;
  out.perturbed = cs.perturbed;
  if (cs.det == 0) return out;  // parallel to the plane (or in it, and off the moved plane)
  int zero = 0;
  for (int k = 0; k < 3; ++k) {
    if (cs.edge[k] < 0) return out;
    zero += cs.edge[k] == 0;
  }
  for (int k = 0; k < 2; ++k) {
    if (cs.apex[k] < 0) return out;
    zero += cs.apex[k] == 0;
  }
  out.kind = zero > 0 ? EdgeTriangleCrossing::Boundary : EdgeTriangleCrossing::Hit;
  out.x = cs.x;
  return out;
}

int compare_along_voronoi_edge(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s0,
                               const std::array<std::array<double, 3>, 3>& t,
                               const std::array<std::array<double, 3>, 3>& u, PredicateStats* stats) {
  // sign(num_t / den_t - num_u / den_u) = sign(num_t den_u - num_u den_t) sign(den_t) sign(den_u);
  // positions grow along c01, and the edge runs from c0 against c01.(s0 - p).
  {
    CGAL::Protect_FPU_rounding<true> guard;
    I nt, dt, nu, du, c2;
    V3<I> n_t, n_u;
    plane_position<I>(p, q, r, t, nt, dt, n_t, c2);
    plane_position<I>(p, q, r, u, nu, du, n_u, c2);
    const int s = interval_sign(nt * du - nu * dt), st = interval_sign(dt), su = interval_sign(du);
    const int side = interval_sign(apex_side<I>(p, q, r, s0));
    if (s && st && su && side) return -s * st * su * side;
  }
  Q nt, dt, nu, du, c2;
  V3<Q> n_t, n_u;
  plane_position<Q>(p, q, r, t, nt, dt, n_t, c2);
  plane_position<Q>(p, q, r, u, nu, du, n_u, c2);
  const V3<Q> g = scale(sub(scale(n_t, du), scale(n_u, dt)), c2);
  const int s = perturbed_sign(nt * du - nu * dt, g, stats);
  return -s * CGAL::sign(dt) * CGAL::sign(du) * CGAL::sign(apex_side<Q>(p, q, r, s0));
}

std::array<double, 3> power_orthocenter(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s) {
  return power_center(p, q, r, &s, {0, 0, 0});
}

std::array<double, 3> voronoi_line_point(const PowerSite& p, const PowerSite& q, const PowerSite& r,
                                         const std::array<double, 3>& m) {
  return power_center(p, q, r, nullptr, m);
}

PointBounds voronoi_line_point_bounds(const PowerSite& p, const PowerSite& q, const PowerSite& r,
                                      const std::array<double, 3>& m) {
  return power_center_bounds(p, q, r, nullptr, m);
}

bool points_collinear(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c) {
  for (int k = 0; k < 3; ++k) {
    {
      CGAL::Protect_FPU_rounding<true> guard;
      if (interval_sign(cross_component<I>(a, b, c, k)) != 0) return false;
    }
    if (CGAL::sign(cross_component<Q>(a, b, c, k)) != 0) return false;
  }
  return true;
}

}  // namespace delpsc
