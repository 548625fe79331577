// Local refinement: balls in which the size bound lambda is smaller than
// the global one (`delpsc mesh --certify` adds them where a check failed).
// Plain geometry (no CGAL).
#pragma once

#include <algorithm>
#include <vector>

#include "mesher/delpsc_mesher.h"

namespace delpsc::mesher {

// min(lambda, the lambda of every zone containing x). A point on a zone's
// sphere is in it.
inline double zone_lambda(const std::vector<SizeZone>& zones, const Point3& x, double lambda) {
  for (const SizeZone& z : zones)
    if (z.lambda < lambda) {
      const double dx = x[0] - z.centre[0], dy = x[1] - z.centre[1], dz = x[2] - z.centre[2];
      if (dx * dx + dy * dy + dz * dz <= z.radius * z.radius) lambda = z.lambda;
    }
  return lambda;
}

}  // namespace delpsc::mesher
