// Stage 2 of tbp: the input as a complex (triangles, edges, vertices) and
// every input edge walked through the power diagram with exact, perturbed
// signs (power_predicates.h), which gives exactly the cells each input vertex
// and edge lies in and the crossings of input edges with Voronoi facets
// (b-nodes).
#include <algorithm>

#include "verify/tbp/tbp.h"

namespace delpsc::tbp {

std::string elem_name(const Elem& e) { return element_name(static_cast<Stratum>(e.first), e.second); }

namespace {
bool has(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }
}  // namespace

Closure::Closure(const Psc& p, const Incidences& i) : inc(i) {
  volume_corners.resize(p.volumes.size());
  volume_curves.resize(p.volumes.size());
  for (size_t v = 0; v < p.volumes.size(); ++v)
    for (int pa : i.volume_patches[v]) {
      volume_corners[v].insert(i.patch_corners[pa].begin(), i.patch_corners[pa].end());
      volume_curves[v].insert(i.patch_touching_curves[pa].begin(), i.patch_touching_curves[pa].end());
    }
}

bool Closure::contains(const Elem& high, const Elem& low) const {
  if (high == low) return true;
  if (low.first >= high.first) return false;
  if (low.first == 0) {
    if (high.first == 1) return inc.curve_corners[high.second][0] == low.second || inc.curve_corners[high.second][1] == low.second;
    if (high.first == 2) return has(inc.patch_corners[high.second], low.second);
    return volume_corners[high.second].count(low.second) > 0;
  }
  if (low.first == 1) {
    if (high.first == 2) return has(inc.patch_touching_curves[high.second], low.second);
    return volume_curves[high.second].count(low.second) > 0;
  }
  return has(inc.volume_patches[high.second], low.second);
}

int InputComplex::find_edge(int a, int b) const {
  const auto k = edge_key(a, b);
  return static_cast<int>(std::lower_bound(edges.keys.begin(), edges.keys.end(), k) - edges.keys.begin());
}

InputComplex build_input_complex(const Psc& psc) {
  InputComplex in;
  in.tri_offset.assign(psc.patches.size() + 1, 0);
  for (size_t p = 0; p < psc.patches.size(); ++p)
    in.tri_offset[p + 1] = in.tri_offset[p] + static_cast<int>(psc.patches[p].triangles.size());
  const int ntris = in.tri_offset.back();
  in.tri_patch.resize(ntris);
  in.tri_verts.resize(ntris);
  in.tri_proper.assign(ntris, 0);
  std::vector<std::pair<std::array<int, 2>, int>> edge_items;
  for (size_t p = 0; p < psc.patches.size(); ++p)
    for (size_t i = 0; i < psc.patches[p].triangles.size(); ++i) {
      const int t = in.tri_offset[p] + static_cast<int>(i);
      const auto& tv = psc.patches[p].triangles[i];
      in.tri_patch[t] = static_cast<int>(p);
      in.tri_verts[t] = tv;
      in.tri_proper[t] = !points_collinear(psc.vertices[tv[0]], psc.vertices[tv[1]], psc.vertices[tv[2]]);
      if (!in.tri_proper[t]) continue;
      for (int k = 0; k < 3; ++k) edge_items.push_back({edge_key(tv[k], tv[(k + 1) % 3]), t});
    }
  for (const Curve& curve : psc.curves) {
    const int n = static_cast<int>(curve.vertices.size());
    for (int s = 0; s < curve.edge_count(); ++s)
      edge_items.push_back({edge_key(curve.vertices[s], curve.vertices[(s + 1) % n]), -1});
  }
  in.edges = group_keys(std::move(edge_items));
  in.edge_tris.resize(in.edges.keys.size());
  for (size_t e = 0; e < in.edges.keys.size(); ++e)
    for (int t : in.edges.owners[e])
      if (t >= 0) in.edge_tris[e].push_back(t);
  in.vertex_tris.resize(psc.vertices.size());
  for (int t = 0; t < ntris; ++t)
    if (in.tri_proper[t])
      for (int v : in.tri_verts[t]) in.vertex_tris[v].push_back(t);
  return in;
}

int locate(const PowerDiagram& d, const Point3& x, int start, PredicateStats* stats) {
  // From CGAL's answer (a hint), to a neighbour closer in power while there
  // is one: power strictly drops, and a vertex no neighbour beats holds x
  // (its cell is cut out by its neighbours' bisectors).
  int cur = start;
  for (bool moved = true; moved;) {
    moved = false;
    for (int k = d.adj_off[cur]; k < d.adj_off[cur + 1] && !moved; ++k)
      if (power_side(d.sites[d.adj[k]], d.sites[cur], x, stats) < 0) {
        cur = d.adj[k];
        moved = true;
      }
  }
  return cur;
}

Walks walk_input_edges(const Psc& psc, const PowerDiagram& d, const InputComplex& in) {
  Walks w;
  PredicateStats stats;
  const int nedges = in.edge_count();
  const int npv = static_cast<int>(psc.vertices.size());
  w.vcell.assign(npv, -1);
  for (int e = 0; e < nedges; ++e)
    for (int v : in.edges.keys[e])
      if (w.vcell[v] < 0) w.vcell[v] = locate(d, psc.vertices[v], d.located[v], &stats);
  for (int v : psc.corners)
    w.corner_cells.push_back(w.vcell[v] >= 0 ? w.vcell[v] : locate(d, psc.vertices[v], d.located[v], &stats));
  w.off.assign(nedges + 1, 0);
  std::vector<PowerSite> sites;
  for (int e = 0; e < nedges; ++e) {
    const Point3& a = psc.vertices[in.edges.keys[e][0]];
    const Point3& b = psc.vertices[in.edges.keys[e][1]];
    int cur = w.vcell[in.edges.keys[e][0]];
    w.cells.push_back(cur);
    for (int guard = 0;; ++guard) {
      if (guard > 100000) {
        ++w.stalls;
        break;
      }
      sites.clear();
      for (int k = d.adj_off[cur]; k < d.adj_off[cur + 1]; ++k) sites.push_back(d.sites[d.adj[k]]);
      const int next = power_walk_step(d.sites[cur], sites, a, b, &stats);
      if (next < 0) break;
      cur = d.adj[d.adj_off[cur] + next];
      w.cells.push_back(cur);
    }
    w.off[e + 1] = static_cast<int>(w.cells.size());
  }
  w.ties = stats.ties;
  w.perturbed = stats.perturbed;
  w.bnode_first.assign(nedges + 1, npv);
  for (int e = 0; e < nedges; ++e) w.bnode_first[e + 1] = w.bnode_first[e] + (w.off[e + 1] - w.off[e] - 1);
  return w;
}

}  // namespace delpsc::tbp
