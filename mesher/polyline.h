// A curve of the PSC as an arc-length parametrised polyline (no CGAL).
#pragma once

#include <vector>

#include "psc/psc.h"

namespace delpsc::mesher {

class Polyline {
 public:
  Polyline(const Psc& psc, const Curve& curve);
  double length() const { return cumulative_.back(); }
  bool closed() const { return closed_; }
  // The point at arc length s (clamped to [0, length], wrapped when closed).
  Point3 at(double s) const;
  // The polyline's vertices and their arc lengths (closed: first repeated last).
  const std::vector<Point3>& points() const { return points_; }
  const std::vector<double>& arc() const { return cumulative_; }

 private:
  std::vector<Point3> points_;
  std::vector<double> cumulative_;
  bool closed_ = false;
};

double distance(const Point3& a, const Point3& b);

}  // namespace delpsc::mesher
