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

}  // namespace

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
