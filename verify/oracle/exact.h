// Exact integer geometry for the oracle (GMP's mpz_class; no filter, no
// CGAL). Every input double becomes an integer once all coordinates are
// multiplied by one power of two 2^s and all squared radii by 2^2s: that
// scales the whole power diagram and changes no sign. The points the oracle
// constructs (orthocenters, crossings) are homogeneous, (x, w) standing for
// x / w with w > 0, so no division and no gcd is ever needed.
#pragma once

#include <array>
#include <vector>

#include <gmpxx.h>

#include "psc/psc.h"

namespace delpsc::oracle {

using Z = mpz_class;
using ZVec = std::array<Z, 3>;

ZVec operator-(const ZVec& a, const ZVec& b);
ZVec operator+(const ZVec& a, const ZVec& b);
ZVec operator*(const Z& s, const ZVec& a);
Z dot(const ZVec& a, const ZVec& b);
ZVec cross(const ZVec& a, const ZVec& b);

// The power of two that makes every given double an integer.
class Scale {
 public:
  void cover_coordinate(double v);  // v * 2^s must be an integer
  void cover_squared(double w);     // w * 2^2s must be an integer
  int exponent() const { return s_; }
  Z coordinate(double v) const;     // v * 2^s
  ZVec point(const Point3& p) const;
  Z squared(double w) const;        // w * 2^2s

 private:
  int s_ = 0;
};

// x / w with w > 0.
struct HPoint {
  ZVec x;
  Z w = 1;
};
HPoint at(const ZVec& p);

// A weighted site: power(y) = |y - p|^2 - w, with w the squared ball radius.
struct Site {
  ZVec p;
  Z w;
};

// The point of equal power to four affinely independent sites.
HPoint orthocenter(const Site& a, const Site& b, const Site& c, const Site& d);

// An affine function y -> n.y - c: a plane, or the half-space where it is >= 0.
struct Plane {
  ZVec n;
  Z c;
  // The function's value at x times x.w > 0: its sign is the true sign.
  Z value(const HPoint& x) const { return dot(n, x.x) - c * x.w; }
};

// power(y, p) - power(y, q), an affine function of y (the bisector plane of p, q).
Plane power_difference(const Site& p, const Site& q);

// A convex piece of a plane: the points of `support` where every side is >= 0
// (a triangle: its plane and three edges; a Voronoi facet: its bisector and
// the half-spaces of the other sites).
struct Piece {
  Plane support;
  std::vector<Plane> sides;
};
// The triangle abc as a piece; its sides are empty when it has no area.
Piece triangle_piece(const ZVec& a, const ZVec& b, const ZVec& c);

// How a closed segment meets a closed piece: not at all, transversally (a
// point inside the segment crosses the piece's relative interior), or only at
// a position general position excludes (an end on the piece, a crossing on
// its boundary, the segment lying in its plane). `Touch` is never guessed
// away: the oracle reports such pairs as undecided.
enum class Meet { No, Yes, Touch };

Meet segment_meets_piece(const HPoint& p, const HPoint& q, const Piece& piece);
// Whether x lies on the closed piece.
bool on_piece(const HPoint& x, const Piece& piece);

// Whether some t in [0, 1] satisfies every a_i + t b_i >= 0 (a segment
// clipped by half-spaces).
bool feasible_on_unit_interval(const std::vector<std::array<Z, 2>>& constraints);

}  // namespace delpsc::oracle
