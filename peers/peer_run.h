// The outcome of running another mesher (TetGen, CGAL Mesh_3) on a PSC, in
// the project's own types, so that the checkers and reports treat every
// mesher alike.
#pragma once

#include <string>

#include "psc/stratified_mesh.h"

namespace delpsc {

struct PeerRun {
  std::string tool;      // "tetgen", "cgal-mesh3"
  std::string command;   // the switches or parameters used, for the record
  bool ok = false;
  std::string message;   // why not ok ("timed out after 60 s", TetGen's words, ...)
  double seconds = 0;    // wall clock of the meshing itself
  double seconds_setup = 0;  // of which: building the tool's domain (CGAL: AABB tree, detect_features)
  double seconds_optimise = 0;  // of which: sliver removal after refinement (CGAL's perturb and exude)
  long peak_rss_kb = 0;
  long peak_rss_start_kb = 0;  // the process's peak when meshing began (0: unknown)
  // labels_trusted = false and has_weights = false: the checkers assign
  // cells to elements by geometry. Triangle labels are the tool's best guess.
  StratifiedMesh mesh;
};

}  // namespace delpsc
