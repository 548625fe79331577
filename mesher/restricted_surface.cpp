// The restricted surface: which patches a facet's dual meets (and the hit
// realising size(t, sigma) on each), the table of restricted facets kept up
// to date, and the umbrella of a vertex for the Disk Condition.
#include <algorithm>
#include <cassert>
#include <cmath>

#include <boost/container/small_vector.hpp>

#include "mesher/detail/mesher.h"
#include "mesher/detail/old_facets.h"
#include "mesher/tet_quality.h"

namespace delpsc::mesher {

double Mesher::hit_size(const Key& k, const Hit& h) const {
  return std::sqrt(std::max(0.0, power_distance(to_cgal(h.x), records_[k[0]].weighted_point())));
}

Hits Mesher::restrict_facet(const Facet& f) const {
  if (!finite_facet(f)) return Hits();
  CH c = f.first;
  const int i = f.second;
  CH n = c->neighbor(i);
  VH p = c->vertex((i + 1) & 3);
  for (int j = 0; j < 4; ++j)  // the facet's lowest-id vertex: a fixed choice
    if (j != i && c->vertex(j)->info().id < p->info().id) p = c->vertex(j);
  if (rt_.is_infinite(c)) std::swap(c, n);
  if (rt_.is_infinite(c)) return Hits();
  if (!rt_.is_infinite(n)) return segment_hits(ortho(c), ortho(n), p->point());
  return ray_hits(c, c->index(n), p->point());
}

// A hull facet (c, j): its dual is a ray from c's orthocenter leaving the
// hull.
Hits Mesher::ray_hits(CH c, int j, const WP& lowest) const {
  std::array<VH, 3> fv{c->vertex((j + 1) & 3), c->vertex((j + 2) & 3), c->vertex((j + 3) & 3)};
  std::sort(fv.begin(), fv.end(), [](VH x, VH y) { return x->info().id < y->info().id; });
  const P3& a = fv[0]->point().point();
  const P3& b = fv[1]->point().point();
  const P3& d = fv[2]->point().point();
  V3 normal = CGAL::cross_product(b - a, d - a);
  if (normal * (c->vertex(j)->point().point() - a) > 0) normal = -normal;
  const K::Ray_3 ray(ortho(c), normal);
  points_.clear();
  if (!domain_.tree().do_intersect(ray)) return Hits();
  std::vector<Domain::TriTree::Intersection_and_primitive_id<K::Ray_3>::Type> hits;
  domain_.tree().all_intersections(ray, std::back_inserter(hits));
  for (const auto& h : hits) {
    const int tri = domain_.tri_index(h.second);
    if (const P3* x = boost::get<P3>(&h.first)) {
      points_.emplace_back(*x, tri);
    } else if (const K::Segment_3* s = boost::get<K::Segment_3>(&h.first)) {
      points_.emplace_back(s->source(), tri);
      points_.emplace_back(s->target(), tri);
    }
  }
  return best_hits(lowest);
}

Hits Mesher::segment_hits(P3 a, P3 b, const WP& lowest) const {
  if (b < a) std::swap(a, b);  // one direction whatever the cell order
  const K::Segment_3 seg(a, b);
  points_.clear();
  if (seg.is_degenerate()) return Hits();
  domain_.segment_hits(seg, points_);
  return best_hits(lowest);
}

// Per patch, the hit in points_ of largest size (ties: the lowest triangle
// id); sizes are power distances from `lowest`, the facet's lowest-id vertex.
Hits Mesher::best_hits(const WP& lowest) const {
  boost::container::small_vector<std::pair<Hit, double>, 2> best;
  for (const auto& [x, tri] : points_) {
    const int patch = domain_.tri_patch(tri);
    const double size = std::sqrt(std::max(0.0, power_distance(x, lowest)));
    auto it = std::find_if(best.begin(), best.end(), [&](const auto& b) { return b.first.patch == patch; });
    if (it == best.end()) {
      best.push_back({Hit{patch, tri, from_cgal(x)}, size});
    } else if (size > it->second || (size == it->second && tri < it->first.tri)) {
      *it = {Hit{patch, tri, from_cgal(x)}, size};
    }
  }
  std::sort(best.begin(), best.end(), [](const auto& a, const auto& b) { return a.first.patch < b.first.patch; });
  Hits hits;
  for (const auto& b : best) hits.push_back(b.first);
  return hits;
}

// Chew's argument: for a bound below 30 degrees the point inserted (at
// least size(t) from every vertex, and size(t) >= the circumradius > the
// shortest edge) makes no shorter edge than the triangle had, so this
// refinement ends. Not so at a weighted point, whose power distance is
// below the Euclidean one: refining its triangles crowds the ball (fandisk
// took 378k points for 4k), so they keep the angles the balls' spacing and
// the input give them.
bool Mesher::poorly_shaped(const Key& k, double size) const {
  const double bound = params_.criteria.facet_angle;
  if (!(bound > 0)) return false;
  for (int u : k)
    if (records_[u].radius > 0) return false;
  // Refinement stops at the ball floor, the finest scale the run resolves.
  if (size < params_.protection.floor_rel * diag_) return false;
  return min_triangle_angle_deg(records_[k[0]].p, records_[k[1]].p, records_[k[2]].p) < bound;
}

// Recomputes one facet; compares with its old status (when known) to mark
// the umbrellas that changed.
void Mesher::store_facet(const Facet& f, OldFacets* old, std::vector<Key>* done) {
  if (!finite_facet(f)) return;
  const Key k = key_of(f);
  if (done) {
    if (std::find(done->begin(), done->end(), k) != done->end()) return;
    done->push_back(k);
  }
  Hits h = restrict_facet(f);
  Hits before;
  // The old hits: in the table for a facet on an insertion's zone boundary
  // (take_zone_restricted(); flagged in the cell outside), else in `old`
  // (sorted by key; an entry is consumed by taking its hits, which leaves it
  // empty).
  const CH out = f.first->neighbor(f.second);
  auto kept = restricted_.end();
  if (old && ((out->info().maybe_restricted >> out->index(f.first)) & 1)) kept = restricted_.find(k);
  if (kept != restricted_.end()) {
    before = std::move(kept->second.hits);
  } else if (old) {
    if (auto* o = find_key(*old, k)) before = std::move(o->second);
  }
  if (!old || !same_patches(h, before)) {
    for (int v : k) mark_dirty(v);
    if (old) surface_changed_ = true;
  }
  if (h.empty()) {
    if (kept != restricted_.end()) restricted_.erase(kept);
    return;
  }
  for (const Hit& x : h) {
    const double size = hit_size(k, x);
    if (size > size_bound(x.x) || poorly_shaped(k, size)) size_queue_.push({size, k});
  }
  Entry& entry = restricted_.at_or_new(k);
  entry.hits = std::move(h);
  entry.cell = f.first;
  f.first->info().maybe_restricted |= static_cast<unsigned char>(1u << f.second);
  out->info().maybe_restricted |= static_cast<unsigned char>(1u << out->index(f.first));
}

std::vector<UmbrellaTriangle> Mesher::umbrella(int v, std::vector<std::pair<Key, const Hit*>>* hits) const {
  std::vector<UmbrellaTriangle> umb;
  // The restricted facets through v, in key order (a fixed order for the
  // Disk Condition's verdict).
  assert(restricted_.listing());
  if (records_[v].vh == VH()) return umb;
  boost::container::small_vector<std::pair<Key, const Entry*>, 16> facets;
  for (const auto* e : restricted_.through(v)) facets.emplace_back(e->first, &e->second);
  std::sort(facets.begin(), facets.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [k, entry] : facets) {
    std::array<int, 2> link;
    int n = 0;
    for (int u : k)
      if (u != v) link[n++] = u;
    for (const Hit& h : entry->hits) {
      umb.push_back(UmbrellaTriangle{link, h.patch});
      if (hits) hits->push_back({k, &h});
    }
  }
  return umb;
}

}  // namespace delpsc::mesher
