// The Disk Condition of seed section 2.3 at one vertex p, as a purely
// combinatorial test on p's umbrella (its restricted triangles).
#pragma once

#include <array>
#include <functional>
#include <vector>

namespace delpsc::mesher {

// What the test needs to know about a vertex.
struct VertexTraits {
  std::vector<int> patches;           // patches containing the vertex (sorted)
  std::vector<int> boundary_patches;  // those having it on their boundary (sorted)
  bool on_d1 = false;                 // a corner or a curve point (weighted)
};

// A restricted triangle at p: the two other vertices and its patch.
struct UmbrellaTriangle {
  std::array<int, 2> link;
  int patch;
};

enum class DiskVerdict {
  Holds,
  ForeignPatch,    // (i): a triangle of a patch not containing p
  Empty,           // p on D1 has no triangle of a patch containing it
  ForeignVertex,   // (ii): a link vertex not in the patch
  NotDisk,         // (ii): the link is not a single cycle/path
  WrongBoundary,   // (ii): cycle at a boundary point or path at an interior one
  NonAdjacentD1,   // (iii): joined to a non-adjacent point of D1
};

const char* verdict_name(DiskVerdict v);

// traits(q) gives any vertex's traits; adjacent(p, q) tells whether two D1
// points are adjacent weighted points of a curve.
DiskVerdict disk_condition(int p, const std::vector<UmbrellaTriangle>& umbrella,
                           const std::function<const VertexTraits&(int)>& traits,
                           const std::function<bool(int, int)>& adjacent);

}  // namespace delpsc::mesher
