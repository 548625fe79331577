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
  // TetGen's default merges adjacent input facets it finds coplanar (within
  // its -T tolerance) and puts its Steiner points on the merged facets, which
  // on a curved input (fandisk, part) leaves them up to a few 1e-6 of the
  // diagonal off the input triangles: a real deviation, not round-off (its
  // .node file is written with 17 digits). false passes -M: every input
  // triangle stays a facet, Steiner points lie on it to round-off, and the
  // mesh gets more vertices (fandisk at lambda-rel 0.05: 28810, not 12056).
  bool merge_coplanar_facets = true;
};

// Tetrahedralizes the PSC's input surface (every patch triangle a facet,
// marker = patch id + 1) with -pq: TetGen may split the surface; with
// keep_surface, -pYq: the input triangles stay as they are.
PeerRun run_tetgen_on_psc(const Psc& psc, const TetgenOptions& options, bool keep_surface = false);

// Tetrahedralizes the triangles of `surface` (for example DelPSC's own
// Skl_2 output) with -pYq: the surface is kept as it is, so that volume
// refinement is compared on the same boundary.
PeerRun run_tetgen_on_surface(const StratifiedMesh& surface, const TetgenOptions& options);

}  // namespace delpsc
