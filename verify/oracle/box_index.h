// Axis-aligned boxes, rounded outward, and a sweep over them: the oracle's
// only prefilter. A pair is skipped only when the closed boxes are disjoint,
// which the exact sets then are too.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "verify/oracle/exact.h"

namespace delpsc::oracle {

struct Box {
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  void add(const Point3& p) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  // The point x / (w 2^s): mpq's get_d rounds toward zero, so one step out
  // each way (and one more after the exact but possibly underflowing ldexp)
  // contains it; a coordinate too large for a double opens the box on that axis.
  void add(const HPoint& p, int s) {
    const double inf = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      mpq_class q(p.x[k], p.w);
      q.canonicalize();
      const double d = q.get_d();
      if (!std::isfinite(d) || std::fabs(d) > 1e300) {
        lo[k] = -inf, hi[k] = inf;
        continue;
      }
      lo[k] = std::min(lo[k], std::nextafter(std::ldexp(std::nextafter(d, -inf), -s), -inf));
      hi[k] = std::max(hi[k], std::nextafter(std::ldexp(std::nextafter(d, inf), -s), inf));
    }
  }
  void add(const Box& b) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], b.lo[k]), hi[k] = std::max(hi[k], b.hi[k]);
  }
  bool overlaps(const Box& b) const {
    for (int k = 0; k < 3; ++k)
      if (hi[k] < b.lo[k] || b.hi[k] < lo[k]) return false;
    return true;
  }
};

// Boxes sorted by their low x: a query visits only those whose x range can
// reach its own (low x within the widest box's width below the query's).
class BoxIndex {
 public:
  explicit BoxIndex(std::vector<Box> boxes) : boxes_(std::move(boxes)) {
    for (size_t i = 0; i < boxes_.size(); ++i) order_.push_back(static_cast<int>(i));
    std::sort(order_.begin(), order_.end(), [&](int a, int b) { return boxes_[a].lo[0] < boxes_[b].lo[0]; });
    for (const auto& b : boxes_) width_ = std::max(width_, b.hi[0] - b.lo[0]);
    for (int i : order_) sorted_lo_.push_back(boxes_[i].lo[0]);
  }
  // Calls f(i) for every box i overlapping q.
  template <typename F>
  void visit(const Box& q, F&& f) const {
    // The width rounded up, so the bound below errs toward visiting more.
    const double from = q.lo[0] - std::nextafter(width_, std::numeric_limits<double>::infinity());
    auto it = std::lower_bound(sorted_lo_.begin(), sorted_lo_.end(), std::nextafter(from, -std::numeric_limits<double>::infinity()));
    for (size_t k = it - sorted_lo_.begin(); k < order_.size() && sorted_lo_[k] <= q.hi[0]; ++k)
      if (boxes_[order_[k]].overlaps(q)) f(order_[k]);
  }
  const Box& box(int i) const { return boxes_[i]; }

 private:
  std::vector<Box> boxes_;
  std::vector<int> order_;
  std::vector<double> sorted_lo_;
  double width_ = 0;
};

}  // namespace delpsc::oracle
