// Checks of T1 and T2 (seed section 4.1) on a stratified mesh, for the
// mesher's own tests (verify/ has the independent checkers). Each returns a
// list of failures, empty when the property holds.
#pragma once

#include <string>
#include <vector>

#include "psc/psc.h"
#include "psc/stratified_mesh.h"

namespace delpsc::testing {

// T1: each curve's edges form a path from its first to its last corner (a
// cycle when closed) through points of dimension <= 1.
std::vector<std::string> check_curves(const Psc& psc, const StratifiedMesh& mesh);
// T2 for patches: every patch has triangles, they form a 2-manifold (every
// vertex link one path or cycle), and its boundary edges are exactly the
// edges of the curves bounding it.
std::vector<std::string> check_patches(const Psc& psc, const StratifiedMesh& mesh);
// T2 for volumes: tets of a volume share faces at most pairwise and their
// boundary faces are exactly the triangles of the patches bounding it.
std::vector<std::string> check_volumes(const Psc& psc, const StratifiedMesh& mesh);
// Euler characteristic V - E + F of one patch's triangles.
int patch_euler(const StratifiedMesh& mesh, int patch);

}  // namespace delpsc::testing
