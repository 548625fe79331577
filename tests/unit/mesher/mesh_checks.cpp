#include "mesh_checks.h"

#include <algorithm>
#include <map>
#include <set>

#include "psc/incidence.h"

namespace delpsc::testing {

namespace {
using Edge = std::pair<int, int>;
Edge edge(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }
}  // namespace

std::vector<std::string> check_curves(const Psc& psc, const StratifiedMesh& mesh) {
  std::vector<std::string> bad;
  const Incidences inc = derive_incidences(psc);
  std::map<int, int> corner_vertex;
  for (const auto& c : mesh.corners) corner_vertex[c.corner] = c.vertex;
  for (size_t k = 0; k < psc.corners.size(); ++k)
    if (!corner_vertex.count(static_cast<int>(k))) bad.push_back("corner:" + std::to_string(k) + " has no vertex");
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    const std::string name = "curve:" + std::to_string(c);
    std::map<int, std::vector<int>> graph;
    std::set<Edge> seen;
    for (const auto& e : mesh.edges) {
      if (e.curve != static_cast<int>(c)) continue;
      if (!seen.insert(edge(e.v[0], e.v[1])).second) bad.push_back(name + " repeats an edge");
      graph[e.v[0]].push_back(e.v[1]);
      graph[e.v[1]].push_back(e.v[0]);
    }
    if (graph.empty()) {
      bad.push_back(name + " has no edges");
      continue;
    }
    int ends = 0;
    for (const auto& [v, nb] : graph) {
      if (mesh.point_dimension[v] > 1) bad.push_back(name + " uses a point of dimension > 1");
      if (nb.size() > 2) bad.push_back(name + " branches at a vertex");
      if (nb.size() == 1) ++ends;
    }
    // Connected.
    std::set<int> reached{graph.begin()->first};
    std::vector<int> stack{graph.begin()->first};
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int w : graph[v])
        if (reached.insert(w).second) stack.push_back(w);
    }
    if (reached.size() != graph.size()) bad.push_back(name + " is not connected");
    const auto ce = inc.curve_corners[c];
    if (psc.curves[c].closed || ce[0] == ce[1]) {
      if (ends != 0) bad.push_back(name + " should be a cycle");
    } else {
      if (ends != 2) bad.push_back(name + " should be a path");
      for (int k : ce)
        if (!corner_vertex.count(k) || graph[corner_vertex[k]].size() != 1)
          bad.push_back(name + " does not end at corner:" + std::to_string(k));
    }
  }
  return bad;
}

std::vector<std::string> check_patches(const Psc& psc, const StratifiedMesh& mesh) {
  std::vector<std::string> bad;
  const Incidences inc = derive_incidences(psc);
  std::map<int, std::set<Edge>> curve_edges;
  for (const auto& e : mesh.edges) curve_edges[e.curve].insert(edge(e.v[0], e.v[1]));
  for (size_t p = 0; p < psc.patches.size(); ++p) {
    const std::string name = "patch:" + std::to_string(p);
    std::map<Edge, int> uses;
    std::map<int, std::vector<Edge>> link;
    std::set<std::array<int, 3>> tris;
    for (const auto& t : mesh.triangles) {
      if (t.patch != static_cast<int>(p)) continue;
      auto s = t.v;
      std::sort(s.begin(), s.end());
      if (s[0] == s[1] || s[1] == s[2]) bad.push_back(name + " has a degenerate triangle");
      if (!tris.insert(s).second) bad.push_back(name + " repeats a triangle");
      for (int i = 0; i < 3; ++i) {
        ++uses[edge(t.v[i], t.v[(i + 1) % 3])];
        link[t.v[i]].push_back(edge(t.v[(i + 1) % 3], t.v[(i + 2) % 3]));
      }
    }
    if (tris.empty()) {
      bad.push_back(name + " has no triangles");
      continue;
    }
    std::set<Edge> boundary;
    for (const auto& [e, n] : uses) {
      if (n > 2) bad.push_back(name + " has a non-manifold edge");
      if (n == 1) boundary.insert(e);
    }
    std::set<Edge> expected;
    for (int c : inc.patch_curves[p]) expected.insert(curve_edges[c].begin(), curve_edges[c].end());
    if (boundary != expected)
      bad.push_back(name + " boundary has " + std::to_string(boundary.size()) + " edges, its curves " +
                    std::to_string(expected.size()) + " (or they differ)");
    // Every vertex link is one path or one cycle.
    for (const auto& [v, es] : link) {
      std::map<int, int> deg;
      for (const auto& e : es) ++deg[e.first], ++deg[e.second];
      int ends = 0;
      bool ok = true;
      for (const auto& [w, d] : deg) {
        if (d > 2) ok = false;
        if (d == 1) ++ends;
      }
      const size_t comps = deg.size() - es.size();  // a forest of paths: V - E
      if (!ok || !((ends == 0 && deg.size() == es.size()) || (ends == 2 && comps == 1)))
        bad.push_back(name + " is not a manifold at vertex " + std::to_string(v));
    }
  }
  return bad;
}

std::vector<std::string> check_volumes(const Psc& psc, const StratifiedMesh& mesh) {
  std::vector<std::string> bad;
  const Incidences inc = derive_incidences(psc);
  for (size_t vol = 0; vol < psc.volumes.size(); ++vol) {
    const std::string name = "volume:" + std::to_string(vol);
    std::map<std::array<int, 3>, int> faces;
    int count = 0;
    for (const auto& t : mesh.tets) {
      if (t.volume != static_cast<int>(vol)) continue;
      ++count;
      for (int i = 0; i < 4; ++i) {
        std::array<int, 3> f;
        int n = 0;
        for (int j = 0; j < 4; ++j)
          if (j != i) f[n++] = t.v[j];
        std::sort(f.begin(), f.end());
        ++faces[f];
      }
    }
    if (count == 0) {
      bad.push_back(name + " has no tetrahedra");
      continue;
    }
    std::set<std::array<int, 3>> boundary, expected;
    for (const auto& [f, n] : faces) {
      if (n > 2) bad.push_back(name + " has a face in more than two tets");
      if (n == 1) boundary.insert(f);
    }
    for (int p : inc.volume_patches[vol]) {
      // A patch with this volume on both sides lies inside it.
      if (psc.patches[p].volumes[0] == psc.patches[p].volumes[1]) continue;
      for (const auto& t : mesh.triangles)
        if (t.patch == p) {
          auto s = t.v;
          std::sort(s.begin(), s.end());
          expected.insert(s);
        }
    }
    if (boundary != expected)
      bad.push_back(name + " boundary has " + std::to_string(boundary.size()) + " faces, its patches " +
                    std::to_string(expected.size()) + " triangles (or they differ)");
  }
  return bad;
}

int patch_euler(const StratifiedMesh& mesh, int patch) {
  std::set<int> v;
  std::set<Edge> e;
  int f = 0;
  for (const auto& t : mesh.triangles) {
    if (t.patch != patch) continue;
    ++f;
    for (int i = 0; i < 3; ++i) {
      v.insert(t.v[i]);
      e.insert(edge(t.v[i], t.v[(i + 1) % 3]));
    }
  }
  return static_cast<int>(v.size()) - static_cast<int>(e.size()) + f;
}

}  // namespace delpsc::testing
