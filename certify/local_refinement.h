// Local refinement for `delpsc mesh --certify`: instead of halving lambda
// everywhere, halve it only around what a failed judgement names (the
// simplices of its findings, or the whole element when a finding has no
// simplex), so the points go where the failing Voronoi faces are.
#pragma once

#include <vector>

#include "mesher/delpsc_mesher.h"
#include "psc/psc.h"
#include "psc/stratified_mesh.h"
#include "verify/verify.h"

namespace delpsc {

// A zone's radius, in units of the local lambda, beyond the simplex it
// covers: the Voronoi faces of a simplex's vertices reach about lambda out.
inline constexpr double kZoneReach = 3.0;

// New zones (not yet in `zones`) with half the local lambda around every
// finding of every check that did not pass: its simplex in the judged mesh,
// or the input element it names (a volume only when nothing else fails);
// empty when none can be placed (an undecided check names no simplex:
// halve lambda instead). lambda is the global size bound of the judged mesh.
std::vector<SizeZone> zones_around_failures(const Psc& psc, const VerifyReport& report, const StratifiedMesh& mesh,
                                            double lambda, const std::vector<SizeZone>& zones);

}  // namespace delpsc
