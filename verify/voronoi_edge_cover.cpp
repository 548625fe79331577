// The Voronoi line of p, q, r is {C + t n}: C its point nearest the domain's
// centre (an enclosure from power_predicates), n = (q - p) x (r - p). Along
// it the power difference to p and an apex s,
//   D(y) = 2 (y - p).(s - p) - |s - p|^2 + w_s - w_p,
// is affine: D(C + t n) = D(C) + 2 t n.(s - p), so the orthocenter with s is
// at t = -D(C) / (2 n.(s - p)), and the edge is where D <= 0 for both apices
// (the apices are no nearer in power than p). Everything is taken in interval
// arithmetic: a parameter range that holds the exact one, cut to where the
// line can be in the domain, then boxes around the interval points at the
// pieces' ends. A piece of the exact edge is the segment between two exact
// line points, which lie in those boxes, so it lies in their hull.
#include "verify/voronoi_edge_cover.h"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>

namespace delpsc {
namespace {

using I = CGAL::Interval_nt<false>;
using IV = std::array<I, 3>;

IV diff(const PowerSite& u, const PowerSite& p) { return {I(u.x) - I(p.x), I(u.y) - I(p.y), I(u.z) - I(p.z)}; }
I dot(const IV& a, const IV& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
IV cross(const IV& a, const IV& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
bool holds_zero(const I& v) { return v.inf() <= 0 && v.sup() >= 0; }

// The line and the parameter range [lo, hi] holding the edge's part in the domain.
struct LineRange {
  IV C, n;
  double lo = 0, hi = -1;  // empty when lo > hi
};

// The half-line of t where D_s(C + t n) <= 0, intersected into [lo, hi].
void keep_nearer_side(const PowerSite& p, const PowerSite& s, LineRange& l) {
  const IV u = diff(s, p);
  const IV y{l.C[0] - I(p.x), l.C[1] - I(p.y), l.C[2] - I(p.z)};
  const I dc = I(2) * dot(y, u) - dot(u, u) + I(s.w) - I(p.w);
  const I slope = I(2) * dot(l.n, u);
  if (holds_zero(slope)) return;  // no bound this side can be certain of
  const I t = -dc / slope;
  if (slope.inf() > 0)
    l.hi = std::min(l.hi, t.sup());
  else
    l.lo = std::max(l.lo, t.inf());
}

// The line's parameters that can be in the domain. The domain lies in the
// ball B(m, reach) around its rounded centre m, and
// |C + t n - m| >= |t| |n| - |C - m|, so |t| <= (reach + |C - m|) / |n|.
LineRange line_in_domain(const PowerSite& p, const PowerSite& q, const PowerSite& r, const Box3& domain,
                         const std::array<double, 3>& m, const PointBounds& c) {
  LineRange l;
  IV half, shift;
  for (int k = 0; k < 3; ++k) {
    half[k] = (I(domain.max[k]) - I(domain.min[k])) / I(2);
    shift[k] = (I(domain.min[k]) + I(domain.max[k])) / I(2) - I(m[k]);
  }
  for (int k = 0; k < 3; ++k) l.C[k] = I(c.lo[k], c.hi[k]);
  l.n = cross(diff(q, p), diff(r, p));
  const IV off{l.C[0] - I(m[0]), l.C[1] - I(m[1]), l.C[2] - I(m[2])};
  const I reach = CGAL::sqrt(dot(half, half)) + CGAL::sqrt(dot(shift, shift)), gap = CGAL::sqrt(dot(off, off));
  if (gap.inf() > reach.sup()) return l;  // C is the line's point nearest m: the line misses the ball
  const I n_len = CGAL::sqrt(dot(l.n, l.n));
  if (!(n_len.inf() > 0)) {
    l.lo = -HUGE_VAL, l.hi = HUGE_VAL;
    return l;
  }
  const I t_max = (reach + gap) / n_len;
  l.lo = -t_max.sup(), l.hi = t_max.sup();
  return l;
}

Box3 point_box(const LineRange& l, double t) {
  Box3 b;
  for (int k = 0; k < 3; ++k) {
    const I x = l.C[k] + I(t) * l.n[k];
    b.min[k] = x.inf(), b.max[k] = x.sup();
  }
  return b;
}

}  // namespace

std::vector<Box3> voronoi_edge_cover(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s0,
                                     const PowerSite* s1, const Box3& domain, double piece) {
  std::array<double, 3> m;
  for (int k = 0; k < 3; ++k) m[k] = 0.5 * (domain.min[k] + domain.max[k]);
  const PointBounds c = voronoi_line_point_bounds(p, q, r, m);  // exact inside: before the rounding mode changes
  CGAL::Protect_FPU_rounding<true> guard;
  LineRange l = line_in_domain(p, q, r, domain, m, c);
  keep_nearer_side(p, s0, l);
  if (s1) keep_nearer_side(p, *s1, l);
  std::vector<Box3> boxes;
  if (!(l.lo <= l.hi) || !std::isfinite(l.lo) || !std::isfinite(l.hi)) {
    if (l.lo <= l.hi) boxes.push_back(domain);  // n not certain: the whole domain
    return boxes;
  }
  const double length = (I(l.hi) - I(l.lo)).sup() * CGAL::sqrt(dot(l.n, l.n)).sup();
  const int pieces = std::clamp(static_cast<int>(std::ceil(length / piece)), 1, kMaxPieces);
  Box3 prev = point_box(l, l.lo);
  for (int i = 1; i <= pieces; ++i) {
    const double t = i == pieces ? l.hi : l.lo + (l.hi - l.lo) * (static_cast<double>(i) / pieces);
    const Box3 next = point_box(l, t);
    Box3 b;
    bool empty = false;
    for (int k = 0; k < 3; ++k) {
      b.min[k] = std::max(std::min(prev.min[k], next.min[k]), domain.min[k]);
      b.max[k] = std::min(std::max(prev.max[k], next.max[k]), domain.max[k]);
      empty |= b.min[k] > b.max[k];
    }
    if (!empty) boxes.push_back(b);
    prev = next;
  }
  return boxes;
}

}  // namespace delpsc
