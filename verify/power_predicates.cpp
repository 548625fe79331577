// Exact power-diagram predicates.
//
// Walk steps. The power difference of sites u and c at x,
//   D_u(x) = (|u|^2 - w_u) - (|c|^2 - w_c) - 2 x.(u - c),
// is affine in x, so along a->b it is D_u(a) + t (D_u(b) - D_u(a)). While the
// segment is in c's cell every D_u >= 0; it leaves through u's bisector where
// D_u turns negative, at t_u = D_u(a) / (D_u(a) - D_u(b)) for the u with
// D_u(b) < 0. The smallest t_u wins: t_u < t_v iff D_v(a) D_u(b) < D_u(a) D_v(b)
// (both denominators are positive). Every sign is taken in interval
// arithmetic and, when the interval holds 0, again in exact rationals.
#include "verify/power_predicates.h"

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace delpsc {
namespace {

using I = CGAL::Interval_nt<false>;
using Q = CGAL::Exact_rational;

template <typename N>
N power_difference(const PowerSite& u, const PowerSite& c, const std::array<double, 3>& x) {
  const N ux(u.x), uy(u.y), uz(u.z), cx(c.x), cy(c.y), cz(c.z);
  const N lu = ux * ux + uy * uy + uz * uz - N(u.w);
  const N lc = cx * cx + cy * cy + cz * cz - N(c.w);
  return lu - lc - N(2) * (N(x[0]) * (ux - cx) + N(x[1]) * (uy - cy) + N(x[2]) * (uz - cz));
}

// Sign of D_u(x), exactly.
int sign_difference(const PowerSite& u, const PowerSite& c, const std::array<double, 3>& x) {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const I d = power_difference<I>(u, c, x);
    if (d.inf() > 0) return 1;
    if (d.sup() < 0) return -1;
  }
  const Q d = power_difference<Q>(u, c, x);
  return CGAL::sign(d);
}

// Sign of D_v(a) D_u(b) - D_u(a) D_v(b): negative when u's bisector comes first.
int compare_exits(const PowerSite& u, const PowerSite& v, const PowerSite& c, const std::array<double, 3>& a,
                  const std::array<double, 3>& b) {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const I s = power_difference<I>(v, c, a) * power_difference<I>(u, c, b) -
                power_difference<I>(u, c, a) * power_difference<I>(v, c, b);
    if (s.inf() > 0) return 1;
    if (s.sup() < 0) return -1;
  }
  const Q s = power_difference<Q>(v, c, a) * power_difference<Q>(u, c, b) -
              power_difference<Q>(u, c, a) * power_difference<Q>(v, c, b);
  return CGAL::sign(s);
}

// Voronoi edge against a triangle. The edge lies on the line of points y with
//   2 y.(q - p) = l_q - l_p,  2 y.(r - p) = l_r - l_p   (l = |site|^2 - w),
// which meets the plane n.y = n.a (n = (b - a) x (c - a)) at y = Y / d by
// Cramer's rule (d = det of the three rows). y is in the triangle when
// ((e1 - e0) x (y - e0)).n >= 0 for its three edges, and on the Voronoi edge
// when D_s(y) = l_s - l_p - 2 y.(s - p) >= 0 for each apex s. Multiplying by d
// keeps everything polynomial; the signs are taken with d's sign.
struct CrossingSigns {
  int det = 0;
  int edge[3] = {0, 0, 0};
  int apex[2] = {1, 1};
  std::array<double, 3> x{};
};

template <typename N>
bool crossing_signs(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s0, const PowerSite* s1,
                    const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                    CrossingSigns& out) {
  bool certain = true;
  auto sgn = [&](const N& v) -> int {
    if constexpr (std::is_same<N, I>::value) {
      if (v.inf() > 0) return 1;
      if (v.sup() < 0) return -1;
      if (v.inf() == 0 && v.sup() == 0) return 0;
      certain = false;
      return 0;
    } else {
      return CGAL::sign(v);
    }
  };
  using V = std::array<N, 3>;
  auto vec = [](const PowerSite& s) -> V { return V{N(s.x), N(s.y), N(s.z)}; };
  auto pt = [](const std::array<double, 3>& x) -> V { return V{N(x[0]), N(x[1]), N(x[2])}; };
  auto sub = [](const V& u, const V& v) -> V { return V{u[0] - v[0], u[1] - v[1], u[2] - v[2]}; };
  auto dot = [](const V& u, const V& v) -> N { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  auto cross = [](const V& u, const V& v) -> V {
    return V{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  };
  auto scale = [](const V& u, const N& k) -> V { return V{u[0] * k, u[1] * k, u[2] * k}; };
  auto lift = [&](const PowerSite& s) -> N { const V v = vec(s); return dot(v, v) - N(s.w); };
  const V P = vec(p), A = pt(a), B = pt(b), C = pt(c);
  const N lp = lift(p);
  const V m0 = scale(sub(vec(q), P), N(2)), m1 = scale(sub(vec(r), P), N(2));
  const V n = cross(sub(B, A), sub(C, A));
  const N h0 = lift(q) - lp, h1 = lift(r) - lp, h2 = dot(n, A);
  // Rows m0, m1, n; Y = adj(M) h = h0 (m1 x n) + h1 (n x m0) + h2 (m0 x m1).
  const V c01 = cross(m0, m1), c1n = cross(m1, n), cn0 = cross(n, m0);
  const N d = dot(m0, c1n);
  V Y;
  for (int k = 0; k < 3; ++k) Y[k] = h0 * c1n[k] + h1 * cn0[k] + h2 * c01[k];
  out.det = sgn(d);
  if (!certain) return false;
  if (out.det == 0) return true;
  const V dA = scale(A, d), dB = scale(B, d), dC = scale(C, d);
  const V* e[3][2] = {{&A, &B}, {&B, &C}, {&C, &A}};
  const V* de[3] = {&dA, &dB, &dC};
  for (int k = 0; k < 3; ++k) {
    const V& e0 = *e[k][0];
    const V& e1 = *e[k][1];
    out.edge[k] = sgn(dot(cross(sub(e1, e0), sub(Y, *de[k])), n)) * out.det;
  }
  const PowerSite* apices[2] = {&s0, s1};
  for (int k = 0; k < 2; ++k) {
    if (!apices[k]) continue;
    const V S = vec(*apices[k]);
    out.apex[k] = sgn(d * (lift(*apices[k]) - lp) - N(2) * dot(Y, sub(S, P))) * out.det;
  }
  if (!certain) return false;
  for (int k = 0; k < 3; ++k) out.x[k] = CGAL::to_double(Y[k]) / CGAL::to_double(d);
  return true;
}

// Points of equal power to sites: solutions of three linear equations
// m_k . y = h_k, by Cramer's rule y = Y / d with Y = h_0 (m_1 x m_2) +
// h_1 (m_2 x m_0) + h_2 (m_0 x m_1) and d = m_0 . (m_1 x m_2). The rows: the
// bisector of p and u is 2 y.(u - p) = l_u - l_p (l = |site|^2 - w); the
// plane through m across the Voronoi edge of p, q, r is n.y = n.m with
// n = (q - p) x (r - p).
template <typename N>
void power_center_fraction(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite* s,
                           const std::array<double, 3>& m_point, std::array<N, 3>& Y, N& d) {
  using V = std::array<N, 3>;
  auto diff = [&](const PowerSite& u) -> V { return V{N(u.x) - N(p.x), N(u.y) - N(p.y), N(u.z) - N(p.z)}; };
  auto lift = [](const PowerSite& u) -> N { return N(u.x) * N(u.x) + N(u.y) * N(u.y) + N(u.z) * N(u.z) - N(u.w); };
  auto cross = [](const V& a, const V& b) -> V {
    return V{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto twice = [](const V& a) -> V { return V{N(2) * a[0], N(2) * a[1], N(2) * a[2]}; };
  const N lp = lift(p);
  std::array<V, 3> m;
  std::array<N, 3> h;
  m[0] = twice(diff(q)), h[0] = lift(q) - lp;
  m[1] = twice(diff(r)), h[1] = lift(r) - lp;
  if (s) {
    m[2] = twice(diff(*s)), h[2] = lift(*s) - lp;
  } else {
    m[2] = cross(diff(q), diff(r));
    h[2] = m[2][0] * N(m_point[0]) + m[2][1] * N(m_point[1]) + m[2][2] * N(m_point[2]);
  }
  const V c12 = cross(m[1], m[2]), c20 = cross(m[2], m[0]), c01 = cross(m[0], m[1]);
  d = m[0][0] * c12[0] + m[0][1] * c12[1] + m[0][2] * c12[2];
  for (int k = 0; k < 3; ++k) Y[k] = h[0] * c12[k] + h[1] * c20[k] + h[2] * c01[k];
}

// Y / d rounded: from intervals when they are narrow (relative 1e-13 of the
// largest coordinate involved), else from exact rationals.
std::array<double, 3> power_center(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite* s,
                                   const std::array<double, 3>& m) {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    std::array<I, 3> Y;
    I d;
    power_center_fraction<I>(p, q, r, s, m, Y, d);
    if (d.inf() > 0 || d.sup() < 0) {
      std::array<double, 3> x;
      double magnitude = 0, width = 0;
      for (int k = 0; k < 3; ++k) {
        const I y = Y[k] / d;
        x[k] = 0.5 * (y.inf() + y.sup());
        width = std::max(width, y.sup() - y.inf());
        magnitude = std::max(magnitude, std::abs(x[k]));
      }
      for (const PowerSite* u : {&p, &q, &r, s})
        if (u) magnitude = std::max({magnitude, std::abs(u->x), std::abs(u->y), std::abs(u->z)});
      if (!s) magnitude = std::max({magnitude, std::abs(m[0]), std::abs(m[1]), std::abs(m[2])});
      if (width <= 1e-13 * magnitude) return x;
    }
  }
  std::array<Q, 3> Y;
  Q d;
  power_center_fraction<Q>(p, q, r, s, m, Y, d);
  return {CGAL::to_double(Y[0] / d), CGAL::to_double(Y[1] / d), CGAL::to_double(Y[2] / d)};
}

// Component k of (b - a) x (c - a).
template <typename N>
N cross_component(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c, int k) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  return (N(b[i]) - N(a[i])) * (N(c[j]) - N(a[j])) - (N(b[j]) - N(a[j])) * (N(c[i]) - N(a[i]));
}

}  // namespace

bool points_collinear(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c) {
  for (int k = 0; k < 3; ++k) {
    {
      CGAL::Protect_FPU_rounding<true> guard;
      const I v = cross_component<I>(a, b, c, k);
      if (v.inf() > 0 || v.sup() < 0) return false;
    }
    if (CGAL::sign(cross_component<Q>(a, b, c, k)) != 0) return false;
  }
  return true;
}

std::array<double, 3> power_orthocenter(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s) {
  return power_center(p, q, r, &s, {0, 0, 0});
}

std::array<double, 3> voronoi_line_point(const PowerSite& p, const PowerSite& q, const PowerSite& r,
                                         const std::array<double, 3>& m) {
  return power_center(p, q, r, nullptr, m);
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
  if (cs.det == 0) return out;  // the line is parallel to the plane (or lies in it): no single crossing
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

int power_walk_step(const PowerSite& cur, const std::vector<PowerSite>& others, const std::array<double, 3>& a,
                    const std::array<double, 3>& b, int* ties) {
  int best = -1;
  for (size_t i = 0; i < others.size(); ++i) {
    if (sign_difference(others[i], cur, b) >= 0) continue;
    if (best < 0) {
      best = static_cast<int>(i);
      continue;
    }
    const int s = compare_exits(others[i], others[best], cur, a, b);
    if (s < 0) best = static_cast<int>(i);
    if (s == 0 && ties) ++*ties;
  }
  return best;
}

}  // namespace delpsc
