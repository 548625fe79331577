// The triangulation and its vertex records: rebuilding it from the
// protecting balls, inserting points (keeping the restricted facets up to
// date), certified orthocenters, and the ball grid of the B(p, 2r) test.
#include <algorithm>
#include <cmath>

#include "mesher/detail/mesher.h"
#include "mesher/detail/old_facets.h"

namespace delpsc::mesher {

const VertexTraits& Mesher::traits_of(int q) const {
  const VertexRecord& r = records_[q];
  if (r.ball >= 0) {
    const Ball& b = protection_->balls()[r.ball];
    return b.dim == 0 ? corner_traits_[b.element] : b.dim == 1 ? curve_traits_[b.element] : patch_traits_[b.element];
  }
  if (r.dim == 2) return patch_traits_[r.element];
  return no_traits_;
}

VertexRecord Mesher::refinement_record(const Point3& x, int dim, int element) const {
  VertexRecord rec;
  rec.p = x;
  rec.dim = dim;
  rec.element = element;
  rec.order = static_cast<double>(records_.size());
  return rec;
}

Key Mesher::key_of(const Facet& f) const {
  Key k;
  int n = 0;
  for (int j = 0; j < 4; ++j)
    if (j != f.second) k[n++] = f.first->vertex(j)->info().id;
  std::sort(k.begin(), k.end());
  return k;
}

bool Mesher::finite_facet(const Facet& f) const {
  for (int j = 0; j < 4; ++j)
    if (j != f.second && rt_.is_infinite(f.first->vertex(j))) return false;
  return true;
}

P3 Mesher::ortho(CH c) const {
  auto& l = c->info();
  if (!l.has_ortho) {
    IdPoints v;
    for (int i = 0; i < 4; ++i) v[i] = {c->vertex(i)->info().id, &c->vertex(i)->point()};
    l.ortho = ortho_of(v);
    l.has_ortho = true;
  }
  return l.ortho;
}

P3 Mesher::ortho_of(IdPoints v) const {
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // The robust construction wants positive orientation; otherwise its
  // fast path always fails over to exact arithmetic.
  if (CGAL::orientation(v[0].second->point(), v[1].second->point(), v[2].second->point(), v[3].second->point()) ==
      CGAL::NEGATIVE)
    std::swap(v[2], v[3]);
  return accurate_orthocenter(*v[0].second, *v[1].second, *v[2].second, *v[3].second);
}

P3 Mesher::accurate_orthocenter(const WP& p, const WP& q, const WP& r, const WP& s) const {
  using I = CGAL::Interval_nt<false>;
  I x, y, z;
  bool bounded = false;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    I nx, ny, nz, den;
    CGAL::determinants_for_weighted_circumcenterC3(
        I(p.x()), I(p.y()), I(p.z()), I(p.weight()), I(q.x()), I(q.y()), I(q.z()), I(q.weight()), I(r.x()), I(r.y()),
        I(r.z()), I(r.weight()), I(s.x()), I(s.y()), I(s.z()), I(s.weight()), nx, ny, nz, den);
    if (den.inf() > 0 || den.sup() < 0) {
      const I inv = I(1) / (I(2) * den);
      x = I(p.x()) + nx * inv, y = I(p.y()) - ny * inv, z = I(p.z()) + nz * inv;
      bounded = true;
      // Far from the domain (cells of the far-away box) an error relative to
      // the distance moves the crossings near the domain no more.
      const double far = std::max({std::abs(x.inf() - mid_[0]), std::abs(y.inf() - mid_[1]), std::abs(z.inf() - mid_[2])});
      const double tol = ortho_tolerance_ * (diag_ + far);
      if (x.sup() - x.inf() <= tol && y.sup() - y.inf() <= tol && z.sup() - z.inf() <= tol)
        return P3(0.5 * (x.inf() + x.sup()), 0.5 * (y.inf() + y.sup()), 0.5 * (z.inf() + z.sup()));
    }
  }
  // Wider. CGAL's exact construction builds the same intervals (its lazy
  // kernel's approximation is this formula) and rounds each coordinate to
  // their midpoint while they are within its to_double precision (1e-5
  // relative); only beyond that does it compute exactly. The first case is
  // answered here, as it would answer it, without building the lazy
  // construction (its allocations and locks were a third of the
  // orthocenters' time).
  const double precision = CGAL::Epeck::FT::get_relative_precision_of_to_double();
  if (bounded && CGAL::has_smaller_relative_precision(x, precision) &&
      CGAL::has_smaller_relative_precision(y, precision) && CGAL::has_smaller_relative_precision(z, precision))
    return P3(CGAL::to_double(x), CGAL::to_double(y), CGAL::to_double(z));
  ++exact_orthocenters_;
  return rt_.geom_traits().construct_weighted_circumcenter_3_object()(p, q, r, s, true);
}

// The restricted facet (c, i), if any, moves from the table to `old`.
void Mesher::take_facet(CH c, int i, OldFacets& old) {
  if (!((c->info().maybe_restricted >> i) & 1)) return;
  const Facet f(c, i);
  if (!finite_facet(f)) return;
  auto it = restricted_.find(key_of(f));
  if (it == restricted_.end()) return;
  old.emplace_back(it->first, std::move(it->second.hits));
  restricted_.erase(it);
}

void Mesher::take_restricted(CH c, OldFacets& old) {
  for (int i = 0; i < 4; ++i) take_facet(c, i, old);
}

// Only the facets between two cells of the zone vanish; the table keeps
// those on its boundary, which store_facet() then compares and updates in
// place, instead of taking them out and putting them back.
void Mesher::take_zone_restricted(const std::vector<CH>& cells, OldFacets& old) {
  for (CH c : cells) c->tds_data().mark_in_conflict();
  for (CH c : cells)
    for (int i = 0; i < 4; ++i)
      if (c->neighbor(i)->tds_data().is_in_conflict()) take_facet(c, i, old);
  for (CH c : cells) c->tds_data().clear();
}

// Each facet once: a facet between two of the cells is done from the first
// visited. The visited mark is the TDS's own per-cell flag (clear between
// CGAL's operations; cleared again below).
void Mesher::store_cells_facets(const std::vector<CH>& cells, OldFacets& old) {
  surface_changed_ = false;
  // store_facet() looks its key up by bisection (keys are unique: a facet
  // is taken from the table once).
  std::sort(old.begin(), old.end(), key_less);
  for (CH c : cells) {
    c->tds_data().mark_processed();
    for (int i = 0; i < 4; ++i)
      if (!c->neighbor(i)->tds_data().processed()) store_facet(Facet(c, i), &old, nullptr);
  }
  for (CH c : cells) c->tds_data().clear();
}

std::vector<Key> Mesher::gone(const OldFacets& old) {
  std::vector<Key> keys;
  for (const auto& [k, h] : old)
    if (!h.empty()) keys.push_back(k);
  return keys;
}

VH Mesher::insert_in_zone(const Point3& x, const VertexRecord& rec, const std::vector<CH>& cells,
                          const Facet& boundary, bool* surface_changed) {
  // Facets of the conflict cells vanish or change: take them out.
  OldFacets& old = old_;
  old.clear();
  take_zone_restricted(cells, old);
  const int id = add_record(rec);
  in_dirty_.push_back(false);
  VH v = rt_.insert_in_hole(WP(to_cgal(x), 0.0), cells.begin(), cells.end(), boundary.first, boundary.second);
  v->info().id = id;
  records_[id].vh = v;
  star_.clear();
  rt_.incident_cells(v, std::back_inserter(star_));
  store_cells_facets(star_, old);
  for (const Key& k : gone(old)) {
    surface_changed_ = true;
    for (int u : k) mark_dirty(u);
  }
  if (surface_changed && surface_changed_) *surface_changed = true;
  mark_dirty(id);
  return v;
}

VH Mesher::insert_point(const Point3& x, const VertexRecord& rec, CH hint, bool* surface_changed) {
  const WP wp(to_cgal(x), 0.0);
  RT::Locate_type lt;
  int li, lj;
  CH c = rt_.locate(wp, lt, li, lj, hint);
  if (lt == RT::VERTEX) return VH();
  std::vector<Facet>& bfacets = conflict_boundary_;
  std::vector<CH>& cells = conflict_cells_;
  bfacets.clear();
  cells.clear();
  rt_.find_conflicts(wp, c, std::back_inserter(bfacets), std::back_inserter(cells));
  if (cells.empty() || bfacets.empty()) return VH();
  const VH v = insert_in_zone(x, rec, cells, bfacets.front(), surface_changed);
  if (labels_kept_) label_star();  // star_: the new point's cells
  return v;
}

void Mesher::rebuild(const std::vector<VertexRecord>& keep) {
  labels_kept_ = false;
  rt_.clear();
  records_.clear();
  restricted_.clear();
  dirty_ = {};
  starved_.clear();
  in_dirty_.clear();
  size_queue_ = {};
  ++result_.stats.rebuilds;
  // Far-away box: every dual near the domain is a segment.
  const double half = 5 * std::max(diag_, 1e-300);
  for (int b = 0; b < 8; ++b) {
    VertexRecord r;
    r.p = {mid_[0] + ((b & 1) ? half : -half), mid_[1] + ((b & 2) ? half : -half),
           mid_[2] + ((b & 4) ? half : -half)};
    r.dim = -1;
    add_record(r);
  }
  // Protecting balls, as weighted points.
  const auto& balls = protection_->balls();
  for (size_t i = 0; i < balls.size(); ++i) {
    const Ball& b = balls[i];
    VertexRecord r;
    r.p = b.center;
    r.radius = b.radius;
    r.dim = b.dim;
    r.element = b.element;
    r.order = b.s;
    r.ball = static_cast<int>(i);
    add_record(r);
  }
  const int weighted_end = static_cast<int>(records_.size());
  for (const VertexRecord& k : keep) add_record(k);
  // Insert one by one in record order (deterministic), skipping points the
  // new balls now cover.
  VH hint;
  for (size_t i = 0; i < records_.size(); ++i) {
    VertexRecord& r = records_[i];
    const WP wp = r.weighted_point();
    if (static_cast<int>(i) >= weighted_end && rt_.number_of_vertices() > 0) {
      VH q = rt_.nearest_power_vertex(wp.point(), hint == VH() ? CH() : hint->cell());
      if (q != VH() && power_distance(wp.point(), q->point()) <= 1e-12 * diag_ * diag_) {
        r.dim = -2;  // dropped
        ++result_.stats.dropped_points;
        continue;
      }
    }
    VH v = rt_.insert(wp, hint);
    if (v == VH()) {
      r.dim = -2;
      continue;
    }
    v->info().id = static_cast<int>(i);
    r.vh = v;
    hint = v;
  }
  // Renumber without the dropped points.
  Records all;
  all.swap(records_);
  for (auto& r : all)
    if (r.dim != -2 && r.vh != VH()) {
      r.vh->info().id = static_cast<int>(records_.size());
      records_.push_back(r);
    }
  // Hidden weighted points (should not happen: balls of protection never
  // contain each other's centers) lose their handle; drop them too.
  for (auto& r : records_)
    if (r.vh == VH()) r.dim = -1;
  in_dirty_.assign(records_.size(), false);
  ball_settled_.assign(balls.size(), -1);
  for (auto it = rt_.finite_facets_begin(); it != rt_.finite_facets_end(); ++it) store_facet(*it, nullptr, nullptr);
  for (size_t i = 0; i < records_.size(); ++i) mark_dirty(static_cast<int>(i));
  build_ball_grid();
}

// Balls by grid cell, for the B(p, 2r) test of Mesh3Complex.
void Mesher::build_ball_grid() {
  const auto& balls = protection_->balls();
  ball_grid_.clear();
  double rmax = 0;
  for (const Ball& b : balls) rmax = std::max(rmax, b.radius);
  ball_grid_cell_ = std::max(4 * rmax, 1e-9 * diag_);
  for (size_t i = 0; i < balls.size(); ++i) {
    const Point3& c = balls[i].center;
    ball_grid_[{std::lround(std::floor(c[0] / ball_grid_cell_)), std::lround(std::floor(c[1] / ball_grid_cell_)),
                std::lround(std::floor(c[2] / ball_grid_cell_))}]
        .push_back(static_cast<int>(i));
  }
}

bool Mesher::near_protecting_ball(const Point3& x) const {
  const long gx = std::lround(std::floor(x[0] / ball_grid_cell_));
  const long gy = std::lround(std::floor(x[1] / ball_grid_cell_));
  const long gz = std::lround(std::floor(x[2] / ball_grid_cell_));
  const auto& balls = protection_->balls();
  for (long i = gx - 1; i <= gx + 1; ++i)
    for (long j = gy - 1; j <= gy + 1; ++j)
      for (long k = gz - 1; k <= gz + 1; ++k) {
        auto it = ball_grid_.find({i, j, k});
        if (it == ball_grid_.end()) continue;
        for (int b : it->second)
          if (distance(x, balls[b].center) < 2 * balls[b].radius) return true;
      }
  return false;
}

}  // namespace delpsc::mesher
