// Sliver exudation (Cheng, Dey, Edelsbrunner, Facello, Teng): weight
// pumping of the unweighted refinement points in the weighted Delaunay
// triangulation. The worst tetrahedron first: each of its pumpable vertices
// tries weights up to a bound, and the move that most raises the smallest
// dihedral angle among the cells it replaces is made, but only if every
// restricted facet stays restricted to the same patches and no new one
// appears. The output is then still the restricted Delaunay complex of its
// weighted points (the Disk Condition, read off the same facets, holds as
// before), with the pumped radii written as weights.
#include <algorithm>
#include <map>
#include <queue>

#include "mesher/detail/mesher.h"
#include "mesher/tet_quality.h"

namespace delpsc::mesher {
namespace {

// Evenly spread candidate radii per vertex, besides those between its
// critical radii (pump_radii); at most kCritical of these.
constexpr int kSteps = 4;
constexpr size_t kCritical = 24;
// A vertex's radius is at most kPumpFraction times the distance to its
// nearest neighbour's ball: pumped balls stay disjoint from every other ball.
constexpr double kPumpFraction = 0.5;
// Moves per vertex: each must raise the local minimum; a cap keeps the work
// bounded where little helps.
constexpr int kMaxPumps = 3;
// Surface checks per vertex and sliver (the best candidates first).
constexpr size_t kSurfaceTries = 4;

}  // namespace

std::array<int, 4> Mesher::sorted_ids(CH c) const {
  std::array<int, 4> ids;
  for (int i = 0; i < 4; ++i) ids[i] = c->vertex(i)->info().id;
  std::sort(ids.begin(), ids.end());
  return ids;
}

bool Mesher::holds(const SliverItem& item) const {
  return rt_.tds().cells().is_used(item.cell) && sorted_ids(item.cell) == item.ids;
}

void Mesher::consider_sliver(SliverQueue& queue, CH c) const {
  if (rt_.is_infinite(c) || c->info().id < 0) return;
  const double angle = cell_dihedral(c);
  if (angle < queue.bound) queue.push({angle, sorted_ids(c), c});
}

long Mesher::fill_sliver_queue(SliverQueue& queue) const {
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) consider_sliver(queue, c);
  return static_cast<long>(queue.size());
}

double Mesher::cell_dihedral(CH c) const {
  const auto p = [&](int i) { return records_[c->vertex(i)->info().id].p; };
  return min_dihedral_deg(p(0), p(1), p(2), p(3));
}

bool Mesher::pumpable(int v) const {
  const VertexRecord& r = records_[v];
  return r.ball < 0 && r.dim >= 2 && r.vh != VH();
}

// The largest radius v may take: kPumpFraction of the distance to its
// nearest neighbour, and below the clearance from every protecting ball.
// D1 lies in the union of the balls, where the balls' power is negative and
// v's positive, so v's cell then meets no curve and no corner.
double Mesher::pumping_radius_bound(int v) {
  const VertexRecord& r = records_[v];
  double nearest = 1e300;
  star_.clear();
  rt_.incident_cells(r.vh, std::back_inserter(star_));
  for (CH c : star_)
    for (int i = 0; i < 4; ++i) {
      const VH u = c->vertex(i);
      if (u == r.vh || rt_.is_infinite(u)) continue;
      const VertexRecord& q = records_[u->info().id];
      nearest = std::min(nearest, distance(r.p, q.p) - q.radius);
    }
  return std::max(0.0, std::min(kPumpFraction * nearest, clearance_from_balls(r.p)));
}

double Mesher::clearance_from_balls(const Point3& x) const {
  const long gx = std::lround(std::floor(x[0] / ball_grid_cell_));
  const long gy = std::lround(std::floor(x[1] / ball_grid_cell_));
  const long gz = std::lround(std::floor(x[2] / ball_grid_cell_));
  const auto& balls = protection_->balls();
  // Balls outside the 27 grid cells are at least one cell (4 rmax) away.
  double clearance = ball_grid_cell_;
  for (long i = gx - 1; i <= gx + 1; ++i)
    for (long j = gy - 1; j <= gy + 1; ++j)
      for (long k = gz - 1; k <= gz + 1; ++k) {
        auto it = ball_grid_.find({i, j, k});
        if (it == ball_grid_.end()) continue;
        for (int b : it->second) clearance = std::min(clearance, distance(x, balls[b].center) - balls[b].radius);
      }
  return clearance;
}

// The cells that pumping v to weighted point wp replaces: its conflict
// zone, v's star and more.
void Mesher::find_pump_zone(int v, const WP& wp, PumpZone& zone) {
  zone.cells.clear();
  zone.boundary.clear();
  rt_.find_conflicts(wp, records_[v].vh->cell(), std::back_inserter(zone.boundary), std::back_inserter(zone.cells));
}

// Whether a vertex of the zone's (finite) cells other than `moved` is on
// none of its boundary facets: the zone's new cells would hide it.
bool Mesher::hides_vertex(const std::vector<CH>& cells, const std::vector<Facet>& boundary, VH moved,
                          PumpZone& scratch) const {
  if (scratch.mark.size() < records_.size()) scratch.mark.resize(records_.size(), 0);
  const unsigned stamp = ++scratch.stamp;
  for (const Facet& f : boundary)
    for (int j = 0; j < 4; ++j)
      if (j != f.second) scratch.mark[f.first->vertex(j)->info().id] = stamp;
  for (CH c : cells)
    for (int i = 0; i < 4; ++i)
      if (c->vertex(i) != moved && scratch.mark[c->vertex(i)->info().id] != stamp) return true;
  return false;
}

// The smallest dihedral angle of the new cell joining x to boundary facet
// f; 180 when f's zone cell is unlabelled (the new cell's label would be a
// guess).
double Mesher::cone_quality(const Point3& x, const Facet& f) const {
  if (f.first->info().id < 0) return 180;
  const auto p = [&](int j) { return records_[f.first->vertex((f.second + j) & 3)->info().id].p; };
  return min_dihedral_deg(x, p(1), p(2), p(3));
}

// For a new point at x whose conflict zone is found: the smallest dihedral
// angle of the labelled new cells, and in old_quality that of the labelled
// cells replaced; -1 when the zone reaches the hull or would hide a vertex.
double Mesher::zone_quality(const Point3& x, PumpZone& zone, double& old_quality) const {
  for (CH c : zone.cells)
    if (rt_.is_infinite(c)) return -1;
  if (hides_vertex(zone.cells, zone.boundary, VH(), zone)) return -1;
  old_quality = labelled_quality(zone.cells);
  double quality = 180;
  for (const Facet& f : zone.boundary) quality = std::min(quality, cone_quality(x, f));
  return quality;
}

// The restricted facets (with their patches) among the facets of the zone's
// cells.
void Mesher::zone_restricted(const PumpZone& zone, FacetPatches& out) const {
  out.clear();
  for (CH c : zone.cells)
    for (int i = 0; i < 4; ++i) {
      if (!((c->info().maybe_restricted >> i) & 1) || !finite_facet(Facet(c, i))) continue;
      const Key k = key_of(Facet(c, i));
      auto it = restricted_.find(k);
      if (it == restricted_.end()) continue;
      std::vector<int> patches;
      for (const Hit& h : it->second.hits) patches.push_back(h.patch);
      out.emplace_back(k, std::move(patches));
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

// Whether pumping v to wp keeps every restricted facet, computed on the new
// cells before any change: the new cells join v to the zone's boundary
// facets; their facets are those boundary facets (dual: the new cell's
// orthocenter to the old neighbour's) and the facets through v (dual: the
// two new cells' orthocenters).
bool Mesher::pump_keeps_surface(int v, const WP& wp, const PumpZone& zone) {
  FacetPatches before, after;
  zone_restricted(zone, before);
  const size_t n = zone.boundary.size();
  std::vector<P3> centers(n);
  for (size_t b = 0; b < n; ++b) {
    const Facet& f = zone.boundary[b];
    IdPoints q;
    q[0] = {v, &wp};
    for (int j = 1; j < 4; ++j) {
      const VH u = f.first->vertex((f.second + j) & 3);
      q[j] = {u->info().id, &u->point()};
    }
    centers[b] = ortho_of(q);
  }
  auto add = [&](const Key& k, const Hits& hits) {
    if (hits.empty()) return;
    std::vector<int> patches;
    for (const Hit& h : hits) patches.push_back(h.patch);
    after.emplace_back(k, std::move(patches));
  };
  // The facet through v and edge (a, b) is met from the two boundary facets
  // holding that edge.
  std::map<std::pair<int, int>, size_t> first_of_edge;
  for (size_t b = 0; b < n; ++b) {
    const Facet& f = zone.boundary[b];
    const CH out = f.first->neighbor(f.second);
    if (rt_.is_infinite(out)) return false;
    const Key k = key_of(f);
    add(k, segment_hits(centers[b], ortho(out), records_[k[0]].vh->point()));
    for (int e = 0; e < 3; ++e) {
      const int a = k[e], c = k[(e + 1) % 3];
      const auto edge = std::minmax(a, c);
      auto [it, fresh] = first_of_edge.try_emplace(edge, b);
      if (fresh) continue;
      Key t{v, edge.first, edge.second};
      std::sort(t.begin(), t.end());
      const WP& lowest = t[0] == v ? wp : records_[t[0]].vh->point();
      add(t, segment_hits(centers[it->second], centers[b], lowest));
    }
  }
  std::sort(after.begin(), after.end());
  return before == after;
}

// Makes the move: the zone's cells are replaced by v's new star (v keeps its
// handle and id), the restricted facets recomputed on it, the new cells
// labelled across their unrestricted facets.
void Mesher::pump(int v, double radius, const PumpZone& zone) {
  OldFacets& old = old_;
  old.clear();
  take_zone_restricted(zone.cells, old);
  VertexRecord& r = records_[v];
  r.radius = radius;
  const Facet& f = zone.boundary.front();
  rt_.insert_in_hole(r.weighted_point(), zone.cells.begin(), zone.cells.end(), f.first, f.second, r.vh);
  star_.clear();
  rt_.incident_cells(r.vh, std::back_inserter(star_));
  store_cells_facets(star_, old);
  if (!gone(old).empty()) surface_changed_ = true;
  if (surface_changed_) ++result_.stats.exude_surface_changes;  // never, pump_keeps_surface() said so
  label_star();
}

// Labels v's star: across an unrestricted facet a cell has its neighbour's
// label; a cell reached from none (every facet restricted) is located.
void Mesher::label_star() {
  for (CH c : star_) c->info().id = -2;
  for (bool grew = true; grew;) {
    grew = false;
    for (CH c : star_) {
      if (c->info().id != -2) continue;
      for (int i = 0; i < 4 && c->info().id == -2; ++i) {
        const CH n = c->neighbor(i);
        if (n->info().id == -2 || rt_.is_infinite(n)) continue;
        if (((c->info().maybe_restricted >> i) & 1) && restricted_.count(key_of(Facet(c, i)))) continue;
        c->info().id = n->info().id;
        grew = true;
      }
    }
  }
  for (CH c : star_)
    if (c->info().id == -2) c->info().id = rt_.is_infinite(c) ? -1 : domain_.volume_of(ortho(c));
}

// The best allowed move of v: the radius whose new cells have the largest
// smallest dihedral angle, above the cells it replaces. False when none.
// The radii at which pumping v changes its star: a cell across a facet of
// the star's link joins the conflict zone once v's weight passes the power
// distance from v to that cell's orthosphere. One candidate between each two
// (the star is the same between them), and a few evenly spread ones for the
// changes further out, all in (r0, rmax].
std::vector<double> Mesher::pump_radii(int v, double r0, double rmax) {
  const VertexRecord& r = records_[v];
  const double w0 = r0 * r0, wmax = rmax * rmax;
  std::vector<double> critical;
  for (CH c : star_) {
    const CH n = c->neighbor(c->index(r.vh));
    if (rt_.is_infinite(n)) continue;
    const P3 o = ortho(n);
    const double w = CGAL::to_double(CGAL::squared_distance(o, to_cgal(r.p))) - power_distance(o, n->vertex(0)->point());
    if (w > w0 && w < wmax) critical.push_back(w);
  }
  std::sort(critical.begin(), critical.end());
  critical.erase(std::unique(critical.begin(), critical.end()), critical.end());
  if (critical.size() > kCritical) critical.resize(kCritical);
  std::vector<double> radii;
  for (size_t i = 0; i < critical.size(); ++i) {
    const double next = i + 1 < critical.size() ? critical[i + 1] : wmax;
    radii.push_back(std::sqrt(0.5 * (critical[i] + next)));
  }
  for (int s = 1; s <= kSteps; ++s) radii.push_back(r0 + (rmax - r0) * s / kSteps);
  std::sort(radii.begin(), radii.end());
  radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
  return radii;
}

// For each of the ascending radii, the smallest dihedral angle of the
// labelled cells pumping v makes (-1 when a vertex would be hidden or the
// zone reaches the hull), its conflict zone grown
// from one radius to the next rather than found again: a larger weight is in
// conflict with every cell a smaller one was, so only the cells beyond the
// zone's boundary are tested (CGAL's in_conflict_3 test, so the same zones),
// and a boundary facet's new cell (v's point is fixed) is measured once.
// Stops after the first -1 (a vertex hidden or the hull reached: so for
// every larger radius too).
std::vector<double> Mesher::pump_qualities(int v, const std::vector<double>& radii) {
  const VH vh = records_[v].vh;
  const Point3& x = records_[v].p;
  std::vector<CH> zone;
  // The zone's boundary facets (a zone cell and the index of its neighbour
  // outside), each with cone_quality().
  std::vector<Facet> boundary, next;
  std::vector<double> quality_of, next_quality;
  std::vector<CH> stack, tested;
  std::vector<double> out;
  bool hull = false;
  for (double radius : radii) {
    const WP wp(to_cgal(x), radius * radius);
    const size_t before = zone.size();
    stack.clear();
    if (zone.empty()) stack.push_back(vh->cell());
    for (const Facet& f : boundary) stack.push_back(f.first->neighbor(f.second));
    while (!stack.empty()) {
      const CH c = stack.back();
      stack.pop_back();
      if (!c->tds_data().is_clear()) continue;
      if (rt_.side_of_power_sphere(c, wp, true) != CGAL::ON_BOUNDED_SIDE) {
        c->tds_data().mark_on_boundary();
        tested.push_back(c);
        continue;
      }
      c->tds_data().mark_in_conflict();
      zone.push_back(c);
      hull = hull || rt_.is_infinite(c);
      for (int i = 0; i < 4; ++i) stack.push_back(c->neighbor(i));
    }
    for (CH c : tested) c->tds_data().clear();
    tested.clear();
    if (hull || zone.empty()) {
      out.push_back(-1);
      break;
    }
    next.clear();
    next_quality.clear();
    for (size_t k = 0; k < boundary.size(); ++k)
      if (!boundary[k].first->neighbor(boundary[k].second)->tds_data().is_in_conflict()) {
        next.push_back(boundary[k]);
        next_quality.push_back(quality_of[k]);
      }
    for (size_t k = before; k < zone.size(); ++k)
      for (int i = 0; i < 4; ++i)
        if (!zone[k]->neighbor(i)->tds_data().is_in_conflict()) {
          next.emplace_back(zone[k], i);
          next_quality.push_back(cone_quality(x, next.back()));
        }
    boundary.swap(next);
    quality_of.swap(next_quality);
    if (hides_vertex(zone, boundary, vh, zone_)) {
      out.push_back(-1);
      break;
    }
    out.push_back(*std::min_element(quality_of.begin(), quality_of.end()));
  }
  for (CH c : zone) c->tds_data().clear();
  return out;
}

// The best allowed move of v: the radius whose new cells have the largest
// smallest dihedral angle, above the cells it replaces and above `move`'s.
// False when none.
bool Mesher::best_pump(int v, PumpMove& move) {
  const double rmax = pumping_radius_bound(v);  // fills star_
  const double r0 = records_[v].radius;
  if (!(rmax > r0)) return false;
  struct Candidate {
    double quality, radius;
  };
  // The zone only grows with the radius: once a vertex would be hidden or
  // the hull is reached, it stays so. A move must beat move.quality, which
  // is at least the sliver's angle and so the replaced cells' minimum.
  std::vector<Candidate> candidates;
  const std::vector<double> radii = pump_radii(v, r0, rmax);
  const std::vector<double> qualities = pump_qualities(v, radii);
  for (size_t i = 0; i < qualities.size(); ++i)
    if (qualities[i] > move.quality) candidates.push_back({qualities[i], radii[i]});
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(b.quality, a.radius) < std::tie(a.quality, b.radius);
  });
  for (size_t i = 0; i < candidates.size() && i < kSurfaceTries; ++i) {
    const Candidate& c = candidates[i];
    const WP wp(to_cgal(records_[v].p), c.radius * c.radius);
    find_pump_zone(v, wp, zone_);
    if (!pump_keeps_surface(v, wp, zone_)) {
      ++result_.stats.exude_rejected;
      continue;
    }
    move = {v, c.radius, c.quality};
    return true;
  }
  return false;
}

void Mesher::exude_slivers() {
  phase_ = "exude";
  const double start = seconds();
  const double deadline =
      std::min(start + params_.budgets.exude_time_share * start, params_.budgets.time_limit_s);
  const double bound = params_.criteria.sliver_bound;
  SliverQueue queue(bound);
  const long slivers = fill_sliver_queue(queue);
  if (result_.stats.seconds_exude == 0) result_.stats.exude_slivers = slivers;  // the first pass's
  std::vector<unsigned char> pumps(records_.size(), 0);
  long steps = 0;
  while (!queue.empty()) {
    if ((++steps & 15) == 0 && seconds() > deadline) {
      result_.stats.exude_timed_out = 1;  // the output then depends on the machine's speed
      break;
    }
    const SliverItem item = queue.top();
    queue.pop();
    if (!holds(item) || item.cell->info().id < 0) continue;
    PumpMove move{-1, 0, item.angle};
    for (int u : item.ids)
      if (pumpable(u) && pumps[u] < kMaxPumps) best_pump(u, move);
    if (move.v < 0) continue;
    find_pump_zone(move.v, WP(to_cgal(records_[move.v].p), move.radius * move.radius), zone_);
    pump(move.v, move.radius, zone_);
    ++pumps[move.v];
    ++result_.stats.exude_pumps;
    for (CH s : star_) consider_sliver(queue, s);
  }
  long below = 0;
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c)
    below += c->info().id >= 0 && cell_dihedral(c) < bound;
  result_.stats.exude_remaining = below;
  result_.stats.seconds_exude += seconds() - start;
}

}  // namespace delpsc::mesher
