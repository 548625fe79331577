// Moving an unweighted point in the triangulation, and moving it back: its
// star is removed and the point inserted at its new place (it keeps its id
// and record; its vertex handle is new). A move is judged by the quality of
// the cells it makes first, labelled as if every restricted facet stayed,
// and only when that rose are the restricted facets of the new cells
// recomputed against the old ones. Moving back gives the same cells again
// (the regular triangulation of a point set is unique), so their restricted
// facets are put back from those taken, not recomputed, unless the move had
// stored new ones.
#include <algorithm>
#include <stdexcept>

#include "mesher/detail/mesher.h"
#include "mesher/detail/old_facets.h"

namespace delpsc::mesher {

// Moves v to x; `old` receives the restricted facets of the cells replaced
// (sorted by key), old_quality (when asked) their smallest labelled dihedral
// angle. Returns the cells made, unlabelled.
std::vector<CH> Mesher::shift_point(int v, const Point3& x, OldFacets& old, double* old_quality) {
  old.clear();
  VertexRecord& r = records_[v];
  star_.clear();
  rt_.incident_cells(r.vh, std::back_inserter(star_));
  if (old_quality) *old_quality = labelled_quality(star_);
  for (CH c : star_) take_restricted(c, old);
  std::vector<CH> fresh;  // the hole's new cells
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
  if (lt == RT::VERTEX || zone.empty()) throw std::logic_error("shift_point: the new place is taken");
  if (old_quality) *old_quality = std::min(*old_quality, labelled_quality(zone));
  for (CH c : zone) take_restricted(c, old);
  std::sort(old.begin(), old.end(), key_less);
  // The hole's cells outside the zone stay; the zone's are replaced.
  std::vector<CH> made;
  std::sort(zone.begin(), zone.end());
  for (CH c : fresh)
    if (!std::binary_search(zone.begin(), zone.end(), c)) made.push_back(c);
  const VH vh = rt_.insert_in_hole(wp, zone.begin(), zone.end(), boundary.front().first, boundary.front().second);
  vh->info().id = v;
  r.vh = vh;
  r.p = x;
  rt_.incident_cells(vh, std::back_inserter(made));
  return made;
}

// Entries without hits for the facets of `cells` restricted before: enough
// for label_star() to stop at them, as it would if the surface stayed.
void Mesher::mark_kept_facets(const std::vector<CH>& cells, const OldFacets& saved) {
  for (CH c : cells)
    for (int i = 0; i < 4; ++i) {
      const Facet f(c, i);
      if (!finite_facet(f)) continue;
      const Key k = key_of(f);
      if (!std::binary_search(saved.begin(), saved.end(), std::pair<Key, Hits>{k, Hits()}, key_less)) continue;
      restricted_.at_or_new(k).cell = c;
      c->info().maybe_restricted |= static_cast<unsigned char>(1u << i);
      const CH n = c->neighbor(i);
      n->info().maybe_restricted |= static_cast<unsigned char>(1u << n->index(c));
    }
}

Mesher::MoveOutcome Mesher::try_move(int v, const Point3& x, OldFacets& saved) {
  MoveOutcome out;
  std::vector<CH> made = shift_point(v, x, saved, &out.old_quality);
  mark_kept_facets(made, saved);
  star_ = std::move(made);
  label_star();
  out.new_quality = labelled_quality(star_);
  if (!(out.new_quality > out.old_quality)) return out;
  for (const auto& [k, h] : saved) restricted_.erase(k);  // the marks above
  store_cells_facets(star_, saved);
  out.surface_checked = true;
  out.surface_kept = !surface_changed_ && gone(saved).empty();
  return out;
}

// `recompute`: the move stored its own facets (saved was consumed).
void Mesher::move_back(int v, const Point3& x, OldFacets& saved, bool recompute) {
  OldFacets taken;
  std::vector<CH> made = shift_point(v, x, taken, nullptr);
  if (recompute) store_cells_facets(made, taken);
  else restore_facets(made, saved, taken);
  star_ = std::move(made);
  label_star();
}

// The facets of `cells` get their entries back: from `saved` (taken by the
// move), else from `taken` (taken by this undo from cells the move had left).
void Mesher::restore_facets(const std::vector<CH>& cells, OldFacets& saved, OldFacets& taken) {
  for (CH c : cells)
    for (int i = 0; i < 4; ++i) {
      const Facet f(c, i);
      if (!finite_facet(f)) continue;
      const Key k = key_of(f);
      std::pair<Key, Hits>* e = find_key(saved, k);
      if (!e) e = find_key(taken, k);
      if (!e) continue;
      Entry& entry = restricted_.at_or_new(k);
      entry.hits = std::move(e->second);
      entry.cell = c;
      c->info().maybe_restricted |= static_cast<unsigned char>(1u << i);
      const CH n = c->neighbor(i);
      n->info().maybe_restricted |= static_cast<unsigned char>(1u << n->index(c));
    }
}

}  // namespace delpsc::mesher
