// Stage 4a of tbp: the Voronoi edges (k = 1). (1,2) an edge meets a patch at
// most once; (1,3) it meets a volume in at most one segment; P2. Also the
// restricted triangles (edges meeting a patch) and tets (Voronoi vertices
// inside a volume).
#include <algorithm>
#include <cmath>

#include "verify/tbp/tbp.h"

namespace delpsc::tbp {
namespace {

// Crossings per patch, merged where the edge passes through a shared triangle edge or vertex.
std::map<int, std::vector<double>> crossings_per_patch(const InputComplex& in, const EdgeHits& eh) {
  std::map<int, std::vector<double>> per_patch;
  for (const auto& [t, tt] : eh.hits) per_patch[in.tri_patch[t]].push_back(tt);
  std::map<int, std::vector<double>> merged;
  for (auto& [p, ts] : per_patch) {
    std::sort(ts.begin(), ts.end());
    for (double t : ts)
      if (merged[p].empty() || t - merged[p].back() > eh.merge) merged[p].push_back(t);
  }
  return merged;
}

// Pieces of the edge inside volume v, from its ends and its crossings of bd v.
int pieces_in_volume(const Psc& psc, const std::map<int, std::vector<double>>& merged, double merge, int ends, int v) {
  std::vector<double> ts;
  for (const auto& [p, pts] : merged) {
    const auto& sides = psc.patches[p].volumes;
    if ((sides[0] == v) != (sides[1] == v)) ts.insert(ts.end(), pts.begin(), pts.end());
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end(), [&](double a, double b) { return std::abs(a - b) <= merge; }), ts.end());
  return (ends + static_cast<int>(ts.size()) + 1) / 2;
}

}  // namespace

void judge_voronoi_edges(Judge& j, const PowerDiagram& d, const InputComplex& in, const Crossings& x, Restricted& rs) {
  const Psc& psc = j.ctx.psc;
  const int nvol = static_cast<int>(psc.volumes.size());
  for (int c = 0; c < d.cell_count(); ++c)
    if (d.finite(c) && x.cell_volume[c] >= 0) rs.tets[sorted_key(d.cells[c])] = x.cell_volume[c];
  rs.patch_triangles.assign(psc.patches.size(), {});
  rs.edge_patch_hits.assign(d.edges.size(), {});
  for (size_t f = 0; f < d.edges.size(); ++f) {
    const EdgeHits& eh = x.edges[f];
    if (eh.hits.empty()) continue;  // inside one volume or none: nothing to judge
    const auto& key = d.edges[f].key;
    const std::vector<int> simplex(key.begin(), key.end());
    const std::string face = "the Voronoi edge dual to triangle " + simplex_text(key);
    const auto merged = crossings_per_patch(in, eh);
    std::vector<Elem> met;
    for (const auto& [p, ts] : merged) {
      rs.patch_triangles[p].insert(key);
      met.push_back({2, p});
      rs.edge_patch_hits[f].push_back({p, static_cast<int>(ts.size())});
      if (ts.size() > 1)
        j.violation(1, 2, "edge-meets-patch-more-than-once", patch_name(p), simplex,
                    face + " meets " + patch_name(p) + " " + std::to_string(ts.size()) + " times");
    }
    const int end_a = x.cell_volume[d.edges[f].c0], end_b = x.cell_volume[d.edges[f].c1];
    for (int v = 0; v < nvol; ++v) {
      const int pieces = pieces_in_volume(psc, merged, eh.merge, (end_a == v) + (end_b == v), v);
      if (pieces > 0) met.push_back({3, v});
      if (pieces > 1)
        j.violation(1, 3, "edge-meets-volume-in-several-pieces", volume_name(v), simplex,
                    face + " meets " + volume_name(v) + " in " + std::to_string(pieces) + " pieces");
    }
    j.p2(1, std::move(met), simplex, face);
  }
}

}  // namespace delpsc::tbp
