// Mesh3Complex (seed section 4): cells labelled by the volume of their
// orthocenter, and the orthocenters of tetrahedra with radius-edge ratio
// above rho0 inserted unless they encroach the restricted surface or lie
// near a protecting ball.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

#include "mesher/detail/mesher.h"
#include "mesher/z_order.h"

namespace delpsc::mesher {

void Mesher::label_cells() {
  labels_kept_ = true;
  for (auto c = rt_.all_cells_begin(); c != rt_.all_cells_end(); ++c) c->info().id = -2;
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) {
    if (c->info().id != -2) continue;
    // The volume of this component, located from one orthocenter; labels
    // change only across restricted facets.
    const int label = domain_.volume_of(ortho(c));
    std::vector<CH> stack{c};
    c->info().id = label;
    while (!stack.empty()) {
      CH a = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        CH b = a->neighbor(i);
        if (rt_.is_infinite(b) || b->info().id != -2) continue;
        if (((a->info().maybe_restricted >> i) & 1) && restricted_.count(key_of(Facet(a, i)))) continue;
        b->info().id = label;
        stack.push_back(b);
      }
    }
  }
}

namespace {

// A tetrahedron waiting for its orthocenter. The cell handle saves a walk
// round a vertex (is_cell) per item: the cell is still there when its slot
// is in use with the same vertices (only points are added here, so a tet
// once destroyed never returns).
struct TetItem {
  uint64_t order;  // z_order() of its orthocenter
  std::array<int, 4> ids;
  CH cell;
};
bool before(const TetItem& a, const TetItem& b) { return std::tie(a.order, a.ids) < std::tie(b.order, b.ids); }

}  // namespace

bool Mesher::refine_encroached(const Encroached& enc, CH hint, bool* surface_changed) {
  const Hit h = *enc.hit;
  // Near a protecting ball the radius-edge bound is not promised (seed,
  // section 7), and below the ball floor the run resolves nothing.
  if (near_protecting_ball(h.x) || enc.size < params_.protection.floor_rel * diag_) return false;
  if (insert_point(h.x, refinement_record(h.x, 2, h.patch), hint, nullptr) == VH()) return false;
  *surface_changed = true;
  ++result_.stats.inserted_encroached;
  return true;
}

bool Mesher::mesh3(bool* surface_changed) {
  phase_ = "volume";
  // Rounds: the skinny tetrahedra of a round in Z-order; those its
  // insertions make (and those waiting for an encroached facet) go to the
  // next round.
  std::vector<TetItem> batch, next;
  auto consider = [&](CH c) {
    if (rt_.is_infinite(c) || c->info().id < 0) return;
    std::array<int, 4> ids;
    double emin = 1e300;
    for (int i = 0; i < 4; ++i) {
      if (is_far(c->vertex(i))) return;
      ids[i] = c->vertex(i)->info().id;
      for (int j = i + 1; j < 4; ++j)
        emin = std::min(emin, CGAL::to_double(CGAL::squared_distance(c->vertex(i)->point().point(),
                                                                     c->vertex(j)->point().point())));
    }
    const P3 o = ortho(c);
    const double r2 = power_distance(o, c->vertex(0)->point());
    const double ratio = std::sqrt(std::max(0.0, r2) / emin);
    if (ratio <= params_.criteria.rho) return;
    std::sort(ids.begin(), ids.end());
    next.push_back({z_order(from_cgal(o), mid_, diag_), ids, c});
  };
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) consider(c);
  std::set<std::array<int, 4>> rejected;
  // One tetrahedron: refined (its orthocenter, or the surface it encroaches),
  // skipped, or gone; false when the budget is spent.
  auto refine = [&](const TetItem& item) {
    if (out_of_budget()) return false;
    const auto& id = item.ids;
    CH c = item.cell;
    if (!rt_.tds().cells().is_used(c)) return true;
    std::array<int, 4> now;
    for (int i = 0; i < 4; ++i) now[i] = c->vertex(i)->info().id;
    std::sort(now.begin(), now.end());
    if (now != id) return true;
    if (rejected.count(id)) return true;
    const int label = c->info().id;
    if (label < 0) return true;
    const P3 o = ortho(c);
    const Point3 x = from_cgal(o);
    auto skip = [&] {
      ++result_.stats.skipped_tet;
      rejected.insert(id);
    };
    if (near_protecting_ball(x)) { skip(); return true; }
    const WP wp(o, 0.0);
    RT::Locate_type lt;
    int li, lj;
    CH at = rt_.locate(wp, lt, li, lj, c);
    if (lt == RT::VERTEX) { skip(); return true; }
    std::vector<Facet>& bfacets = conflict_boundary_;
    std::vector<Facet>& ifacets = conflict_internal_;
    std::vector<CH>& cells = conflict_cells_;
    bfacets.clear();
    ifacets.clear();
    cells.clear();
    rt_.find_conflicts(wp, at, std::back_inserter(bfacets), std::back_inserter(cells), std::back_inserter(ifacets));
    if (cells.empty()) { skip(); return true; }
    // Encroachment: a restricted triangle inside the cavity is destroyed;
    // one on its boundary changes when o is in its surface Delaunay ball.
    // The largest such triangle is refined instead (its surface point), and
    // the tetrahedron waits for its turn again.
    Encroached enc;
    for (const Facet& f : ifacets)
      if (((f.first->info().maybe_restricted >> f.second) & 1) && finite_facet(f)) {
        const Key k = key_of(f);
        auto it = restricted_.find(k);
        if (it != restricted_.end())
          for (const Hit& h : it->second.hits) enc.offer(k, h, hit_size(k, h));
      }
    for (const Facet& f : bfacets) {
      if (!((f.first->info().maybe_restricted >> f.second) & 1) || !finite_facet(f)) continue;
      const Key k = key_of(f);
      auto it = restricted_.find(k);
      if (it == restricted_.end()) continue;
      for (const Hit& h : it->second.hits)
        if (distance(h.x, x) < hit_size(k, h)) enc.offer(k, h, hit_size(k, h));
    }
    bool crosses = false;
    for (CH k : cells)
      if (rt_.is_infinite(k) || k->info().id != label) crosses = true;
    if (enc.hit) {
      if (refine_encroached(enc, c, surface_changed)) {
        next.push_back(item);  // still there if the cavity missed it
        for (CH s : star_) consider(s);
      } else {
        skip();
      }
      return true;
    }
    if (crosses) { skip(); return true; }
    insert_in_zone(x, refinement_record(x, 3, label), cells, bfacets.front(), surface_changed);
    ++result_.stats.inserted_tet;
    // star_: v's cells, as insert_in_zone() found them.
    for (CH s : star_) s->info().id = label;
    for (CH s : star_) consider(s);
    return true;
  };
  while (!next.empty()) {
    batch.swap(next);
    next.clear();
    std::sort(batch.begin(), batch.end(), before);
    for (const TetItem& item : batch)
      if (!refine(item)) return false;
  }
  return true;
}

}  // namespace delpsc::mesher
