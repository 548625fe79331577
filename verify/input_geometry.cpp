// CGAL AABB trees over the input: one per patch for distances, one over all
// triangles for crossings. Epick: filtered exact predicates decide whether a
// query meets a triangle; the crossing point itself is constructed in doubles.
#include "verify/input_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace delpsc {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using V3 = K::Vector_3;
using T3 = K::Triangle_3;
using Tris = std::vector<T3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Tris::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using S3 = K::Segment_3;
using Segs = std::vector<S3>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, Segs::const_iterator>>>;

P3 cg(const Point3& p) { return P3(p[0], p[1], p[2]); }
Point3 pl(const P3& p) { return {p.x(), p.y(), p.z()}; }

// The triangles' tree, built once; empty sets answer infinity.
struct TriangleTree {
  Tris tris;
  Tree tree;
  void build() {
    if (tris.empty()) return;
    tree.insert(tris.begin(), tris.end());
    tree.build();
    tree.accelerate_distance_queries();
  }
};

}  // namespace

struct TriangleSetDistance::Impl {
  TriangleTree t;
};

TriangleSetDistance::TriangleSetDistance(const std::vector<Point3>& points,
                                         const std::vector<std::array<int, 3>>& triangles)
    : impl_(std::make_unique<Impl>()) {
  for (const auto& tr : triangles) impl_->t.tris.emplace_back(cg(points[tr[0]]), cg(points[tr[1]]), cg(points[tr[2]]));
  impl_->t.build();
}
TriangleSetDistance::~TriangleSetDistance() = default;
TriangleSetDistance::TriangleSetDistance(TriangleSetDistance&&) noexcept = default;

double TriangleSetDistance::distance(const Point3& p) const {
  if (impl_->t.tris.empty()) return std::numeric_limits<double>::infinity();
  return std::sqrt(impl_->t.tree.squared_distance(cg(p)));
}
Point3 TriangleSetDistance::closest(const Point3& p) const {
  if (impl_->t.tris.empty()) return p;
  return pl(impl_->t.tree.closest_point(cg(p)));
}

// Three fixed, generic (irrational-looking) directions: a ray through a
// triangle edge in one of them is unlikely to do so in the others.
static const V3 kDirs[3] = {V3(0.5773, 0.5812, 0.5731), V3(-0.3127, 0.8711, -0.3789), V3(0.7071, -0.1237, -0.6963)};

struct InputGeometry::Impl {
  const Psc* psc = nullptr;
  std::vector<std::unique_ptr<TriangleTree>> patch_trees;
  TriangleTree all;
  std::vector<int> all_patch;  // patch of each triangle of `all`
  std::vector<int> all_index;  // its index within the patch
  std::vector<int> all_global;  // its index among all patches' triangles (degenerate ones counted)
  std::vector<std::vector<double>> curve_arc;  // cumulative length at each curve vertex (closed: one more)
  // Every curve segment (of positive length), with its curve and index, in
  // curve order: nearest_curve's candidates.
  Segs segs;
  std::vector<std::array<int, 2>> seg_id;
  SegmentTree seg_tree;
  std::vector<int> pointlike_curves;  // with a segment of length zero, or none: always scanned

  // Closest point on segment a-b to p: (squared distance, parameter in [0,1]).
  static std::pair<double, double> seg_closest(const Point3& a, const Point3& b, const Point3& p) {
    double ab[3], ap[3], len2 = 0, dot = 0;
    for (int k = 0; k < 3; ++k) {
      ab[k] = b[k] - a[k];
      ap[k] = p[k] - a[k];
      len2 += ab[k] * ab[k];
      dot += ab[k] * ap[k];
    }
    const double t = len2 > 0 ? std::clamp(dot / len2, 0.0, 1.0) : 0.0;
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double e = a[k] + t * ab[k] - p[k];
      d2 += e * e;
    }
    return {d2, t};
  }
  // (squared distance, arc parameter) of p to curve c.
  std::pair<double, double> curve_closest(int c, const Point3& p) const {
    const Curve& curve = psc->curves[c];
    const int ne = curve.edge_count();
    double best = std::numeric_limits<double>::infinity(), param = 0;
    const int n = static_cast<int>(curve.vertices.size());
    if (ne <= 0 && n > 0) {
      const auto r = seg_closest(psc->vertices[curve.vertices[0]], psc->vertices[curve.vertices[0]], p);
      return {r.first, 0.0};
    }
    for (int i = 0; i < ne; ++i) {
      const Point3& a = psc->vertices[curve.vertices[i]];
      const Point3& b = psc->vertices[curve.vertices[(i + 1) % n]];
      const auto [d2, t] = seg_closest(a, b, p);
      if (d2 < best) {
        best = d2;
        param = curve_arc[c][i] + t * (curve_arc[c][i + 1] - curve_arc[c][i]);
      }
    }
    return {best, param};
  }

  // Calls add(triangle, point, t) for every input triangle the query meets
  // (a coplanar overlap by its midpoint); t is the distance from source over
  // length_scale.
  template <typename Query, typename Add>
  void crossings(const Query& q, const P3& source, double length_scale, const Add& add) const {
    if (all.tris.empty()) return;
    using Inter = typename Tree::template Intersection_and_primitive_id<Query>::Type;
    std::vector<Inter> found;
    all.tree.all_intersections(q, std::back_inserter(found));
    for (const auto& f : found) {
      const int tri = static_cast<int>(f.second - all.tris.begin());
      P3 x;
      if (const P3* p = boost::get<P3>(&f.first)) {
        x = *p;
      } else if (const K::Segment_3* s = boost::get<K::Segment_3>(&f.first)) {
        x = CGAL::midpoint(s->source(), s->target());
      } else {
        continue;
      }
      add(tri, x, std::sqrt(CGAL::squared_distance(source, x)) / length_scale);
    }
  }

  // Crossings per patch, by t; one crossing through a shared edge or vertex
  // (found once per triangle) counted once.
  template <typename Query>
  std::vector<PatchHit> hits(const Query& q, const P3& source, double length_scale, double merge_eps) const {
    std::vector<PatchHit> out;
    crossings(q, source, length_scale,
              [&](int tri, const P3& x, double t) { out.push_back({all_patch[tri], t, pl(x)}); });
    std::sort(out.begin(), out.end(), [](const PatchHit& a, const PatchHit& b) {
      return a.patch != b.patch ? a.patch < b.patch : a.t < b.t;
    });
    std::vector<PatchHit> merged;
    for (const auto& h : out)
      if (merged.empty() || merged.back().patch != h.patch || std::abs(h.t - merged.back().t) * length_scale > merge_eps)
        merged.push_back(h);
    std::sort(merged.begin(), merged.end(), [](const PatchHit& a, const PatchHit& b) {
      return a.t != b.t ? a.t < b.t : a.patch < b.patch;
    });
    return merged;
  }

  template <typename Query>
  std::vector<TriangleHit> triangle_hits(const Query& q, const P3& source, double length_scale) const {
    std::vector<TriangleHit> out;
    crossings(q, source, length_scale,
              [&](int tri, const P3&, double t) { out.push_back({all_patch[tri], all_index[tri], t}); });
    std::sort(out.begin(), out.end(), [](const TriangleHit& a, const TriangleHit& b) {
      return a.t != b.t ? a.t < b.t : (a.patch != b.patch ? a.patch < b.patch : a.triangle < b.triangle);
    });
    return out;
  }

  // Ray parity for volume v along one direction.
  bool parity_inside(int v, const Point3& p, const V3& dir, double eps) const {
    const K::Ray_3 ray(cg(p), dir);
    const auto hs = hits(ray, cg(p), 1.0, eps);
    std::vector<double> ts;
    for (const auto& h : hs) {
      const auto& vols = psc->patches[h.patch].volumes;
      if ((vols[0] == v) != (vols[1] == v)) ts.push_back(h.t);
    }
    std::sort(ts.begin(), ts.end());
    int count = 0;
    for (size_t i = 0; i < ts.size(); ++i)
      if (i == 0 || ts[i] - ts[i - 1] > eps) ++count;
    return count % 2 == 1;
  }
  // Majority of the three rays; the third is cast only when the first two disagree.
  bool vote(int v, const Point3& p, double eps) const {
    const bool a = parity_inside(v, p, kDirs[0], eps);
    const bool b = parity_inside(v, p, kDirs[1], eps);
    return a == b ? a : parity_inside(v, p, kDirs[2], eps);
  }
};

InputGeometry::InputGeometry(const Psc& psc) : impl_(std::make_unique<Impl>()) {
  impl_->psc = &psc;
  box_ = bounding_box(psc.vertices);
  diagonal_ = box_.diagonal();
  int global = 0;
  for (size_t pi = 0; pi < psc.patches.size(); ++pi) {
    auto tree = std::make_unique<TriangleTree>();
    for (const auto& tr : psc.patches[pi].triangles) {
      ++global;
      const T3 t(cg(psc.vertices[tr[0]]), cg(psc.vertices[tr[1]]), cg(psc.vertices[tr[2]]));
      if (t.is_degenerate()) continue;  // AABB queries need proper triangles
      tree->tris.push_back(t);
      impl_->all.tris.push_back(t);
      impl_->all_patch.push_back(static_cast<int>(pi));
      impl_->all_index.push_back(static_cast<int>(&tr - psc.patches[pi].triangles.data()));
      impl_->all_global.push_back(global - 1);
    }
    tree->build();
    impl_->patch_trees.push_back(std::move(tree));
  }
  impl_->all.build();
  for (const Curve& c : psc.curves) {
    std::vector<double> arc{0.0};
    const int n = static_cast<int>(c.vertices.size());
    for (int i = 0; i < c.edge_count(); ++i) {
      const auto& a = psc.vertices[c.vertices[i]];
      const auto& b = psc.vertices[c.vertices[(i + 1) % n]];
      arc.push_back(arc.back() + std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                           (a[2] - b[2]) * (a[2] - b[2])));
    }
    impl_->curve_arc.push_back(arc);
    if (c.edge_count() <= 0) impl_->pointlike_curves.push_back(static_cast<int>(&c - psc.curves.data()));
    for (int i = 0; i < c.edge_count(); ++i) {
      const S3 sg(cg(psc.vertices[c.vertices[i]]), cg(psc.vertices[c.vertices[(i + 1) % n]]));
      if (sg.is_degenerate()) {
        impl_->pointlike_curves.push_back(static_cast<int>(&c - psc.curves.data()));
        continue;
      }
      impl_->segs.push_back(sg);
      impl_->seg_id.push_back({static_cast<int>(&c - psc.curves.data()), i});
    }
  }
  if (!impl_->segs.empty()) {
    impl_->seg_tree.insert(impl_->segs.begin(), impl_->segs.end());
    impl_->seg_tree.build();
    impl_->seg_tree.accelerate_distance_queries();
  }
}
InputGeometry::~InputGeometry() = default;

double InputGeometry::patch_distance(int patch, const Point3& p) const {
  const auto& t = *impl_->patch_trees[patch];
  if (t.tris.empty()) return std::numeric_limits<double>::infinity();
  return std::sqrt(t.tree.squared_distance(cg(p)));
}
Point3 InputGeometry::patch_closest(int patch, const Point3& p) const {
  const auto& t = *impl_->patch_trees[patch];
  if (t.tris.empty()) return p;
  return pl(t.tree.closest_point(cg(p)));
}
double InputGeometry::curve_distance(int curve, const Point3& p) const {
  return std::sqrt(impl_->curve_closest(curve, p).first);
}
double InputGeometry::curve_parameter(int curve, const Point3& p) const { return impl_->curve_closest(curve, p).second; }
double InputGeometry::curve_length(int curve) const { return impl_->curve_arc[curve].back(); }

std::pair<int, double> InputGeometry::nearest_patch(const Point3& p) const {
  if (impl_->all.tris.empty()) return {-1, std::numeric_limits<double>::infinity()};
  const auto [x, id] = impl_->all.tree.closest_point_and_primitive(cg(p));
  return {impl_->all_patch[id - impl_->all.tris.begin()], std::sqrt(CGAL::squared_distance(x, cg(p)))};
}
// The curve of least distance, the first in curve order on a tie, as a scan
// of every curve would give: the segment tree finds the least distance, and
// only the curves with a segment whose box reaches a little past it are scanned.
std::pair<int, double> InputGeometry::nearest_curve(const Point3& p) const {
  std::pair<int, double> best{-1, std::numeric_limits<double>::infinity()};
  std::vector<int> curves = impl_->pointlike_curves;
  if (!impl_->segs.empty()) {
    const double d = std::sqrt(CGAL::to_double(impl_->seg_tree.squared_distance(cg(p))));
    const double r = d * (1 + 1e-9) + 1e-12 * diagonal_;
    const CGAL::Bbox_3 box(p[0] - r, p[1] - r, p[2] - r, p[0] + r, p[1] + r, p[2] + r);
    std::vector<Segs::const_iterator> near;
    impl_->seg_tree.all_intersected_primitives(box, std::back_inserter(near));
    for (auto it : near) curves.push_back(impl_->seg_id[it - impl_->segs.begin()][0]);
  }
  std::sort(curves.begin(), curves.end());
  curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
  for (int c : curves) {
    const double d = curve_distance(c, p);
    if (d < best.second) best = {c, d};
  }
  return best;
}

bool InputGeometry::in_volume(int volume, const Point3& p, double tol) const {
  if (!impl_->all.tris.empty()) {
    // Within tol of the input at all? Then of which patch: only those bound the volume.
    const auto [patch, d] = nearest_patch(p);
    if (d <= tol)
      for (size_t pi = 0; pi < impl_->psc->patches.size(); ++pi) {
        const auto& vols = impl_->psc->patches[pi].volumes;
        if ((vols[0] == volume || vols[1] == volume) && patch_distance(static_cast<int>(pi), p) <= tol) return true;
      }
  }
  return impl_->vote(volume, p, 1e-12 * diagonal_);
}

int InputGeometry::volume_containing(const Point3& p) const {
  for (size_t v = 0; v < impl_->psc->volumes.size(); ++v)
    if (impl_->vote(static_cast<int>(v), p, 1e-12 * diagonal_)) return static_cast<int>(v);
  return -1;
}

std::vector<TriangleHit> InputGeometry::segment_triangle_hits(const Point3& a, const Point3& b) const {
  const P3 pa = cg(a), pb = cg(b);
  if (pa == pb) return {};
  return impl_->triangle_hits(K::Segment_3(pa, pb), pa, std::sqrt(CGAL::squared_distance(pa, pb)));
}

void InputGeometry::triangles_meeting_box(const Box3& b, std::vector<int>& out) const {
  if (impl_->all.tris.empty()) return;
  const K::Iso_cuboid_3 box(cg(b.min), cg(b.max));
  std::vector<Tris::const_iterator> ids;
  impl_->all.tree.all_intersected_primitives(box, std::back_inserter(ids));
  for (const auto& id : ids) out.push_back(impl_->all_global[id - impl_->all.tris.begin()]);
}

}  // namespace delpsc
