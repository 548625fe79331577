// Stage 5 of tbp: the mesh against the restricted Delaunay complex of its
// own vertices, element by element.
#include "verify/tbp/tbp.h"

namespace delpsc::tbp {
namespace {

template <typename Set>
int compare_sets(Judge& j, const std::string& element, const char* what, const Set& mesh_set, const Set& restricted) {
  int mismatches = 0;
  for (const auto& s : mesh_set)
    if (!restricted.count(s)) {
      ++mismatches;
      add_finding(j.r, j.ctx, std::string(what) + "-not-restricted", element, {s.begin(), s.end()},
                  std::string(what) + " " + simplex_text(s) + " of the mesh of " + element +
                      " is not in the restricted Delaunay complex of the mesh's vertices");
    }
  for (const auto& s : restricted)
    if (!mesh_set.count(s)) {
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
    std::set<std::array<int, 4>> mine, theirs;
    for (int t : j.ctx.volume_tets[v]) mine.insert(sorted_key(m.tets[t].v));
    for (const auto& [k, vol] : rs.tets)
      if (vol == static_cast<int>(v)) theirs.insert(k);
    n += compare_sets(j, volume_name(static_cast<int>(v)), "tet", mine, theirs);
  }
  return n;
}

}  // namespace delpsc::tbp
