#include "mesher/apex_sizing.h"

#include <algorithm>
#include <cmath>

#include "mesher/polyline.h"

namespace delpsc::mesher {

std::vector<Apex> find_apexes(const Psc& psc, const Incidences& inc, double kappa) {
  std::vector<Apex> out;
  for (size_t k = 0; k < psc.corners.size(); ++k) {
    if (!inc.corner_curves[k].empty()) continue;
    const int c = psc.corners[k];
    const Point3& a = psc.vertices[c];
    // Unit directions of the input edges leaving the apex.
    std::vector<Point3> dirs;
    for (const Patch& patch : psc.patches)
      for (const auto& t : patch.triangles)
        for (int i = 0; i < 3; ++i) {
          if (t[i] != c) continue;
          for (int j : {t[(i + 1) % 3], t[(i + 2) % 3]}) {
            const Point3& b = psc.vertices[j];
            const double len = distance(a, b);
            if (len > 0) dirs.push_back({(b[0] - a[0]) / len, (b[1] - a[1]) / len, (b[2] - a[2]) / len});
          }
        }
    if (dirs.empty()) continue;
    Point3 axis{0, 0, 0};
    for (const Point3& u : dirs)
      for (int d = 0; d < 3; ++d) axis[d] += u[d];
    const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    double sin_alpha = 1;
    if (n > 1e-6 * static_cast<double>(dirs.size())) {
      double min_angle = M_PI / 2;
      for (const Point3& u : dirs) {
        const double cosine = (u[0] * axis[0] + u[1] * axis[1] + u[2] * axis[2]) / n;
        min_angle = std::min(min_angle, std::acos(std::clamp(cosine, -1.0, 1.0)));
      }
      sin_alpha = std::sin(min_angle);
    }
    out.push_back(Apex{a, kappa * sin_alpha});
  }
  return out;
}

double apex_size_bound(const std::vector<Apex>& apexes, const Point3& x, double lambda) {
  double bound = lambda;
  for (const Apex& a : apexes) bound = std::min(bound, a.slope * distance(x, a.at));
  return bound;
}

}  // namespace delpsc::mesher
