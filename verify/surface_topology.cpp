// Surface topology by counting: components by union-find on triangles that
// share an edge or a vertex, orientability by propagating an orientation
// across manifold edges, boundary loops as components of the boundary edges.
#include "verify/surface_topology.h"

#include <algorithm>
#include <map>
#include <queue>

#include "verify/simplices.h"

namespace delpsc {

std::vector<SurfaceComponent> analyze_surface(const std::vector<std::array<int, 3>>& triangles) {
  const int nt = static_cast<int>(triangles.size());
  // Edge -> (triangle, +1 when the triangle runs the edge low->high).
  std::vector<std::pair<std::array<int, 2>, int>> uses;
  for (int t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) uses.push_back({edge_key(triangles[t][i], triangles[t][(i + 1) % 3]), t});
  const auto edges = group_keys(uses);

  // Components: triangles joined through shared vertices.
  std::vector<std::pair<std::array<int, 1>, int>> vuses;
  for (int t = 0; t < nt; ++t)
    for (int v : triangles[t]) vuses.push_back({{v}, t});
  const auto verts = group_keys(vuses);
  UnionFind uf(nt);
  for (const auto& owners : verts.owners)
    for (size_t i = 1; i < owners.size(); ++i) uf.unite(owners[0], owners[i]);

  auto direction = [&](int t, const std::array<int, 2>& e) {
    for (int i = 0; i < 3; ++i)
      if (triangles[t][i] == e[0] && triangles[t][(i + 1) % 3] == e[1]) return 1;
    return -1;
  };

  // Component id ordered by smallest vertex.
  std::map<int, int> root_min_vertex;
  for (int t = 0; t < nt; ++t) {
    const int r = uf.find(t);
    const int m = *std::min_element(triangles[t].begin(), triangles[t].end());
    auto it = root_min_vertex.find(r);
    if (it == root_min_vertex.end() || m < it->second) root_min_vertex[r] = m;
  }
  std::vector<std::pair<int, int>> order;  // (min vertex, root)
  for (const auto& [r, m] : root_min_vertex) order.push_back({m, r});
  std::sort(order.begin(), order.end());
  std::map<int, int> comp_of_root;
  for (size_t i = 0; i < order.size(); ++i) comp_of_root[order[i].second] = static_cast<int>(i);
  std::vector<SurfaceComponent> comps(order.size());

  for (int t = 0; t < nt; ++t) comps[comp_of_root[uf.find(t)]].triangles++;
  for (size_t i = 0; i < verts.keys.size(); ++i) comps[comp_of_root[uf.find(verts.owners[i][0])]].vertices++;

  // Orientation propagation over manifold edges.
  std::vector<std::vector<std::pair<int, int>>> adj(nt);  // (neighbour, must flip relative)
  std::vector<std::array<int, 2>> boundary_edges;
  for (size_t i = 0; i < edges.keys.size(); ++i) {
    const auto& owners = edges.owners[i];
    SurfaceComponent& c = comps[comp_of_root[uf.find(owners[0])]];
    c.edges++;
    if (owners.size() > 2) c.manifold = false;
    if (owners.size() == 1) boundary_edges.push_back(edges.keys[i]);
    if (owners.size() == 2) {
      const int a = owners[0], b = owners[1];
      // Consistent orientations run a shared edge in opposite directions.
      const int same = direction(a, edges.keys[i]) == direction(b, edges.keys[i]) ? 1 : 0;
      adj[a].push_back({b, same});
      adj[b].push_back({a, same});
    }
  }
  std::vector<int> orient(nt, -1);
  for (int s = 0; s < nt; ++s) {
    if (orient[s] != -1) continue;
    orient[s] = 0;
    std::queue<int> q;
    q.push(s);
    while (!q.empty()) {
      const int t = q.front();
      q.pop();
      for (const auto& [u, flip] : adj[t]) {
        const int want = orient[t] ^ flip;
        if (orient[u] == -1) {
          orient[u] = want;
          q.push(u);
        } else if (orient[u] != want) {
          comps[comp_of_root[uf.find(t)]].orientable = false;
        }
      }
    }
  }
  // Boundary loops: components of the boundary-edge graph.
  std::vector<int> bverts;
  for (const auto& e : boundary_edges) bverts.insert(bverts.end(), e.begin(), e.end());
  std::sort(bverts.begin(), bverts.end());
  bverts.erase(std::unique(bverts.begin(), bverts.end()), bverts.end());
  auto bindex = [&](int v) { return static_cast<int>(std::lower_bound(bverts.begin(), bverts.end(), v) - bverts.begin()); };
  UnionFind buf(static_cast<int>(bverts.size()));
  for (const auto& e : boundary_edges) buf.unite(bindex(e[0]), bindex(e[1]));
  // Each boundary loop counted once, at its root, in the component of a triangle using it.
  for (size_t i = 0; i < verts.keys.size(); ++i) {
    const int v = verts.keys[i][0];
    const auto it = std::lower_bound(bverts.begin(), bverts.end(), v);
    if (it == bverts.end() || *it != v) continue;
    const int bi = static_cast<int>(it - bverts.begin());
    if (buf.find(bi) == bi) comps[comp_of_root[uf.find(verts.owners[i][0])]].boundary_loops++;
  }
  for (auto& c : comps) c.euler = c.vertices - c.edges + c.triangles;
  return comps;
}

}  // namespace delpsc
