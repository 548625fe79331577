// Exact decisions for walking a segment through a power diagram: which
// bisector of the current site a segment leaves the current cell through.
// Plain doubles in, signs out; interval arithmetic first, exact rationals
// (GMP through CGAL) when the interval cannot decide. No CGAL types here.
#pragma once

#include <array>
#include <vector>

namespace delpsc {

// A weighted site: position and weight (the squared radius, as the power
// diagram uses it).
struct PowerSite {
  double x, y, z, w;
};

// One step of the walk along segment a->b. Precondition: some point of the
// segment lies in cur's (closed) power cell, and `others` holds cur's
// neighbours in the regular triangulation (so the cell is cut out by their
// bisectors). Returns the index into `others` of the site whose bisector
// the segment crosses first on leaving cur's cell, i.e. the cell it enters
// next, or -1 when b lies in cur's cell. Every sign is exact. Ties (the
// segment passes exactly through a Voronoi edge or vertex) go to the lowest
// index and are counted in *ties; b exactly on a bisector counts as inside.
int power_walk_step(const PowerSite& cur, const std::vector<PowerSite>& others, const std::array<double, 3>& a,
                    const std::array<double, 3>& b, int* ties);

}  // namespace delpsc
