// Stage 4a of tbp: the Voronoi edges (k = 1). (1,2) an edge meets a patch at
// most once; (1,3) it meets a volume in at most one segment; P2. Also the
// restricted triangles (edges meeting a patch) and tets (Voronoi vertices
// inside a volume).

#include "verify/tbp/tbp.h"

namespace delpsc::tbp {
namespace {

// Crossings per patch, by patch (each a point of one triangle's interior:
// the moved input meets no Voronoi edge on a triangle's boundary).
std::map<int, int> crossings_per_patch(const InputComplex& in, const Crossings& x, int f) {
  std::map<int, int> n;
  for (int h = 0; h < x.count(f); ++h) n[in.tri_patch[x.tri(f, h)]]++;
  return n;
}

// Pieces of the edge inside volume v, from its ends and its crossings of bd v.
int pieces_in_volume(const Psc& psc, const std::map<int, int>& per_patch, int ends, int v) {
  int crossings = 0;
  for (const auto& [p, n] : per_patch) {
    const auto& sides = psc.patches[p].volumes;
    if ((sides[0] == v) != (sides[1] == v)) crossings += n;
  }
  return (ends + crossings + 1) / 2;
}

}  // namespace

void judge_voronoi_edges(Judge& j, const PowerDiagram& d, const InputComplex& in, const Crossings& x, Restricted& rs) {
  const Psc& psc = j.ctx.psc;
  const int nvol = static_cast<int>(psc.volumes.size());
  for (int c = 0; c < d.cell_count(); ++c)
    if (d.finite(c) && x.cell_volume[c] >= 0) rs.tets.push_back({sorted_key(d.cells[c]), x.cell_volume[c]});
  std::sort(rs.tets.begin(), rs.tets.end());
  rs.patch_triangles.assign(psc.patches.size(), {});
  for (int f = 0; f < static_cast<int>(d.edges.size()); ++f) {
    if (x.count(f) == 0) continue;  // inside one volume or none: nothing to judge
    const auto& key = d.edges[f].key;
    const std::vector<int> simplex(key.begin(), key.end());
    const std::string face = "the Voronoi edge dual to triangle " + simplex_text(key);
    const auto per_patch = crossings_per_patch(in, x, f);
    std::vector<Elem> met;
    for (const auto& [p, n] : per_patch) {
      rs.patch_triangles[p].insert(key);
      met.push_back({2, p});
      if (n > 1)
        j.violation(1, 2, "edge-meets-patch-more-than-once", patch_name(p), simplex,
                    face + " meets " + patch_name(p) + " " + std::to_string(n) + " times");
    }
    const int end_a = x.cell_volume[d.edges[f].c0], end_b = x.cell_volume[d.edges[f].c1];
    for (int v = 0; v < nvol; ++v) {
      const int pieces = pieces_in_volume(psc, per_patch, (end_a == v) + (end_b == v), v);
      if (pieces > 0) met.push_back({3, v});
      if (pieces > 1)
        j.violation(1, 3, "edge-meets-volume-in-several-pieces", volume_name(v), simplex,
                    face + " meets " + volume_name(v) + " in " + std::to_string(pieces) + " pieces");
    }
    j.p2(1, std::move(met), simplex, face);
  }
}

}  // namespace delpsc::tbp
