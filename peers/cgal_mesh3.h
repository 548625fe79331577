// CGAL Mesh_3 as a peer: make_mesh_3 on a Polyhedral_mesh_domain_with_features_3
// built from the PSC's triangles, features detected at the same angle, when
// the PSC is one closed volume; otherwise on a Polyhedral_complex_mesh_domain_3
// (one surface per patch with its two incident volumes, the PSC's curves as
// features). Runs in-process; its output becomes a StratifiedMesh with CGAL's
// own labels.
#pragma once

#include "peers/peer_run.h"
#include "psc/psc.h"

namespace delpsc {

struct CgalMesh3Options {
  double feature_angle_deg = 60;  // detect_features, as delpsc import's --angle
  double edge_size = 0.1;         // length bound on feature edges (absolute units)
  double facet_size = 0.1;        // radius bound of surface Delaunay balls
  double facet_distance = 0.01;   // centre-to-surface distance bound (0: none)
  double facet_angle = 25;        // degrees (0: none)
  double cell_size = 0.1;         // circumradius bound of tetrahedra (0: none)
  double cell_radius_edge = 2.0;  // radius-edge ratio bound (rho0)
  // CGAL's own sliver removal after refinement, as make_mesh_3 does by
  // default: perturb_mesh_3 then exude_mesh_3, no time limit, no bound.
  bool optimise = false;
  // CGAL's counterpart of DelPSC(D, lambda, rho0): facet_size = lambda (both
  // bound the radius of surface Delaunay balls, DelPSC's size(t, sigma));
  // edge_size = kDelpscCurveEdge * lambda, the longest curve edge DelPSC's
  // protection makes (ball spacing 1.3 h, h <= 0.9 * 0.6 lambda);
  // cell_radius_edge = rho0; no cell size, as DelPSC's Mesh3Complex has none.
  // facet_distance = lambda / 10 and facet_angle = 25 stay: they stand in for
  // the Disk Condition (without the distance bound CGAL's fandisk at
  // lambda-rel 0.05 has a non-manifold patch).
  static CgalMesh3Options matched(double lambda, double rho0, double angle_deg = 60);
  // matched() plus cell_size = lambda: many more (cheap) interior vertices
  // than DelPSC's radius-edge-only Mesh3Complex ever makes.
  static CgalMesh3Options sized(double lambda, double rho0, double angle_deg = 60);
  // matched() plus CGAL's perturbation and exudation: the best minimum
  // dihedral angle CGAL offers at the same refinement criteria.
  static CgalMesh3Options optimised(double lambda, double rho0, double angle_deg = 60);
};

// DelPSC's longest curve edge at size bound lambda, in units of lambda.
inline constexpr double kDelpscCurveEdge = 0.7;

// Every valid PSC: one closed volume through the polyhedral domain, any other
// (several volumes, none, internal or open patches) through the complex
// domain. ok = false with the reason when a patch is not an oriented
// 2-manifold polygon mesh (CGAL's surfaces must be).
PeerRun run_cgal_mesh3(const Psc& psc, const CgalMesh3Options& options);

}  // namespace delpsc
