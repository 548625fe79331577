// Slivers the surface holds in place, which no weight pumping, relocation
// or volume point removes while the restricted facets stay, so the surface
// has to change:
// - flat on the surface: two facets of the tet are restricted triangles of
//   one patch (four nearly cocircular samples, the surface folding over it);
//   the realising point x of its largest restricted facet (the centre of its
//   surface Delaunay ball) is inserted. Only facets above a floor are
//   refined (surface_sliver_floor()), which bounds the number of points.
// - across a slab: four unweighted samples of patches facing each other
//   across a volume thinner than their spacing (inside a small dihedral
//   angle), no facet restricted. Both sides are sampled alike, so the
//   samples nearly mirror each other and two mirrored pairs are cocircular;
//   any volume point there would change the surface. The largest restricted
//   facet around its vertices gets its point, on one side only, which breaks
//   the mirror. Only below kSlabBound, one point per tet and round.
// Either is refinement by DelPSC's own rule, as size refinement would with
// a smaller lambda (Mesh2Complex then repairs the Disk Condition), so the
// output is still the restricted Delaunay complex of its weighted points.
#include <algorithm>
#include <optional>

#include "mesher/detail/mesher.h"
#include "mesher/tet_quality.h"

namespace delpsc::mesher {
namespace {

constexpr double kMinSize = 0.2;
// Degrees. Slab tets below the sliver bound (15) got points in the quality
// corpus too, but the points lowered the minimum elsewhere (anchor coarse
// 8.7 -> 3.4 degrees, cone-5deg 6.5 -> 3.8): slabs get them only where a
// tet is useless to a solver.
constexpr double kSlabBound = 1.0;

}  // namespace

// The restricted facets of c, as (facet index, entry).
Mesher::CellFacets Mesher::restricted_facets_of(CH c) const {
  CellFacets out;
  for (int i = 0; i < 4; ++i) {
    if (!((c->info().maybe_restricted >> i) & 1) || !finite_facet(Facet(c, i))) continue;
    auto it = restricted_.find(key_of(Facet(c, i)));
    if (it != restricted_.end()) out.emplace_back(i, &it->second);
  }
  return out;
}

// Whether all four vertices are unweighted surface samples (with no
// restricted facet: a tet across a volume thinner than their spacing).
bool Mesher::unweighted_samples(CH c) const {
  for (int i = 0; i < 4; ++i) {
    const VertexRecord& r = records_[c->vertex(i)->info().id];
    if (r.dim != 2 || r.radius > 0) return false;
  }
  return true;
}

namespace {
// Whether two of the facets share a patch.
template <class Facets>
bool folds(const Facets& facets) {
  for (size_t a = 0; a < facets.size(); ++a)
    for (size_t b = a + 1; b < facets.size(); ++b)
      for (const Hit& x : facets[a].second->hits)
        for (const Hit& y : facets[b].second->hits)
          if (x.patch == y.patch) return true;
  return false;
}
}  // namespace

// The smallest facet refined for a flat tet c: kMinSize * lambda, or less
// next to a protecting ball, where the samples are spaced by the ball's
// radius rather than by lambda (a fold at a curve). Every point inserted is
// at least the floor from every vertex, and the floor is at least the
// smallest ball's radius, so their number stays bounded.
double Mesher::surface_sliver_floor(CH c, const Point3& x) const {
  double floor = kMinSize * size_bound(x);
  double radius = 0;
  for (int i = 0; i < 4; ++i) radius = std::max(radius, records_[c->vertex(i)->info().id].radius);
  return radius > 0 ? std::min(floor, radius) : floor;
}

// The slivers to refine, worst first.
std::vector<Mesher::FlatTet> Mesher::flat_tets(double bound) const {
  std::vector<FlatTet> flat;
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) {
    if (c->info().id < 0) continue;
    const double angle = cell_dihedral(c);
    if (angle >= bound) continue;
    const CellFacets facets = restricted_facets_of(c);
    const bool across = facets.empty() && angle < kSlabBound && unweighted_samples(c);
    if (!across && !folds(facets)) continue;
    std::array<int, 4> ids;
    for (int i = 0; i < 4; ++i) ids[i] = c->vertex(i)->info().id;
    std::sort(ids.begin(), ids.end());
    flat.push_back({angle, ids, c, across});
  }
  std::sort(flat.begin(), flat.end(), [](const FlatTet& a, const FlatTet& b) {
    return std::tie(a.angle, a.ids) < std::tie(b.angle, b.ids);
  });
  return flat;
}

// The hit of the largest restricted facet of the cells (ties by key).
std::optional<Hit> Mesher::largest_hit(const std::vector<CH>& cells, double* size) const {
  const Hit* best = nullptr;
  Key best_key{};
  double best_size = 0;
  for (CH c : cells)
    for (const auto& [i, entry] : restricted_facets_of(c)) {
      const Key k = key_of(Facet(c, i));
      for (const Hit& h : entry->hits) {
        const double hs = hit_size(k, h);
        if (hs > best_size || (hs == best_size && k < best_key)) best = &h, best_key = k, best_size = hs;
      }
    }
  if (!best) return std::nullopt;
  *size = best_size;
  return *best;
}

int Mesher::refine_surface_slivers(double bound) {
  int inserted = 0;
  std::vector<CH> around;
  for (const FlatTet& t : flat_tets(bound)) {
    if (out_of_budget()) break;
    // Still there? (An earlier insertion may have destroyed it.)
    if (!rt_.tds().cells().is_used(t.cell)) continue;
    std::array<int, 4> now;
    for (int i = 0; i < 4; ++i) now[i] = t.cell->vertex(i)->info().id;
    std::sort(now.begin(), now.end());
    if (now != t.ids) continue;
    // A slab's tet has no facet of its own: the facets around its vertices.
    around.assign(1, t.cell);
    if (t.across) {
      around.clear();
      for (int i = 0; i < 4; ++i) rt_.incident_cells(t.cell->vertex(i), std::back_inserter(around));
    }
    double size = 0;
    const std::optional<Hit> h = largest_hit(around, &size);
    if (!h || (!t.across && size <= surface_sliver_floor(t.cell, h->x))) continue;
    if (insert_point(h->x, refinement_record(h->x, 2, h->patch), t.cell, nullptr) == VH()) continue;
    ++inserted;
  }
  result_.stats.surface_sliver_points += inserted;
  return inserted;
}

}  // namespace delpsc::mesher
