// An independent oracle of the restricted Delaunay complex Del S|D (issue 11,
// item 4): by brute force over (Delaunay simplex, input piece) pairs, in exact
// rational arithmetic, sharing no code with verify's tbp check. Meant for
// meshes up to a few thousand vertices; tests compare tbp against it.
//
// Weighted points are ball radii r: power(x, p) = |x - p|^2 - w with w the
// double r * r, the squared radius as the mesher and tbp give it to CGAL.
// An edge is restricted to a curve when its Voronoi facet meets the curve, a
// triangle to a patch when its Voronoi edge meets the patch, a tetrahedron to
// a volume when its Voronoi vertex lies in the volume. Meeting only at a
// position general position excludes (a Voronoi vertex on a patch, a crossing
// on an input edge or vertex, a Voronoi edge in a patch's plane, a curve
// vertex on a Voronoi facet) is neither: the pair is reported undecided.
#pragma once

#include <array>
#include <set>
#include <string>
#include <vector>

#include "psc/psc.h"
#include "psc/stratified_mesh.h"

namespace delpsc {

struct OracleUndecided {
  std::vector<int> simplex;  // sorted point indices (2, 3 or 4 of them)
  std::string element;       // "curve:0", "patch:3", "volume:1"
  std::string reason;
};

struct OracleComplex {
  // Per element, the restricted simplices as sorted point indices.
  std::vector<std::set<std::array<int, 2>>> curve_edges;
  std::vector<std::set<std::array<int, 3>>> patch_triangles;
  std::vector<std::set<std::array<int, 4>>> volume_tets;
  // Pairs met only at a degenerate position: in no set above.
  std::vector<OracleUndecided> undecided;
  int dimension = -1;               // of the weighted Delaunay triangulation; < 3: nothing computed
  std::vector<int> hidden_points;   // points with no Voronoi cell
  long delaunay_edges = 0, delaunay_triangles = 0, delaunay_tets = 0;  // finite simplices judged
  long exact_tests = 0;             // (simplex, input piece) pairs past the box prefilter
  double seconds = 0;
};

// Throws InputError when points and radii differ in length.
OracleComplex restricted_delaunay_oracle(const Psc& psc, const std::vector<Point3>& points,
                                         const std::vector<double>& radii);

// The oracle's complex as a stratified mesh, like verify's
// restricted_delaunay_complex: corner cells at points within tolerance_rel of
// the diagonal of a corner, tetrahedra positively oriented. Throws
// InputError when the oracle left a pair undecided (no mesh is the answer then).
StratifiedMesh oracle_restricted_mesh(const Psc& psc, const std::vector<Point3>& points,
                                      const std::vector<double>& radii, double tolerance_rel = 1e-6);

// One simplex in one complex and not in the other.
struct OracleDisagreement {
  std::vector<int> simplex;  // sorted
  std::string element;
  bool in_oracle = false;    // true: the oracle has it and the other does not
  std::string describe() const;  // "triangle 3 7 9 on patch:2: restricted by the oracle, missing from the other"
};

struct OracleComparison {
  long compared = 0;            // (simplex, element) pairs in either complex, undecided ones excluded
  long agreed = 0;              // in both
  long skipped_undecided = 0;   // pairs of the other complex the oracle left undecided
  std::vector<OracleDisagreement> disagreements;
  bool agree() const { return disagreements.empty(); }
};

// Compares the oracle with another complex of the same points (labels taken
// as given; vertex order within a cell does not matter).
OracleComparison compare_with_oracle(const OracleComplex& oracle, const StratifiedMesh& other);

}  // namespace delpsc
