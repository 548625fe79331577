#include "mesher/disk_condition.h"

#include <algorithm>
#include <map>

namespace delpsc::mesher {

const char* verdict_name(DiskVerdict v) {
  switch (v) {
    case DiskVerdict::Holds: return "holds";
    case DiskVerdict::ForeignPatch: return "foreign-patch";
    case DiskVerdict::Empty: return "empty";
    case DiskVerdict::ForeignVertex: return "foreign-vertex";
    case DiskVerdict::NotDisk: return "not-disk";
    case DiskVerdict::WrongBoundary: return "wrong-boundary";
    case DiskVerdict::NonAdjacentD1: return "non-adjacent-d1";
  }
  return "?";
}

namespace {
bool contains(const std::vector<int>& sorted, int x) {
  return std::binary_search(sorted.begin(), sorted.end(), x);
}
}  // namespace

DiskVerdict disk_condition(int p, const std::vector<UmbrellaTriangle>& umbrella,
                           const std::function<const VertexTraits&(int)>& traits,
                           const std::function<bool(int, int)>& adjacent) {
  const VertexTraits& tp = traits(p);
  for (const UmbrellaTriangle& t : umbrella)
    if (!contains(tp.patches, t.patch)) return DiskVerdict::ForeignPatch;
  if (tp.on_d1)
    for (const UmbrellaTriangle& t : umbrella)
      for (int q : t.link)
        if (traits(q).on_d1 && !adjacent(p, q)) return DiskVerdict::NonAdjacentD1;
  for (int sigma : tp.patches) {
    // The link of p in sigma: edge opposite p in every triangle of sigma.
    std::map<int, std::vector<int>> graph;
    int edges = 0;
    for (const UmbrellaTriangle& t : umbrella) {
      if (t.patch != sigma) continue;
      for (int q : t.link)
        if (!contains(traits(q).patches, sigma)) return DiskVerdict::ForeignVertex;
      graph[t.link[0]].push_back(t.link[1]);
      graph[t.link[1]].push_back(t.link[0]);
      ++edges;
    }
    if (edges == 0) {
      // Not in Skl_2 S|sigma: only a point of D1 must be there (T2).
      if (tp.on_d1) return DiskVerdict::Empty;
      continue;
    }
    int ends = 0;
    for (const auto& [v, nb] : graph) {
      if (nb.size() > 2) return DiskVerdict::NotDisk;
      if (nb.size() == 1) ++ends;
      // A repeated link edge (two triangles on the same edge) is no disk.
      if (nb.size() == 2 && nb[0] == nb[1]) return DiskVerdict::NotDisk;
    }
    // Connected: walk from the smallest vertex.
    std::vector<int> stack{graph.begin()->first};
    std::map<int, bool> seen{{stack.back(), true}};
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int w : graph[v])
        if (!seen[w]) seen[w] = true, stack.push_back(w);
    }
    if (seen.size() != graph.size()) return DiskVerdict::NotDisk;
    const bool boundary = contains(tp.boundary_patches, sigma);
    if (ends == 0 && (boundary || edges < 3)) return DiskVerdict::WrongBoundary;
    if (ends == 2 && !boundary) return DiskVerdict::WrongBoundary;
    if (ends != 0 && ends != 2) return DiskVerdict::NotDisk;
  }
  return DiskVerdict::Holds;
}

}  // namespace delpsc::mesher
