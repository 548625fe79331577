// Moving an unweighted point in the triangulation: its star is removed,
// the point inserted at its new place, and the restricted facets of every
// cell made recomputed against those of every cell destroyed, so the caller
// learns whether the restricted surface stayed as it was. The point keeps its
// id (and its record); its vertex handle is new.
#include <algorithm>
#include <stdexcept>

#include "mesher/detail/mesher.h"

namespace delpsc::mesher {

Mesher::MoveOutcome Mesher::move_volume_point(int v, const Point3& x) {
  MoveOutcome out;
  OldFacets& old = old_;
  old.clear();
  VertexRecord& r = records_[v];
  star_.clear();
  rt_.incident_cells(r.vh, std::back_inserter(star_));
  out.old_quality = labelled_quality(star_);
  for (CH c : star_) take_restricted(c, old);
  std::vector<CH> fresh;  // the hole's new cells, unlabelled (-2)
  rt_.remove_and_give_new_cells(r.vh, std::back_inserter(fresh));
  const WP wp(to_cgal(x), 0.0);
  RT::Locate_type lt;
  int li, lj;
  const CH at = rt_.locate(wp, lt, li, lj, fresh.front());
  std::vector<Facet>& boundary = conflict_boundary_;
  std::vector<CH>& zone = conflict_cells_;
  boundary.clear();
  zone.clear();
  rt_.find_conflicts(wp, at, std::back_inserter(boundary), std::back_inserter(zone));
  // may_move_to() keeps x off every vertex and out of every ball.
  if (lt == RT::VERTEX || zone.empty()) throw std::logic_error("move_volume_point: the new place is taken");
  out.old_quality = std::min(out.old_quality, labelled_quality(zone));
  for (CH c : zone) take_restricted(c, old);
  // The hole's cells outside the zone stay; the zone's are replaced.
  std::vector<CH> made;
  std::vector<CH> sorted_zone = zone;
  std::sort(sorted_zone.begin(), sorted_zone.end());
  for (CH c : fresh)
    if (!std::binary_search(sorted_zone.begin(), sorted_zone.end(), c)) made.push_back(c);
  const VH vh = rt_.insert_in_hole(wp, zone.begin(), zone.end(), boundary.front().first, boundary.front().second);
  vh->info().id = v;
  r.vh = vh;
  r.p = x;
  rt_.incident_cells(vh, std::back_inserter(made));
  store_cells_facets(made, old);
  out.surface_kept = !surface_changed_ && gone(old).empty();
  star_ = std::move(made);
  label_star();
  out.new_quality = labelled_quality(star_);
  return out;
}

}  // namespace delpsc::mesher
