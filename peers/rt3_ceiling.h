// The ceiling of a Delaunay refinement mesher's speed: CGAL's
// Regular_triangulation_3 alone inserting a mesh's weighted points (in its
// range insert's spatial order), with no refinement decisions at all. The
// bench prints DelPSC's vertices per second as a share of this rate.
#pragma once

#include "peers/peer_run.h"

namespace delpsc {

// `mesh`'s points with their weights (radius squared); the run's mesh holds
// the same points and no cells.
PeerRun run_rt3_ceiling(const StratifiedMesh& mesh);

}  // namespace delpsc
