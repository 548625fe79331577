// CGAL Mesh_3 on the single-volume polyhedral domain, with features detected
// at the feature angle; other PSCs go to the complex domain
// (cgal_complex_mesh3.cpp). Slow to compile: Mesh_3 is instantiated here.
#include "peers/cgal_mesh3.h"

#include <sstream>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_polyhedron_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/boost/graph/helpers.h>

#include "peers/detail/cgal_mesh3_run.h"

namespace delpsc {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Mesh_polyhedron_3<K>::type;
using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;

// One closed oriented surface bounding one volume, as the polyhedral domain
// needs (it dereferences a broken polyhedron without checking); else false.
bool closed_polyhedron(const Psc& psc, Polyhedron& poly) {
  if (psc.volumes.size() != 1) return false;
  std::vector<K::Point_3> points;
  for (const Point3& p : psc.vertices) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> faces;
  for (const Patch& patch : psc.patches) {
    if ((patch.volumes[0] >= 0) == (patch.volumes[1] >= 0)) return false;  // inside the volume or outside it
    for (const auto& t : patch.triangles) {
      // Mesh_3 wants outward normals; ours point to the front side.
      if (patch.volumes[0] >= 0) faces.push_back({std::size_t(t[0]), std::size_t(t[2]), std::size_t(t[1])});
      else faces.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    }
  }
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(faces)) return false;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, poly);
  return CGAL::is_closed(poly);
}

}  // namespace

CgalMesh3Options CgalMesh3Options::matched(double lambda, double rho0, double angle_deg) {
  CgalMesh3Options o;
  o.feature_angle_deg = angle_deg;
  o.edge_size = kDelpscCurveEdge * lambda;
  o.facet_size = lambda;
  o.facet_distance = lambda / 10;
  o.facet_angle = 25;
  o.cell_size = 0;
  o.cell_radius_edge = rho0;
  return o;
}

CgalMesh3Options CgalMesh3Options::sized(double lambda, double rho0, double angle_deg) {
  CgalMesh3Options o = matched(lambda, rho0, angle_deg);
  o.cell_size = lambda;
  return o;
}

CgalMesh3Options CgalMesh3Options::optimised(double lambda, double rho0, double angle_deg) {
  CgalMesh3Options o = matched(lambda, rho0, angle_deg);
  o.optimise = true;
  return o;
}

PeerRun run_cgal_mesh3(const Psc& psc, const CgalMesh3Options& options) {
  PeerRun run;
  run.tool = options.optimise ? "cgal-mesh3-opt" : "cgal-mesh3";
  std::ostringstream cmd;
  cmd << "make_mesh_3 features=" << options.feature_angle_deg << "deg edge_size=" << options.edge_size
      << " facet_size=" << options.facet_size << " facet_distance=" << options.facet_distance
      << " facet_angle=" << options.facet_angle << " cell_size=" << options.cell_size
      << " cell_radius_edge_ratio=" << options.cell_radius_edge
      << (options.optimise ? " perturb exude" : " no_perturb no_exude");
  run.command = cmd.str();
  Polyhedron poly;
  if (!closed_polyhedron(psc, poly)) {
    cgal_peer::run_complex(psc, options, run);
    return run;
  }
  run.peak_rss_start_kb = peak_rss_kb();
  const auto start = std::chrono::steady_clock::now();
  Domain domain(poly);
  domain.detect_features(options.feature_angle_deg);
  cgal_peer::refine<C3t3>(domain, options, start, run);
  return run;
}

}  // namespace delpsc
