#include "mesher/disk_condition.h"

#include <algorithm>
#include <vector>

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
  // Umbrellas are small (a dozen triangles): flat vectors, linear search.
  struct Node {
    int v;
    int nb[2];
    int deg;
  };
  std::vector<Node> graph;
  std::vector<int> stack;
  std::vector<char> seen;
  for (int sigma : tp.patches) {
    // The link of p in sigma: edge opposite p in every triangle of sigma.
    graph.clear();
    int edges = 0;
    auto node = [&graph](int v) -> Node& {
      for (Node& n : graph)
        if (n.v == v) return n;
      graph.push_back(Node{v, {-1, -1}, 0});
      return graph.back();
    };
    bool not_disk = false;
    for (const UmbrellaTriangle& t : umbrella) {
      if (t.patch != sigma) continue;
      for (int q : t.link)
        if (!contains(traits(q).patches, sigma)) return DiskVerdict::ForeignVertex;
      for (int e = 0; e < 2; ++e) {
        Node& n = node(t.link[e]);
        if (n.deg >= 2) not_disk = true;
        else n.nb[n.deg++] = t.link[1 - e];
      }
      ++edges;
    }
    if (edges == 0) {
      // Not in Skl_2 S|sigma: only a point of D1 must be there (T2).
      if (tp.on_d1) return DiskVerdict::Empty;
      continue;
    }
    if (not_disk) return DiskVerdict::NotDisk;
    int ends = 0;
    for (const Node& n : graph) {
      if (n.deg == 1) ++ends;
      // A repeated link edge (two triangles on the same edge) is no disk.
      if (n.deg == 2 && n.nb[0] == n.nb[1]) return DiskVerdict::NotDisk;
    }
    // Connected: walk from the first vertex.
    seen.assign(graph.size(), 0);
    stack.assign(1, 0);
    seen[0] = 1;
    size_t reached = 1;
    while (!stack.empty()) {
      const Node& n = graph[stack.back()];
      stack.pop_back();
      for (int k = 0; k < n.deg; ++k)
        for (size_t j = 0; j < graph.size(); ++j)
          if (graph[j].v == n.nb[k] && !seen[j]) seen[j] = 1, ++reached, stack.push_back(static_cast<int>(j));
    }
    if (reached != graph.size()) return DiskVerdict::NotDisk;
    const bool boundary = contains(tp.boundary_patches, sigma);
    if (ends == 0 && (boundary || edges < 3)) return DiskVerdict::WrongBoundary;
    if (ends == 2 && !boundary) return DiskVerdict::WrongBoundary;
    if (ends != 0 && ends != 2) return DiskVerdict::NotDisk;
  }
  return DiskVerdict::Holds;
}

}  // namespace delpsc::mesher
