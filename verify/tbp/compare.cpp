// Stage 5 of tbp: the mesh against the restricted Delaunay complex of its
// own vertices, element by element.
#include <algorithm>

#include "verify/tbp/tbp.h"

namespace delpsc::tbp {
namespace {

// Both sorted, without repeats (a std::set or a sorted vector).
template <typename T, size_t N>
bool holds(const std::set<T>& set, const std::array<int, N>& s) { return set.count(s) > 0; }
template <size_t N>
bool holds(const std::vector<std::array<int, N>>& sorted, const std::array<int, N>& s) {
  return std::binary_search(sorted.begin(), sorted.end(), s);
}

// Sorted, without repeats.
template <size_t N>
std::vector<std::array<int, N>> sorted_unique(std::vector<std::array<int, N>> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

template <typename Mine, typename Theirs>
int compare_sets(Judge& j, const std::string& element, const char* what, const Mine& mesh_set, const Theirs& restricted) {
  int mismatches = 0;
  for (const auto& s : mesh_set)
    if (!holds(restricted, s)) {
      ++mismatches;
      add_finding(j.r, j.ctx, std::string(what) + "-not-restricted", element, {s.begin(), s.end()},
                  std::string(what) + " " + simplex_text(s) + " of the mesh of " + element +
                      " is not in the restricted Delaunay complex of the mesh's vertices");
    }
  for (const auto& s : restricted)
    if (!holds(mesh_set, s)) {
      ++mismatches;
      add_finding(j.r, j.ctx, std::string("restricted-") + what + "-missing", element, {s.begin(), s.end()},
                  "restricted " + std::string(what) + " " + simplex_text(s) + " of " + element + " is missing from the mesh");
    }
  return mismatches;
}

}  // namespace

int compare_with_mesh(Judge& j, const Restricted& rs) {
  const Psc& psc = j.ctx.psc;
  const StratifiedMesh& m = j.ctx.mesh;
  int n = 0;
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    std::set<std::array<int, 2>> mine;
    for (int e : j.ctx.curve_edges[c]) mine.insert(edge_key(m.edges[e].v[0], m.edges[e].v[1]));
    n += compare_sets(j, curve_name(static_cast<int>(c)), "edge", mine, rs.curve_edges[c]);
  }
  for (size_t p = 0; p < psc.patches.size(); ++p) {
    std::set<std::array<int, 3>> mine;
    for (int t : j.ctx.patch_triangles[p]) mine.insert(sorted_key(m.triangles[t].v));
    n += compare_sets(j, patch_name(static_cast<int>(p)), "triangle", mine, rs.patch_triangles[p]);
  }
  for (size_t v = 0; v < psc.volumes.size(); ++v) {
    std::vector<std::array<int, 4>> mine, theirs;
    for (int t : j.ctx.volume_tets[v]) mine.push_back(sorted_key(m.tets[t].v));
    mine = sorted_unique(std::move(mine));
    for (const auto& [k, vol] : rs.tets)
      if (vol == static_cast<int>(v)) theirs.push_back(k);  // sorted, keys distinct
    n += compare_sets(j, volume_name(static_cast<int>(v)), "tet", mine, theirs);
  }
  return n;
}

}  // namespace delpsc::tbp
