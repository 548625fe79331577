// The finding kinds, one line each (see finding_kinds.h).
#include "verify/finding_kinds.h"

#include <algorithm>

namespace delpsc {

const std::vector<FindingKind>& finding_kinds() {
  static const std::vector<FindingKind> kinds{
      // vertices
      {"corner-missing", "vertices", "a corner of the PSC has no mesh vertex"},
      {"vertex-off-corner", "vertices", "a corner cell's vertex is farther than the tolerance from its corner"},
      {"vertex-off-curve", "vertices", "a curve edge's vertex is farther than the tolerance from its curve"},
      {"vertex-off-patch", "vertices", "a patch triangle's vertex is farther than the tolerance from its patch"},
      {"vertex-outside-volume", "vertices", "a tetrahedron's vertex is outside its volume by more than the tolerance"},
      {"point-dimension-mismatch", "vertices", "a point's dimension is not that of the lowest element it lies on"},
      {"cell-unassigned", "vertices", "a foreign cell that no element claims"},
      // manifold
      {"empty-element", "manifold", "an element has no cells in the mesh"},
      {"degenerate-edge", "manifold", "a curve edge repeats a vertex"},
      {"degenerate-triangle", "manifold", "a patch triangle repeats a vertex"},
      {"degenerate-tet", "manifold", "a tetrahedron repeats a vertex or has exactly zero volume"},
      {"duplicate-edge", "manifold", "an edge appears more than once in its curve"},
      {"duplicate-triangle", "manifold", "a triangle appears more than once in its patch"},
      {"duplicate-tet", "manifold", "a tetrahedron appears more than once in its volume"},
      {"curve-vertex-degree", "manifold", "a vertex has more than two edges in one curve"},
      {"curve-disconnected", "manifold", "a curve's mesh has more than one component"},
      {"edge-in-three-triangles", "manifold", "an edge is in more than two triangles of one patch"},
      {"vertex-link-not-disk", "manifold", "a vertex's link in a patch is not one path or one cycle"},
      {"triangle-in-three-tets", "manifold", "a triangle is in more than two tetrahedra of one volume"},
      {"inverted-tet", "manifold", "a tetrahedron is negatively oriented (exact sign of its volume)"},
      {"inconsistent-orientation", "manifold", "two tetrahedra induce the same orientation on their common face"},
      {"vertex-link-not-sphere-or-disk", "manifold", "a vertex's link in a volume is neither a 2-sphere nor a 2-disk"},
      {"triangle-in-two-patches", "manifold", "a triangle belongs to two patches"},
      {"tet-in-two-volumes", "manifold", "a tetrahedron belongs to two volumes"},
      {"triangle-orientation-mismatch", "manifold",
       "a triangle of an orientable patch is oriented against the patch's input triangles"},
      // boundary
      {"curve-end-not-corner", "boundary", "an end of a curve's mesh is not a corner's vertex"},
      {"curve-corner-not-end", "boundary", "a corner of a curve is not an end of its mesh"},
      {"non-adjacent-edge", "boundary", "a curve edge joins two vertices that are not consecutive along the curve"},
      {"curve-gap", "boundary", "two consecutive vertices along a curve are not joined by an edge"},
      {"boundary-edge-not-on-curve", "boundary", "a patch mesh's boundary edge is not an edge of its curves"},
      {"curve-edge-not-on-boundary", "boundary", "an edge of a patch's curves is not on the patch mesh's boundary"},
      {"boundary-triangle-not-on-patch", "boundary", "a volume mesh's boundary triangle is not a triangle of its patches"},
      {"patch-triangle-not-on-boundary", "boundary", "a triangle of a volume's patches is not on the volume mesh's boundary"},
      {"boundary-side-mismatch", "boundary",
       "a volume's boundary triangle is a patch triangle oriented against the side the patch names for the volume"},
      // topology
      {"betti-mismatch", "topology", "an element's (or the complex's) Z/2 Betti numbers differ from the input's"},
      {"euler-mismatch", "topology", "an element's (or the complex's) Euler characteristic differs from the input's"},
      {"orientability-mismatch", "topology", "a patch's mesh and input differ in orientability"},
      {"boundary-loops-mismatch", "topology", "a patch's mesh and input differ in the number of boundary loops"},
      {"component-mismatch", "topology", "a patch's components (Euler, orientable, loops) differ from the input's"},
      {"incidence-mismatch", "topology", "an incidence read off the mesh differs from the PSC's"},
      // tbp
      {"degenerate-vertex-set", "tbp", "the weighted points do not span a 3-dimensional diagram"},
      {"hidden-vertex", "tbp", "a weighted point has an empty power cell"},
      {"edge-meets-patch-more-than-once", "tbp", "(1,2) a Voronoi edge meets a patch in more than one point"},
      {"edge-meets-volume-in-several-pieces", "tbp", "(1,3) a Voronoi edge meets a volume in more than one segment"},
      {"facet-meets-curve-more-than-once", "tbp", "(2,1) a Voronoi facet meets a curve in more than one point"},
      {"facet-meets-patch-in-several-arcs", "tbp", "(2,2) a Voronoi facet meets a patch in more than one arc"},
      {"facet-meets-patch-in-a-loop", "tbp", "(2,2) a Voronoi facet meets a patch in a closed loop"},
      {"facet-meets-volume-not-in-a-disk", "tbp", "(2,3) a Voronoi facet meets a volume in something other than a disk"},
      {"cell-meets-curve-in-several-arcs", "tbp", "(3,1) a power cell meets a curve in more than one arc"},
      {"cell-meets-curve-in-a-loop", "tbp", "(3,1) a power cell meets a curve in a closed loop"},
      {"cell-meets-patch-not-in-a-disk", "tbp", "(3,2) a power cell meets a patch in something other than a disk"},
      {"cell-meets-volume-not-in-a-ball", "tbp", "(3,3) a power cell meets a volume in something other than a ball"},
      {"face-meets-non-incident-elements", "tbp", "P2: a Voronoi face meets elements that are not incident"},
      {"edge-not-restricted", "tbp", "a curve edge of the mesh is not in the restricted Delaunay complex"},
      {"triangle-not-restricted", "tbp", "a patch triangle of the mesh is not in the restricted Delaunay complex"},
      {"tet-not-restricted", "tbp", "a tetrahedron of the mesh is not in the restricted Delaunay complex"},
      {"restricted-edge-missing", "tbp", "a restricted Delaunay edge of a curve is missing from the mesh"},
      {"restricted-triangle-missing", "tbp", "a restricted Delaunay triangle of a patch is missing from the mesh"},
      {"restricted-tet-missing", "tbp", "a restricted Delaunay tetrahedron of a volume is missing from the mesh"},
      // quality (only with thresholds)
      {"radius-edge-above-threshold", "quality", "a tetrahedron's radius-edge ratio is above the threshold"},
      {"dihedral-below-threshold", "quality", "a tetrahedron's smallest dihedral angle is below the threshold"},
      {"triangle-angle-below-threshold", "quality", "a patch triangle's smallest angle is below the threshold"},
      {"hausdorff-above-threshold", "quality", "a patch's mesh is farther from its input than the threshold"},
  };
  return kinds;
}

const FindingKind* find_finding_kind(std::string_view id) {
  const auto& k = finding_kinds();
  const auto it = std::find_if(k.begin(), k.end(), [id](const FindingKind& f) { return id == f.id; });
  return it == k.end() ? nullptr : &*it;
}

}  // namespace delpsc
