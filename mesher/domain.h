// The input domain as CGAL sees it: AABB trees over the PSC's triangles
// (carrying patch ids) and curve segments (carrying curve ids), for the
// protection's distance bounds, dual-segment/patch intersections and
// point-in-volume tests. Private header of mesher/*.cpp (through
// mesher/detail/triangulation.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "mesher/protection.h"
#include "mesher/triangle_grid.h"
#include "psc/incidence.h"
#include "psc/psc.h"

namespace delpsc::mesher {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using V3 = K::Vector_3;

inline P3 to_cgal(const Point3& p) { return P3(p[0], p[1], p[2]); }
inline Point3 from_cgal(const P3& p) { return {p.x(), p.y(), p.z()}; }

class Domain final : public SizingOracle {
 public:
  using TriIt = std::vector<K::Triangle_3>::const_iterator;
  using SegIt = std::vector<K::Segment_3>::const_iterator;
  using TriTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, TriIt>>>;
  using SegTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, SegIt>>>;

  Domain(const Psc& psc, const Incidences& inc) : psc_(psc), inc_(inc) {
    for (size_t p = 0; p < psc.patches.size(); ++p)
      for (const auto& t : psc.patches[p].triangles) {
        tris_.emplace_back(to_cgal(psc.vertices[t[0]]), to_cgal(psc.vertices[t[1]]),
                           to_cgal(psc.vertices[t[2]]));
        tri_patch_.push_back(static_cast<int>(p));
      }
    for (size_t c = 0; c < psc.curves.size(); ++c) {
      const Curve& cv = psc.curves[c];
      const int n = static_cast<int>(cv.vertices.size());
      for (int i = 0; i < cv.edge_count(); ++i) {
        segs_.emplace_back(to_cgal(psc.vertices[cv.vertices[i]]),
                           to_cgal(psc.vertices[cv.vertices[(i + 1) % n]]));
        seg_curve_.push_back(static_cast<int>(c));
      }
    }
    tri_tree_.insert(tris_.begin(), tris_.end());
    tri_tree_.build();
    if (!segs_.empty()) {
      seg_tree_.insert(segs_.begin(), segs_.end());
      seg_tree_.build();
    }
  }

  const TriTree& tree() const { return tri_tree_; }

  // Lists the input triangles in a grid of the given cell side (about the
  // length of the segments segment_hits() will see).
  void build_grid(double cell) { grid_.build(tris_, cell); }

  // Where a segment meets the input triangles: (point, triangle) pairs, both
  // ends of a segment-shaped intersection; the AABB tree's answers.
  // Segments whose box spans at most 4096 cells (the long Voronoi edges of
  // a sparse interior included: measured faster than the tree) are tested
  // against the grid's candidates, longer ones (or all of them before
  // build_grid()) go down the tree.
  void segment_hits(const K::Segment_3& s, std::vector<std::pair<P3, int>>& points) const {
    auto add = [&points](const auto& x, int tri) {
      if (!x) return;
      if (const P3* p = boost::get<P3>(&*x)) {
        points.emplace_back(*p, tri);
      } else if (const K::Segment_3* q = boost::get<K::Segment_3>(&*x)) {
        points.emplace_back(q->source(), tri);
        points.emplace_back(q->target(), tri);
      }
    };
    if (!grid_.empty() && grid_.candidates(s, candidates_, 4096)) {
      const K k;
      for (int t : candidates_)
        if (k.do_intersect_3_object()(s, tris_[t])) add(k.intersect_3_object()(s, tris_[t]), t);
      return;
    }
    if (!tri_tree_.do_intersect(s)) return;
    std::vector<TriTree::Intersection_and_primitive_id<K::Segment_3>::Type> hits;
    tri_tree_.all_intersections(s, std::back_inserter(hits));
    for (const auto& h : hits) add(boost::optional<decltype(h.first)>(h.first), tri_index(h.second));
  }
  // Frees the trees and the grid once refinement is over: only triangle()
  // and tri_patch() answer afterwards.
  void release_search_structures() {
    tri_tree_ = TriTree();
    seg_tree_ = SegTree();
    grid_ = TriangleGrid();
    std::vector<int>().swap(candidates_);
  }
  int tri_index(TriIt it) const { return static_cast<int>(it - tris_.begin()); }
  int tri_patch(int tri) const { return tri_patch_[tri]; }
  const K::Triangle_3& triangle(int tri) const { return tris_[tri]; }

  double bound(const Point3& p, const Containing& in, double cap) const override {
    double r = cap;
    const P3 q = to_cgal(p);
    // Elements nearer than cap / 0.33 are the only ones that can lower r.
    const double reach = cap / 0.33;
    const CGAL::Bbox_3 box(p[0] - reach, p[1] - reach, p[2] - reach, p[0] + reach, p[1] + reach,
                           p[2] + reach);
    auto has = [](const std::vector<int>& v, int x) { return std::binary_search(v.begin(), v.end(), x); };
    for (size_t k = 0; k < psc_.corners.size(); ++k) {
      if (has(in.corners, static_cast<int>(k))) continue;
      const Point3& c = psc_.vertices[psc_.corners[k]];
      r = std::min(r, 0.33 * distance(p, c));
    }
    // Triangles whose box meets the query box: from the grid when it is
    // built and the box small enough, else from the tree. Either way the
    // ones missing the box are farther than reach and cannot lower r.
    auto lower = [&](int t) {
      if (has(in.patches, tri_patch_[t])) return;
      r = std::min(r, 0.45 * std::sqrt(CGAL::to_double(CGAL::squared_distance(q, tris_[t]))));
    };
    if (!grid_.empty() && grid_.candidates(box, candidates_, 1000)) {
      for (int t : candidates_) lower(t);
    } else {
      std::vector<TriIt> tris;
      tri_tree_.all_intersected_primitives(box, std::back_inserter(tris));
      for (TriIt t : tris) lower(tri_index(t));
    }
    if (!segs_.empty()) {
      std::vector<SegIt> segs;
      seg_tree_.all_intersected_primitives(box, std::back_inserter(segs));
      for (SegIt s : segs) {
        if (has(in.curves, seg_curve_[s - segs_.begin()])) continue;
        r = std::min(r, 0.45 * std::sqrt(CGAL::to_double(CGAL::squared_distance(q, *s))));
      }
    }
    return r;
  }

  // The volume containing p (-1 for none): the first patch a ray meets, and
  // the side of it p is on. Tries fixed directions until one hits cleanly.
  int volume_of(const P3& p) const {
    static const double dirs[][3] = {{0.5773, 0.5611, 0.5934}, {-0.6123, 0.4987, -0.6134},
                                     {0.1234, -0.9876, 0.0987}, {-0.7071, -0.1, 0.7}};
    for (const auto& d : dirs) {
      const K::Ray_3 ray(p, V3(d[0], d[1], d[2]));
      std::vector<TriTree::Intersection_and_primitive_id<K::Ray_3>::Type> hits;
      tri_tree_.all_intersections(ray, std::back_inserter(hits));
      if (hits.empty()) return -1;
      double best = 1e300, second = 1e300;
      int best_tri = -1;
      bool clean = true;
      for (const auto& h : hits) {
        const P3* x = boost::get<P3>(&h.first);
        if (!x) { clean = false; break; }
        const double t = CGAL::to_double(CGAL::squared_distance(p, *x));
        if (t < best) second = best, best = t, best_tri = tri_index(h.second);
        else if (t < second) second = t;
      }
      if (!clean || best_tri < 0) continue;
      // Two hits at (nearly) the same place: an edge or vertex of the input.
      if (second < 1e300 && std::sqrt(second) - std::sqrt(best) < 1e-9 * (1 + std::sqrt(best))) continue;
      const K::Triangle_3& t = tris_[best_tri];
      const V3 n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
      const double dot = CGAL::to_double(n * ray.to_vector());
      const auto& vols = psc_.patches[tri_patch_[best_tri]].volumes;
      if (dot == 0) continue;
      return dot < 0 ? vols[0] : vols[1];
    }
    return -1;
  }

 private:
  const Psc& psc_;
  const Incidences& inc_;
  std::vector<K::Triangle_3> tris_;
  std::vector<int> tri_patch_;
  std::vector<K::Segment_3> segs_;
  std::vector<int> seg_curve_;
  TriTree tri_tree_;
  SegTree seg_tree_;
  TriangleGrid grid_;
  mutable std::vector<int> candidates_;  // scratch of segment_hits()
};

}  // namespace delpsc::mesher
