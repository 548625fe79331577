#include "verify/oracle/exact.h"

#include <algorithm>
#include <cmath>

namespace delpsc::oracle {

ZVec operator-(const ZVec& a, const ZVec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
ZVec operator+(const ZVec& a, const ZVec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
ZVec operator*(const Z& s, const ZVec& a) { return {s * a[0], s * a[1], s * a[2]}; }
Z dot(const ZVec& a, const ZVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
ZVec cross(const ZVec& a, const ZVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// A finite double is M 2^(e - 53) with M an integer of 53 bits (frexp); its
// lowest exponent is e - 53 plus M's trailing zero bits.
namespace {
int lowest_exponent(double v) {
  int e = 0;
  const double m = std::frexp(v, &e);
  const auto M = static_cast<unsigned long long>(std::fabs(std::ldexp(m, 53)));
  return e - 53 + __builtin_ctzll(M);
}
Z scaled(double v, int shift) {
  int e = 0;
  const double m = std::frexp(v, &e);
  Z z(std::ldexp(m, 53));  // an integer of 53 bits: exact
  const int k = e - 53 + shift;
  if (k >= 0) mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), k);
  else mpz_tdiv_q_2exp(z.get_mpz_t(), z.get_mpz_t(), -k);  // only drops zero bits, by the choice of s
  return z;
}
}  // namespace

void Scale::cover_coordinate(double v) {
  if (v != 0) s_ = std::max(s_, -lowest_exponent(v));
}
void Scale::cover_squared(double w) {
  if (w != 0) s_ = std::max(s_, (-lowest_exponent(w) + 1) / 2);
}
Z Scale::coordinate(double v) const { return v == 0 ? Z(0) : scaled(v, s_); }
ZVec Scale::point(const Point3& p) const { return {coordinate(p[0]), coordinate(p[1]), coordinate(p[2])}; }
Z Scale::squared(double w) const { return w == 0 ? Z(0) : scaled(w, 2 * s_); }

HPoint at(const ZVec& p) { return {p, 1}; }

// power(x, s_i) = power(x, s_0) is the linear equation
// 2 (p_i - p_0).x = |p_i|^2 - w_i - |p_0|^2 + w_0; three of them, solved by
// Cramer's rule in vector form: x = sum_i b_i (r_j x r_k) / (r_1 . (r_2 x r_3)).
HPoint orthocenter(const Site& a, const Site& b, const Site& c, const Site& d) {
  const Site* s[3] = {&b, &c, &d};
  ZVec r[3];
  Z rhs[3];
  const Z a2 = dot(a.p, a.p) - a.w;
  for (int i = 0; i < 3; ++i) {
    r[i] = Z(2) * (s[i]->p - a.p);
    rhs[i] = dot(s[i]->p, s[i]->p) - s[i]->w - a2;
  }
  const ZVec c12 = cross(r[1], r[2]), c20 = cross(r[2], r[0]), c01 = cross(r[0], r[1]);
  HPoint x{rhs[0] * c12 + rhs[1] * c20 + rhs[2] * c01, dot(r[0], c12)};
  if (sgn(x.w) < 0) x = {Z(-1) * x.x, -x.w};
  return x;
}

Plane power_difference(const Site& p, const Site& q) {
  // |y|^2 - 2 y.p + |p|^2 - w_p - (|y|^2 - 2 y.q + |q|^2 - w_q)
  return {Z(2) * (q.p - p.p), (dot(q.p, q.p) - q.w) - (dot(p.p, p.p) - p.w)};
}

Piece triangle_piece(const ZVec& a, const ZVec& b, const ZVec& c) {
  Piece t;
  const ZVec n = cross(b - a, c - a);
  t.support = {n, dot(n, a)};
  if (sgn(n[0]) == 0 && sgn(n[1]) == 0 && sgn(n[2]) == 0) return t;
  // In-plane normals of the edges, pointing inward: (n x (b - a)).(c - a) = |n|^2 > 0.
  const ZVec* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    const ZVec m = cross(n, *v[(i + 1) % 3] - *v[i]);
    t.sides.push_back({m, dot(m, *v[i])});
  }
  return t;
}

bool feasible_on_unit_interval(const std::vector<std::array<Z, 2>>& constraints) {
  mpq_class lo = 0, hi = 1;
  for (const auto& [a, b] : constraints) {
    const int s = sgn(b);
    if (s == 0) {
      if (sgn(a) < 0) return false;
      continue;
    }
    mpq_class t(-a, b);  // a + t b >= 0 is t >= t (b > 0) or t <= t (b < 0)
    t.canonicalize();
    if (s > 0 && t > lo) lo = t;
    if (s < 0 && t < hi) hi = t;
  }
  return lo <= hi;
}

bool on_piece(const HPoint& x, const Piece& piece) {
  if (piece.sides.empty()) return true;  // no area: treated as touching wherever its box is met
  if (sgn(piece.support.value(x)) != 0) return false;
  for (const auto& e : piece.sides)
    if (sgn(e.value(x)) < 0) return false;
  return true;
}

Meet segment_meets_piece(const HPoint& p, const HPoint& q, const Piece& piece) {
  const Z fp = piece.support.value(p), fq = piece.support.value(q);
  const int sp = sgn(fp), sq = sgn(fq);
  if (sp * sq > 0) return Meet::No;  // both ends strictly on one side
  if (sp == 0 && sq == 0) {
    // In the plane: the points (1 - t) p + t q (homogeneous, t in [0, 1]) cut by every side.
    std::vector<std::array<Z, 2>> cs;
    for (const auto& e : piece.sides) {
      const Z ep = e.value(p);
      cs.push_back({ep, e.value(q) - ep});
    }
    return feasible_on_unit_interval(cs) ? Meet::Touch : Meet::No;
  }
  // The one crossing point: fq p - fp q has support value fq fp - fp fq = 0.
  HPoint x{fq * p.x - fp * q.x, fq * p.w - fp * q.w};
  if (sgn(x.w) < 0) x = {Z(-1) * x.x, -x.w};
  bool inside = !piece.sides.empty();
  for (const auto& e : piece.sides) {
    const int s = sgn(e.value(x));
    if (s < 0) return Meet::No;
    inside = inside && s > 0;
  }
  return inside && sp != 0 && sq != 0 ? Meet::Yes : Meet::Touch;
}

}  // namespace delpsc::oracle
