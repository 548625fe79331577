// Geometric queries on the piecewise-linear input (and on any triangle set):
// distances, closest points, point-in-volume, and segment/ray crossings. The
// CGAL AABB trees live in input_geometry.cpp; this header shows plain types.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "psc/psc.h"

namespace delpsc {

// Distance queries against one triangle set (an AABB tree inside).
class TriangleSetDistance {
 public:
  // Precondition: indices in range. An empty set answers +infinity.
  TriangleSetDistance(const std::vector<Point3>& points, const std::vector<std::array<int, 3>>& triangles);
  ~TriangleSetDistance();
  TriangleSetDistance(TriangleSetDistance&&) noexcept;
  double distance(const Point3& p) const;
  Point3 closest(const Point3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A crossing of a segment or ray with an input triangle of `patch`, at
// parameter t along the query (0 at its source; a segment ends at 1).
struct PatchHit {
  int patch;
  double t;
  Point3 x;
};

// A crossing of a segment or ray with one input triangle (not merged with
// its neighbours where the query passes through a shared edge or vertex):
// `triangle` indexes psc.patches[patch].triangles.
struct TriangleHit {
  int patch;
  int triangle;
  double t;
};

class InputGeometry {
 public:
  // Precondition: psc passed validate().
  explicit InputGeometry(const Psc& psc);
  ~InputGeometry();

  double diagonal() const { return diagonal_; }
  // The input vertices' bounding box.
  const Box3& box() const { return box_; }
  double patch_distance(int patch, const Point3& p) const;
  Point3 patch_closest(int patch, const Point3& p) const;
  double curve_distance(int curve, const Point3& p) const;
  // Arc length from the curve's first vertex to the closest point of the curve.
  double curve_parameter(int curve, const Point3& p) const;
  double curve_length(int curve) const;
  // The patch nearest to p (-1 when there are none) and its distance.
  std::pair<int, double> nearest_patch(const Point3& p) const;
  // The curve nearest to p (-1 when there are none) and its distance.
  std::pair<int, double> nearest_curve(const Point3& p) const;
  // True when p lies in the closed volume: within tol of its boundary, or
  // inside by ray parity (majority of three generic directions).
  bool in_volume(int volume, const Point3& p, double tol) const;
  // The first volume containing p in its interior by ray parity, or -1.
  int volume_containing(const Point3& p) const;
  // Every input triangle the query meets (filtered exact do_intersect on the
  // query as given), sorted by t then (patch, triangle); degenerate input
  // triangles are never reported.
  std::vector<TriangleHit> segment_triangle_hits(const Point3& a, const Point3& b) const;
  // Appends every proper input triangle meeting the closed box (exact) as
  // its global index: the triangles of patch 0, then of patch 1, ...
  void triangles_meeting_box(const Box3& b, std::vector<int>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double diagonal_ = 0;
  Box3 box_;
};

}  // namespace delpsc
