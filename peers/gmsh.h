// Gmsh as a peer: Debian's `gmsh` binary run as a child process through
// files. The PSC's patch triangles go to Gmsh as an STL surface, which Gmsh
// classifies by the feature angle into surfaces it can reparametrize, remeshes
// at the target size and fills with tetrahedra by its Delaunay or HXT
// algorithm; its .msh output becomes a StratifiedMesh (labels foreign).
#pragma once

#include <string>

#include "peers/peer_run.h"
#include "psc/psc.h"

namespace delpsc {

struct GmshOptions {
  double size = 0;               // Mesh.MeshSizeMax: the target edge length
  double feature_angle_deg = 60;  // ClassifySurfaces: sharper dihedral angles become curves
  bool hxt = false;               // Mesh.Algorithm3D 10 (HXT) instead of 1 (Delaunay)
  double time_limit_s = 300;      // the child is killed past this
  long memory_limit_mb = 8192;
  std::string binary = "gmsh";
  std::string workdir;            // "" = a fresh temp folder, removed afterwards
};

// Meshes the one volume the PSC's patches bound; refuses (ok = false, with
// the reason) a PSC with no volume or more than one, which one surface loop
// cannot express.
PeerRun run_gmsh_on_psc(const Psc& psc, const GmshOptions& options);

}  // namespace delpsc
