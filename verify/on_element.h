// Where a mesh point lies, decided exactly (the vertices check and the point
// dimensions): "on an element" means at Euclidean distance at most ctx.tol
// (the double options.tolerance_rel * diagonal) from its piecewise-linear
// input geometry. The AABB trees' floating distance decides when it is
// farther than kBand diagonals from tol; otherwise the exact predicates of
// mesh_predicates.h decide over every segment or triangle of the element.
#pragma once

#include "verify/context.h"

namespace delpsc {

// The band around tol within which the floating distance is not trusted.
constexpr double kBand = 1e-9;  // diagonals

bool on_corner(const VerifyContext& ctx, int corner, const Point3& p);
bool on_curve(const VerifyContext& ctx, int curve, const Point3& p, double floating_distance);
bool on_patch(const VerifyContext& ctx, int patch, const Point3& p, double floating_distance);

// Whether p lies on some patch, curve or corner (the lowest element it lies on
// gives a point's dimension).
bool on_some_patch(const VerifyContext& ctx, const Point3& p);
bool on_some_curve(const VerifyContext& ctx, const Point3& p);
bool on_some_corner(const VerifyContext& ctx, const Point3& p);

// Whether p lies in the closed volume: on one of its boundary patches, or
// inside by the exact parity of the crossings of a segment from p to a point
// outside the bounding box with the boundary. +1 inside, -1 outside, 0 when
// every probe direction passes exactly through an edge or a vertex of the
// boundary (undecided).
int in_volume_exact(const VerifyContext& ctx, int volume, const Point3& p);

}  // namespace delpsc
