// Boxes certain to cover a Voronoi edge: where tbp looks for the input
// triangles an edge may cross. Every crossing is then decided by the exact
// predicate (power_predicates.h) on the triangles meeting these boxes, so no
// crossing can be missed by rounding.
#pragma once

#include <vector>

#include "psc/psc.h"
#include "verify/power_predicates.h"

namespace delpsc {

// Boxes whose union holds every point of `domain` on the exact Voronoi edge
// of sites p, q, r: the segment between their orthocenters with s0 and with
// s1, or without s1 the ray from the first away from s0. Each box is an
// outward-rounded interval enclosure of a piece of the edge about `piece`
// long or shorter (at most kMaxPieces pieces). Empty when the edge misses
// the domain. Precondition: the centres of p, q, r are not collinear.
constexpr int kMaxPieces = 128;
std::vector<Box3> voronoi_edge_cover(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s0,
                                     const PowerSite* s1, const Box3& domain, double piece);

}  // namespace delpsc
