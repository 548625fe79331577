// Stage 4b of tbp: the curves (j = 1), from the walks of their edges.
// (3,1) a Voronoi cell meets a curve in one arc (a closed curve inside one
// cell is a loop); (2,1) a Voronoi facet meets a curve at most once. Also
// the restricted edges (facets a curve crosses).
#include <algorithm>

#include "verify/tbp/tbp.h"

namespace delpsc::tbp {
namespace {

// The cells a curve passes through, in order along it (consecutive repeats
// dropped); empty when its first vertex has no cell.
std::vector<int> cells_along(const Curve& curve, const InputComplex& in, const Walks& w) {
  const int n = static_cast<int>(curve.vertices.size());
  std::vector<int> seq;
  if (curve.edge_count() <= 0) seq.push_back(w.vcell[curve.vertices[0]]);
  for (int s = 0; s < curve.edge_count(); ++s) {
    const int u = curve.vertices[s], v = curve.vertices[(s + 1) % n];
    const int e = in.find_edge(u, v);
    std::vector<int> part(w.cells.begin() + w.off[e], w.cells.begin() + w.off[e + 1]);
    if (u > v) std::reverse(part.begin(), part.end());
    for (int x : part)
      if (seq.empty() || seq.back() != x) seq.push_back(x);
  }
  if (!seq.empty() && seq[0] < 0) return {};
  return seq;
}

}  // namespace

void judge_curves(Judge& j, const InputComplex& in, const Walks& w, Restricted& rs) {
  const Psc& psc = j.ctx.psc;
  std::map<std::pair<std::array<int, 2>, int>, int> crossings;  // ((u, v), curve) -> count
  rs.curve_edges.assign(psc.curves.size(), {});
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    const Curve& curve = psc.curves[c];
    if (curve.vertices.empty()) continue;
    const int ci = static_cast<int>(c);
    const std::vector<int> seq = cells_along(curve, in, w);
    if (seq.empty()) continue;
    for (size_t i = 1; i < seq.size(); ++i) {
      const auto key = edge_key(seq[i - 1], seq[i]);
      crossings[{key, ci}]++;
      rs.curve_edges[c].insert(key);
    }
    // Runs of each owner along the curve: the arcs of its cell on the curve.
    std::vector<int> runs = seq;
    if (curve.closed && runs.size() > 1 && runs.front() == runs.back()) runs.pop_back();
    if (curve.closed && runs.size() == 1)
      j.violation(3, 1, "cell-meets-curve-in-a-loop", curve_name(ci), {runs[0]},
                  "the Voronoi cell of vertex " + std::to_string(runs[0]) + " holds all of the closed " + curve_name(ci) +
                      ": a loop, not an arc");
    std::map<int, int> arcs;
    for (int v : runs) arcs[v]++;
    for (const auto& [v, k] : arcs) {
      rs.cell_curves[v].insert(ci);
      if (k > 1)
        j.violation(3, 1, "cell-meets-curve-in-several-arcs", curve_name(ci), {v},
                    "the Voronoi cell of vertex " + std::to_string(v) + " meets " + curve_name(ci) + " in " +
                        std::to_string(k) + " arcs");
    }
  }
  for (const auto& [kc, k] : crossings)
    if (k > 1)
      j.violation(2, 1, "facet-meets-curve-more-than-once", curve_name(kc.second), {kc.first[0], kc.first[1]},
                  "the Voronoi facet dual to edge " + simplex_text(kc.first) + " meets " + curve_name(kc.second) + " " +
                      std::to_string(k) + " times");
  for (const auto& [kc, k] : crossings) rs.facet_curves[kc.first].push_back(kc.second);
}

}  // namespace delpsc::tbp
