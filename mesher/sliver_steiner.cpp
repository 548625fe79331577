// Steiner volume points for the slivers relocation and exudation leave
// (most have surface samples and balls only, which neither may move): an
// unweighted point at the tetrahedron's orthocentre, or between it and the
// centroid, or at the centroid, worst tetrahedron first. A point is inserted
// only when it lies in the tetrahedron's volume, outside 2r of every
// protecting ball (Mesh3Complex's rule for volume points; its cell then
// meets no curve) and twice a pumped neighbour's radius away (exudation's
// bound on pumped radii still holds), when the smallest dihedral angle of
// the cells it makes beats that of the cells it replaces, and when every
// restricted facet keeps its patches and no new one appears
// (pump_keeps_surface(), judged before any change). The output is then
// still the restricted Delaunay complex of its weighted points, with the
// Disk Condition read off the same facets. The work is bounded by counts.
#include <algorithm>

#include "mesher/detail/mesher.h"
#include "mesher/tet_quality.h"

namespace delpsc::mesher {
namespace {

// Tetrahedra tried, as a multiple of those below the bound at the start
// (the cells a point makes are queued again).
constexpr long kTriesPerSliver = 2;

}  // namespace

std::vector<Point3> Mesher::steiner_candidates(CH c) const {
  Point3 centroid{0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) centroid[k] += records_[c->vertex(i)->info().id].p[k] / 4;
  const Point3 o = from_cgal(ortho(c));
  const Point3 mid{(o[0] + centroid[0]) / 2, (o[1] + centroid[1]) / 2, (o[2] + centroid[2]) / 2};
  return {o, mid, centroid};
}

// Whether a point may go to x, in volume `volume`; fills zone_ with its
// conflict zone when so.
bool Mesher::steiner_allowed(const Point3& x, int volume, CH hint) {
  if (!(clearance_from_balls(x) > 0) || domain_.volume_of(to_cgal(x)) != volume) return false;
  const WP wp(to_cgal(x), 0.0);
  RT::Locate_type lt;
  int li, lj;
  const CH at = rt_.locate(wp, lt, li, lj, hint);
  if (lt == RT::VERTEX) return false;
  zone_.cells.clear();
  zone_.boundary.clear();
  rt_.find_conflicts(wp, at, std::back_inserter(zone_.boundary), std::back_inserter(zone_.cells));
  if (zone_.cells.empty() || zone_.boundary.empty()) return false;
  for (CH z : zone_.cells)
    for (int i = 0; i < 4; ++i) {
      const VH u = z->vertex(i);
      if (rt_.is_infinite(u)) continue;
      const VertexRecord& q = records_[u->info().id];
      if (q.ball < 0 && q.radius > 0 && distance(x, q.p) < 2 * q.radius) return false;
    }
  return true;
}

// The first candidate of the sliver's cell that is allowed, raises the
// local minimum and keeps the surface is inserted; false when none.
bool Mesher::steiner_for(const SliverItem& item) {
  MeshStats& stats = result_.stats;
  const int volume = item.cell->info().id;
  for (const Point3& x : steiner_candidates(item.cell)) {
    if (!steiner_allowed(x, volume, item.cell)) continue;
    double old_quality = 180;
    const double quality = zone_quality(x, zone_, old_quality);
    if (!(quality > old_quality)) {
      ++stats.steiner_worse;
      continue;
    }
    const int id = static_cast<int>(records_.size());
    const WP wp(to_cgal(x), 0.0);
    if (!pump_keeps_surface(id, wp, zone_)) {
      ++stats.steiner_rejected;
      continue;
    }
    OldFacets& old = old_;
    old.clear();
    take_zone_restricted(zone_.cells, old);
    add_record(refinement_record(x, 3, volume));
    in_dirty_.push_back(false);
    const Facet& f = zone_.boundary.front();
    const VH vh = rt_.insert_in_hole(wp, zone_.cells.begin(), zone_.cells.end(), f.first, f.second);
    vh->info().id = id;
    records_[id].vh = vh;
    star_.clear();
    rt_.incident_cells(vh, std::back_inserter(star_));
    store_cells_facets(star_, old);
    if (surface_changed_ || !gone(old).empty()) ++stats.steiner_surface_changes;  // never, pump_keeps_surface() said so
    label_star();
    ++stats.steiner_points;
    return true;
  }
  return false;
}

// Worst tetrahedron first; the cells a point makes are queued again.
void Mesher::insert_steiner_points() {
  phase_ = "steiner";
  const double start = seconds();
  SliverQueue queue(params_.criteria.sliver_bound);
  const long slivers = fill_sliver_queue(queue);
  result_.stats.steiner_slivers += slivers;
  for (long tries = 0; !queue.empty() && tries < kTriesPerSliver * slivers && !out_of_budget();) {
    const SliverItem item = queue.top();
    queue.pop();
    if (!holds(item) || item.cell->info().id < 0) continue;
    ++tries;
    if (steiner_for(item))
      for (CH c : star_) consider_sliver(queue, c);
  }
  result_.stats.seconds_steiner += seconds() - start;
}

}  // namespace delpsc::mesher
