// The one translation unit that instantiates CGAL's Mesh_3 (slow to compile).
#include "peers/cgal_mesh3.h"

#include <chrono>
#include <map>
#include <sstream>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_polyhedron_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/exude_mesh_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/perturb_mesh_3.h>

#include "harness/peak_memory.h"

namespace delpsc {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Mesh_polyhedron_3<K>::type;
using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

// Surface patch indices are ints or pairs of subdomain ids depending on the
// domain's configuration; either way, one int label.
int label(int i) { return i; }
template <class A, class B>
int label(const std::pair<A, B>& p) {
  return static_cast<int>(p.first);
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
  if (psc.volumes.size() != 1) {
    run.message = "CGAL Mesh_3's polyhedral domain needs one closed volume; this PSC has " +
                  std::to_string(psc.volumes.size());
    return run;
  }

  std::vector<K::Point_3> points;
  for (const Point3& p : psc.vertices) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> faces;
  for (const Patch& patch : psc.patches)
    for (const auto& t : patch.triangles) {
      // Mesh_3 wants outward normals; ours point to the front side.
      const bool front_is_inside = patch.volumes[0] >= 0;
      if (front_is_inside) faces.push_back({std::size_t(t[0]), std::size_t(t[2]), std::size_t(t[1])});
      else faces.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    }
  // The domain dereferences a broken polyhedron without checking: refuse
  // anything that is not one closed, oriented 2-manifold first.
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(faces)) {
    run.message = "the PSC's triangles do not form one oriented 2-manifold polygon mesh, as the polyhedral domain needs";
    return run;
  }
  Polyhedron poly;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, poly);
  if (!CGAL::is_closed(poly)) {
    run.message = "the PSC's surface is not closed, as the polyhedral domain needs";
    return run;
  }

  run.peak_rss_start_kb = peak_rss_kb();
  const auto start = std::chrono::steady_clock::now();
  Domain domain(poly);
  domain.detect_features(options.feature_angle_deg);
  run.seconds_setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  namespace params = CGAL::parameters;
  Criteria criteria(params::edge_size = options.edge_size, params::facet_angle = options.facet_angle,
                    params::facet_size = options.facet_size, params::facet_distance = options.facet_distance,
                    params::cell_radius_edge_ratio = options.cell_radius_edge, params::cell_size = options.cell_size);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
  if (options.optimise) {
    // Timed apart from refinement; the same calls make_mesh_3's defaults make.
    const auto refined = std::chrono::steady_clock::now();
    CGAL::perturb_mesh_3(c3t3, domain, params::time_limit = 0, params::sliver_bound = 0);
    CGAL::exude_mesh_3(c3t3, params::time_limit = 0, params::sliver_bound = 0);
    run.seconds_optimise = std::chrono::duration<double>(std::chrono::steady_clock::now() - refined).count();
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.peak_rss_kb = peak_rss_kb();

  // Number the complex's vertices in the triangulation's order.
  StratifiedMesh& mesh = run.mesh;
  std::map<Tr::Vertex_handle, int> index;
  auto id = [&](Tr::Vertex_handle v) {
    auto [it, fresh] = index.emplace(v, static_cast<int>(mesh.points.size()));
    if (fresh) {
      const auto p = v->point().point();
      mesh.points.push_back({p.x(), p.y(), p.z()});
    }
    return it->second;
  };
  const Tr& tr = c3t3.triangulation();
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    mesh.tets.push_back({{id(c->vertex(0)), id(c->vertex(1)), id(c->vertex(2)), id(c->vertex(3))},
                         static_cast<int>(c3t3.subdomain_index(c)) - 1});
  for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const int i = f->second;
    std::array<int, 3> v;
    for (int k = 0, j = 0; k < 4; ++k)
      if (k != i) v[j++] = id(f->first->vertex(k));
    mesh.triangles.push_back({v, label(c3t3.surface_patch_index(*f)) - 1});
  }
  for (auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e)
    mesh.edges.push_back({{id(e->first->vertex(e->second)), id(e->first->vertex(e->third))},
                          static_cast<int>(c3t3.curve_index(*e)) - 1});
  for (auto v = c3t3.vertices_in_complex_begin(); v != c3t3.vertices_in_complex_end(); ++v)
    mesh.corners.push_back({id(v), static_cast<int>(c3t3.corner_index(v)) - 1});
  (void)tr;
  mesh.weights.assign(mesh.points.size(), 0.0);
  mesh.point_dimension.assign(mesh.points.size(), -1);
  mesh.has_weights = false;
  mesh.labels_trusted = false;
  run.ok = true;
  return run;
}

}  // namespace delpsc
