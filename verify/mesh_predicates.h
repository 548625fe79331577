// Exact predicates of the mesh checks (vertices, manifold, boundary, topology,
// assign_labels): doubles in, exact answers out. Interval arithmetic first,
// exact rationals (GMP through CGAL) when the interval cannot decide, as
// power_predicates.h does for tbp. No CGAL types here.
#pragma once

#include "psc/psc.h"

namespace delpsc {

// Sign (+1, 0, -1) of det[b - a, c - a, d - a], exactly: +1 when d lies on the
// side of plane (a, b, c) that its right-hand normal points to (the sign of
// psc/geometry.h's orient3d, without its rounding).
int orientation_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

// Whether the Euclidean distance from p to the point q, the segment ab or the
// triangle abc is at most tol, exactly (tol is the double given; a
// degenerate segment or triangle is the set of its points).
bool within_distance_of_point(const Point3& p, const Point3& q, double tol);
bool within_distance_of_segment(const Point3& p, const Point3& a, const Point3& b, double tol);
bool within_distance_of_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c, double tol);

}  // namespace delpsc

namespace delpsc {

// Sign of n1 . n2, exactly, where n1 = (b - a) x (c - a) and n2 = (e - d) x (f - d):
// +1 when the two triangles' right-hand normals point to the same side.
int normals_agree_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d, const Point3& e,
                       const Point3& f);

}  // namespace delpsc

#include <array>
#include <vector>

namespace delpsc {

// Sign of the signed volume enclosed by the triangles (sum of a . (b x c)
// over them, each (a, b, c) a triangle of vertex indices into points),
// exactly: +1 when a closed surface's right-hand normals point outward.
int enclosed_volume_sign(const std::vector<Point3>& points, const std::vector<std::array<int, 3>>& triangles);

}  // namespace delpsc
