#include "psc/psc.h"

#include <algorithm>
#include <cmath>

namespace delpsc {

std::string element_name(Stratum stratum, int id) {
  static const char* const kNames[] = {"corner", "curve", "patch", "volume"};
  return std::string(kNames[static_cast<int>(stratum)]) + ":" + std::to_string(id);
}

double Box3::diagonal() const {
  const double dx = max[0] - min[0], dy = max[1] - min[1], dz = max[2] - min[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

Box3 bounding_box(const std::vector<Point3>& points) {
  Box3 box;
  if (points.empty()) return box;
  box.min = box.max = points.front();
  for (const Point3& p : points)
    for (int k = 0; k < 3; ++k) {
      box.min[k] = std::min(box.min[k], p[k]);
      box.max[k] = std::max(box.max[k], p[k]);
    }
  return box;
}

}  // namespace delpsc
