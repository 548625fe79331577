// TetGen as a peer: Debian's `tetgen` binary run as a child process through
// files (TetGen is AGPL, throws int and may crash in its cleanup, so it is
// never linked), its 1.5 conventions turned into a StratifiedMesh.
#pragma once

#include <string>

#include "peers/peer_run.h"
#include "psc/psc.h"

namespace delpsc {

struct TetgenOptions {
  double radius_edge = 2.0;       // -q bound on the radius-edge ratio (TetGen needs > 1)
  double max_volume = 0;          // -a bound on tet volume; 0 = none
  double time_limit_s = 300;      // the child is killed past this
  long memory_limit_mb = 8192;
  std::string binary = "tetgen";
  std::string workdir;            // where the .smesh and outputs go; "" = a fresh temp folder
};

// Tetrahedralizes the PSC's input surface (every patch triangle a facet,
// marker = patch id + 1) with -pq: TetGen may split the surface.
PeerRun run_tetgen_on_psc(const Psc& psc, const TetgenOptions& options);

// Tetrahedralizes the triangles of `surface` (for example DelPSC's own
// Skl_2 output) with -pYq: the surface is kept as it is, so that volume
// refinement is compared on the same boundary.
PeerRun run_tetgen_on_surface(const StratifiedMesh& surface, const TetgenOptions& options);

}  // namespace delpsc
