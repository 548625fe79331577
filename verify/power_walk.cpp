// Exact power-diagram walk steps. The power difference of sites u and c at x,
//   D_u(x) = (|u|^2 - w_u) - (|c|^2 - w_c) - 2 x.(u - c),
// is affine in x, so along a->b it is D_u(a) + t (D_u(b) - D_u(a)). While the
// segment is in c's cell every D_u >= 0; it leaves through u's bisector where
// D_u turns negative, at t_u = D_u(a) / (D_u(a) - D_u(b)) for the u with
// D_u(b) < 0. The smallest t_u wins: t_u < t_v iff D_v(a) D_u(b) < D_u(a) D_v(b)
// (both denominators are positive). Every sign is taken in interval
// arithmetic and, when the interval holds 0, again in exact rationals.
#include "verify/power_walk.h"

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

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

}  // namespace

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
