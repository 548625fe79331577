#include "mesher/polyline.h"

#include <algorithm>
#include <cmath>

namespace delpsc::mesher {

double distance(const Point3& a, const Point3& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

Polyline::Polyline(const Psc& psc, const Curve& curve) : closed_(curve.closed) {
  for (int v : curve.vertices) points_.push_back(psc.vertices[v]);
  if (closed_ && !points_.empty()) points_.push_back(points_.front());
  cumulative_.assign(points_.size(), 0.0);
  for (size_t i = 1; i < points_.size(); ++i)
    cumulative_[i] = cumulative_[i - 1] + distance(points_[i - 1], points_[i]);
  if (cumulative_.empty()) cumulative_.push_back(0.0);
}

Point3 Polyline::at(double s) const {
  const double len = length();
  if (closed_ && len > 0) {
    s = std::fmod(s, len);
    if (s < 0) s += len;
  }
  s = std::clamp(s, 0.0, len);
  if (points_.size() < 2) return points_.empty() ? Point3{0, 0, 0} : points_[0];
  // The segment [arc[i], arc[i+1]] holding s (binary search: arc is sorted).
  size_t i = std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin();
  i = std::clamp<size_t>(i, 1, points_.size() - 1) - 1;
  const double seg = cumulative_[i + 1] - cumulative_[i];
  const double t = seg > 0 ? (s - cumulative_[i]) / seg : 0.0;
  const Point3& a = points_[i];
  const Point3& b = points_[i + 1];
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

}  // namespace delpsc::mesher
