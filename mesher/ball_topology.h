// Protection property 3(b) of the seed paper (section 3) for one ball
// B = B(c, R) around a protecting-ball center c: B meets the curve through c
// in a single open curve, and every patch incident to c in a topological
// disk. Exact combinatorics on the input's triangles and polylines, plain
// geometry (no CGAL): the open ball meets each open cell (triangle, edge,
// vertex) in a convex set or not at all, so the interior of a patch's part
// inside B is a union of open cells whose Euler characteristic (with compact
// support) is F - E + V over the interior cells B meets.
#pragma once

#include <vector>

#include "mesher/patch_boxes.h"
#include "psc/psc.h"

namespace delpsc::mesher {

class BallTopology {
 public:
  explicit BallTopology(const Psc& psc) : psc_(psc), boxes_(psc) {}

  // The patch's interior points inside the open ball B(c, R) (its boundary,
  // the edges of one triangle, left out) form an open disk: connected, Euler
  // characteristic 1, so B meets the patch in a disk. An annulus (the ball
  // reaches round a hole the patch's boundary runs round), two pieces, or a
  // handle fail. True when the ball misses the patch.
  bool patch_is_disk(int patch, const Point3& c, double R) const;

  // The curve meets B(c, R) in a single open arc (not a closed curve, not
  // two pieces). True when the ball misses the curve.
  bool curve_is_arc(int curve, const Point3& c, double R) const;

  const PatchBoxes& boxes() const { return boxes_; }

 private:
  const Psc& psc_;
  PatchBoxes boxes_;
};

// Distances from a point to a closed segment and a closed triangle.
double point_segment_distance(const Point3& p, const Point3& a, const Point3& b);
double point_triangle_distance(const Point3& p, const Point3& a, const Point3& b, const Point3& c);

}  // namespace delpsc::mesher
