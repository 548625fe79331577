// Part of check `manifold`: every triangle of an orientable patch is oriented
// like the patch's input triangles (the output contract, README).
#pragma once

#include "verify/context.h"

namespace delpsc {

// Judges patch p's mesh; adds triangle-orientation-mismatch findings, or an
// undecided reason when a component's orientation cannot be told. Patches
// whose input triangles are not coherently oriented (or declared not
// orientable) have no orientation to keep and are skipped.
void check_patch_orientation(const VerifyContext& ctx, int p, CheckResult& r);

// +1 / -1 when triangle t (mesh vertex ids) is oriented like / against the
// input triangle of patch p that a probe along its normal through its
// centroid meets nearest the centroid (exact sign); 0 when the probe meets none.
int patch_orientation_vote(const VerifyContext& ctx, int p, const std::array<int, 3>& t);

}  // namespace delpsc
