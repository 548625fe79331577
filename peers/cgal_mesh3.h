// CGAL Mesh_3 as a peer: make_mesh_3 on a Polyhedral_mesh_domain_with_features_3
// built from the PSC's triangles, features detected at the same angle. Runs
// in-process; its output becomes a StratifiedMesh with CGAL's own labels.
#pragma once

#include "peers/peer_run.h"
#include "psc/psc.h"

namespace delpsc {

struct CgalMesh3Options {
  double feature_angle_deg = 60;  // detect_features, as delpsc import's --angle
  double edge_size = 0.1;         // length bound on feature edges (absolute units)
  double facet_size = 0.1;        // radius bound of surface Delaunay balls
  double facet_distance = 0.01;   // centre-to-surface distance bound
  double facet_angle = 25;        // degrees
  double cell_size = 0.1;         // circumradius bound of tetrahedra
  double cell_radius_edge = 2.0;  // radius-edge ratio bound (rho0)
  // Sizes as DelPSC's lambda and rho0 set them: every size = lambda,
  // distance = lambda / 10.
  static CgalMesh3Options matched(double lambda, double rho0, double angle_deg = 60);
};

// The PSC must bound exactly one volume with a closed surface (the domain
// needs an inside); otherwise ok = false with the reason.
PeerRun run_cgal_mesh3(const Psc& psc, const CgalMesh3Options& options);

}  // namespace delpsc
