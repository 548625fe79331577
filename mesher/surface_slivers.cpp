// Slivers lying flat on the surface: a tetrahedron two of whose facets are
// restricted triangles of one patch (four nearly cocircular samples, the
// surface folding over the tet). No weight pumping removes it while those
// facets stay, so the surface has to change: the realising point x of its
// largest restricted facet (the centre of its surface Delaunay ball) is
// inserted, as size refinement would with a smaller lambda. This is
// refinement by DelPSC's own rule (Mesh2Complex then repairs the Disk
// Condition), so the output is still the restricted Delaunay complex of its
// weighted points. Only facets above a floor are refined
// (surface_sliver_floor()), which bounds the number of points.
#include <algorithm>

#include "mesher/detail/mesher.h"
#include "mesher/tet_quality.h"

namespace delpsc::mesher {
namespace {

constexpr double kMinSize = 0.2;

struct FlatTet {
  double angle;
  std::array<int, 4> ids;
  CH cell;
};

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

int Mesher::refine_surface_slivers(double bound) {
  std::vector<FlatTet> flat;
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) {
    if (c->info().id < 0 || !c->info().maybe_restricted) continue;
    const double angle = cell_dihedral(c);
    if (angle >= bound || !folds(restricted_facets_of(c))) continue;
    std::array<int, 4> ids;
    for (int i = 0; i < 4; ++i) ids[i] = c->vertex(i)->info().id;
    std::sort(ids.begin(), ids.end());
    flat.push_back({angle, ids, c});
  }
  std::sort(flat.begin(), flat.end(), [](const FlatTet& a, const FlatTet& b) {
    return std::tie(a.angle, a.ids) < std::tie(b.angle, b.ids);
  });
  int inserted = 0;
  for (const FlatTet& t : flat) {
    if (out_of_budget()) break;
    // Still there? (An earlier insertion may have destroyed it.)
    if (!rt_.tds().cells().is_used(t.cell)) continue;
    std::array<int, 4> now;
    for (int i = 0; i < 4; ++i) now[i] = t.cell->vertex(i)->info().id;
    std::sort(now.begin(), now.end());
    if (now != t.ids) continue;
    const Hit* best = nullptr;
    Key best_key{};
    double best_size = 0;
    for (const auto& [i, entry] : restricted_facets_of(t.cell)) {
      const Key k = key_of(Facet(t.cell, i));
      for (const Hit& h : entry->hits) {
        const double size = hit_size(k, h);
        if (size > best_size || (size == best_size && k < best_key)) best = &h, best_key = k, best_size = size;
      }
    }
    if (!best || best_size <= surface_sliver_floor(t.cell, best->x)) continue;
    const Hit h = *best;
    if (insert_point(h.x, refinement_record(h.x, 2, h.patch), t.cell, nullptr) == VH()) continue;
    ++inserted;
  }
  result_.stats.surface_sliver_points += inserted;
  return inserted;
}

}  // namespace delpsc::mesher
