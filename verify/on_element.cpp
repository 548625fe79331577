#include "verify/on_element.h"

#include <cmath>

#include "verify/mesh_predicates.h"

namespace delpsc {
namespace {

// +1 when d is certainly beyond tol, -1 certainly within, 0 in the band.
int floating_side(const VerifyContext& ctx, double d) {
  const double band = kBand * ctx.geometry.diagonal();
  if (d > ctx.tol + band) return 1;
  if (d < ctx.tol - band) return -1;
  return 0;
}

}  // namespace

bool on_corner(const VerifyContext& ctx, int corner, const Point3& p) {
  return within_distance_of_point(p, ctx.psc.vertices[ctx.psc.corners[corner]], ctx.tol);
}

bool on_curve(const VerifyContext& ctx, int curve, const Point3& p, double floating_distance) {
  if (const int s = floating_side(ctx, floating_distance); s != 0) return s < 0;
  const Curve& c = ctx.psc.curves[curve];
  const auto& V = ctx.psc.vertices;
  const int n = static_cast<int>(c.vertices.size());
  if (n == 1) return within_distance_of_point(p, V[c.vertices[0]], ctx.tol);
  for (int i = 0; i < c.edge_count(); ++i)
    if (within_distance_of_segment(p, V[c.vertices[i]], V[c.vertices[(i + 1) % n]], ctx.tol)) return true;
  return false;
}

bool on_patch(const VerifyContext& ctx, int patch, const Point3& p, double floating_distance) {
  if (const int s = floating_side(ctx, floating_distance); s != 0) return s < 0;
  const auto& V = ctx.psc.vertices;
  for (const auto& t : ctx.psc.patches[patch].triangles)
    if (within_distance_of_triangle(p, V[t[0]], V[t[1]], V[t[2]], ctx.tol)) return true;
  return false;
}

bool on_some_patch(const VerifyContext& ctx, const Point3& p) {
  const auto [nearest, d] = ctx.geometry.nearest_patch(p);
  if (nearest < 0) return false;
  if (const int s = floating_side(ctx, d); s != 0) return s < 0;
  for (size_t q = 0; q < ctx.psc.patches.size(); ++q)
    if (on_patch(ctx, static_cast<int>(q), p, ctx.geometry.patch_distance(static_cast<int>(q), p))) return true;
  return false;
}

bool on_some_curve(const VerifyContext& ctx, const Point3& p) {
  const auto [nearest, d] = ctx.geometry.nearest_curve(p);
  if (nearest < 0) return false;
  if (const int s = floating_side(ctx, d); s != 0) return s < 0;
  for (size_t c = 0; c < ctx.psc.curves.size(); ++c)
    if (on_curve(ctx, static_cast<int>(c), p, ctx.geometry.curve_distance(static_cast<int>(c), p))) return true;
  return false;
}

bool on_some_corner(const VerifyContext& ctx, const Point3& p) {
  for (size_t k = 0; k < ctx.psc.corners.size(); ++k)
    if (on_corner(ctx, static_cast<int>(k), p)) return true;
  return false;
}

int in_volume_exact(const VerifyContext& ctx, int vol, const Point3& p) {
  const auto& psc = ctx.psc;
  // Farther than tol and two bands from every patch: on none of them (each
  // patch's floating distance is at least this one's, up to rounding).
  const double near = ctx.tol + 2 * kBand * ctx.geometry.diagonal();
  if (const auto [nearest, d] = ctx.geometry.nearest_patch(p); nearest >= 0 && d <= near)
    for (int q : ctx.inc.volume_patches[vol])
      if (psc.patches[q].volumes[0] != psc.patches[q].volumes[1] && on_patch(ctx, q, p, ctx.geometry.patch_distance(q, p)))
        return 1;
  // Generic directions (no symmetry of a box or a grid lines up with them).
  static const double kDirections[][3] = {{0.5773, 0.6123, 0.5402}, {-0.3312, 0.8127, -0.4793}, {0.7071, -0.2236, 0.6708},
                                          {-0.6180, -0.4472, 0.6458}, {0.1234, 0.9512, 0.2828}};
  const Point3& lo = ctx.geometry.box().min;
  const Point3& hi = ctx.geometry.box().max;
  double reach = 2 * ctx.geometry.diagonal() + 1;
  for (int k = 0; k < 3; ++k) reach += std::abs(p[k] - 0.5 * (lo[k] + hi[k]));
  const auto& V = psc.vertices;
  for (const auto& d : kDirections) {
    const Point3 far{p[0] + reach * d[0], p[1] + reach * d[1], p[2] + reach * d[2]};
    int crossings = 0;
    bool degenerate = false;
    for (const auto& hit : ctx.geometry.segment_triangle_hits(p, far)) {
      const auto& sides = psc.patches[hit.patch].volumes;
      if (sides[0] == sides[1] || (sides[0] != vol && sides[1] != vol)) continue;
      const auto& t = psc.patches[hit.patch].triangles[hit.triangle];
      const Point3 &a = V[t[0]], &b = V[t[1]], &c = V[t[2]];
      // Through an edge or a vertex of the triangle, or from its plane: not a clean crossing.
      if (orientation_sign(a, b, c, p) == 0 || orientation_sign(a, b, c, far) == 0 || orientation_sign(p, far, a, b) == 0 ||
          orientation_sign(p, far, b, c) == 0 || orientation_sign(p, far, c, a) == 0) {
        degenerate = true;
        break;
      }
      ++crossings;
    }
    if (!degenerate) return crossings % 2 ? 1 : -1;
  }
  return 0;
}

}  // namespace delpsc
