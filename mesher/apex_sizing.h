// Sizing near cone apexes. A corner no curve passes through (the apex of a
// cone, a pinch point) sits in a patch that narrows to it: at distance d the
// patch is a tube about d * sin(alpha) across, alpha the apex's half angle,
// so its local feature size falls to zero there and no single lambda samples
// it (one Voronoi cell wraps around the tube, no Voronoi edge meets it, and
// the apex is left out of the patch mesh). Near an apex, size(t, sigma) is
// bounded by kappa * sin(alpha) * d instead of lambda: a normal-variation
// bound that shrinks with d. Plain geometry (no CGAL).
#pragma once

#include <vector>

#include "psc/incidence.h"
#include "psc/psc.h"

namespace delpsc::mesher {

struct Apex {
  Point3 at{0, 0, 0};
  double slope = 1;  // kappa * sin(alpha): the size bound per unit distance
};

// Triangles spanning the tube per ring of the apex sizing are about
// 1 / kappa wide around its circumference in units of its radius.
inline constexpr double kApexKappa = 0.5;

// The corners with no incident curve, each with its half angle: the
// smallest angle between the apex's input edges and their mean direction
// (90 degrees when the edges around it are flat, mean direction ~0).
std::vector<Apex> find_apexes(const Psc& psc, const Incidences& inc, double kappa = kApexKappa);

// min(lambda, slope * |x - at|) over the apexes.
double apex_size_bound(const std::vector<Apex>& apexes, const Point3& x, double lambda);

}  // namespace delpsc::mesher
