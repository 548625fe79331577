// Exact mesh-check predicates (mesh_predicates.h). Each is written once as a
// template over the number type: Interval_nt, whose comparisons throw when
// uncertain, then Exact_rational.
#include "verify/mesh_predicates.h"

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

namespace delpsc {
namespace {

using I = CGAL::Interval_nt<false>;
using Q = CGAL::Exact_rational;

template <typename N>
struct V3 {
  N x, y, z;
};
template <typename N>
V3<N> diff(const Point3& a, const Point3& b) {  // a - b
  return {N(a[0]) - N(b[0]), N(a[1]) - N(b[1]), N(a[2]) - N(b[2])};
}
template <typename N>
N dot(const V3<N>& u, const V3<N>& v) {
  return u.x * v.x + u.y * v.y + u.z * v.z;
}
template <typename N>
V3<N> cross(const V3<N>& u, const V3<N>& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}

template <typename N>
int orientation(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const N det = dot(cross(diff<N>(b, a), diff<N>(c, a)), diff<N>(d, a));
  return det > N(0) ? 1 : (det < N(0) ? -1 : 0);
}

// |p - a|^2 |b - a|^2 - ((p - a).(b - a))^2 <= tol^2 |b - a|^2 where the
// projection falls inside ab, else the nearer end.
template <typename N>
bool near_segment(const Point3& p, const Point3& a, const Point3& b, const N& tol2) {
  const V3<N> u = diff<N>(b, a), w = diff<N>(p, a);
  const N uu = dot(u, u), uw = dot(u, w);
  if (uw <= N(0) || uu == N(0)) return dot(w, w) <= tol2;
  if (uw >= uu) {
    const V3<N> e = diff<N>(p, b);
    return dot(e, e) <= tol2;
  }
  return dot(w, w) * uu - uw * uw <= tol2 * uu;
}

// Inside the triangle's prism: distance to the plane; else to the nearest edge.
template <typename N>
bool near_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c, const N& tol2) {
  const V3<N> n = cross(diff<N>(b, a), diff<N>(c, a));
  const N nn = dot(n, n);
  if (nn > N(0)) {
    const bool inside = dot(cross(diff<N>(b, a), diff<N>(p, a)), n) >= N(0) &&
                        dot(cross(diff<N>(c, b), diff<N>(p, b)), n) >= N(0) &&
                        dot(cross(diff<N>(a, c), diff<N>(p, c)), n) >= N(0);
    if (inside) {
      const N h = dot(n, diff<N>(p, a));
      return h * h <= tol2 * nn;
    }
  }
  return near_segment<N>(p, a, b, tol2) || near_segment<N>(p, b, c, tol2) || near_segment<N>(p, c, a, tol2);
}

// Runs f<I>; when an interval comparison is uncertain, f<Q>. R is the
// answer's type: converting an uncertain answer to it throws inside the try.
template <typename R, typename F>
R filtered(F f) {
  try {
    CGAL::Protect_FPU_rounding<true> guard;
    return static_cast<R>(f(I()));
  } catch (const CGAL::Uncertain_conversion_exception&) {
  }
  return static_cast<R>(f(Q()));
}

}  // namespace

int orientation_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  return filtered<int>([&](auto n) { return orientation<decltype(n)>(a, b, c, d); });
}

int normals_agree_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d, const Point3& e,
                       const Point3& f) {
  return filtered<int>([&](auto n) {
    using N = decltype(n);
    const N s = dot(cross(diff<N>(b, a), diff<N>(c, a)), cross(diff<N>(e, d), diff<N>(f, d)));
    return s > N(0) ? 1 : (s < N(0) ? -1 : 0);
  });
}

int enclosed_volume_sign(const std::vector<Point3>& points, const std::vector<std::array<int, 3>>& triangles) {
  return filtered<int>([&](auto n) {
    using N = decltype(n);
    N sum(0);
    const Point3 origin{0, 0, 0};
    for (const auto& t : triangles)
      sum += dot(diff<N>(points[t[0]], origin), cross(diff<N>(points[t[1]], origin), diff<N>(points[t[2]], origin)));
    return sum > N(0) ? 1 : (sum < N(0) ? -1 : 0);
  });
}

bool within_distance_of_point(const Point3& p, const Point3& q, double tol) {
  return filtered<bool>([&](auto n) {
    using N = decltype(n);
    const V3<N> w = diff<N>(p, q);
    return dot(w, w) <= N(tol) * N(tol);
  });
}

bool within_distance_of_segment(const Point3& p, const Point3& a, const Point3& b, double tol) {
  return filtered<bool>([&](auto n) {
    using N = decltype(n);
    return near_segment<N>(p, a, b, N(tol) * N(tol));
  });
}

bool within_distance_of_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c, double tol) {
  return filtered<bool>([&](auto n) {
    using N = decltype(n);
    return near_triangle<N>(p, a, b, c, N(tol) * N(tol));
  });
}

}  // namespace delpsc
