// Internal to the CGAL Mesh_3 peer (CGAL types: included by its .cpp files
// only). What both domains share: refinement with the matched criteria and
// the optional perturb/exude, timed; the complex turned into a StratifiedMesh.
#pragma once

#include <chrono>
#include <map>

#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/exude_mesh_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/perturb_mesh_3.h>

#include "harness/peak_memory.h"
#include "peers/cgal_mesh3.h"

namespace delpsc::cgal_peer {

// Surface patch indices are ints or pairs of subdomain ids depending on the
// domain's configuration; either way, one int label.
inline int label(int i) { return i; }
template <class A, class B>
int label(const std::pair<A, B>& p) {
  return static_cast<int>(p.first);
}

template <class C3t3>
void to_stratified(const C3t3& c3t3, StratifiedMesh& mesh) {
  using Vertex = typename C3t3::Triangulation::Vertex_handle;
  std::map<Vertex, int> index;  // in the order the complex lists them
  auto id = [&](Vertex v) {
    auto [it, fresh] = index.emplace(v, static_cast<int>(mesh.points.size()));
    if (fresh) {
      const auto p = v->point().point();
      mesh.points.push_back({p.x(), p.y(), p.z()});
    }
    return it->second;
  };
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
  mesh.weights.assign(mesh.points.size(), 0.0);
  mesh.point_dimension.assign(mesh.points.size(), -1);
  mesh.has_weights = false;
  mesh.labels_trusted = false;
}

// make_mesh_3 with the options' criteria, then (optimise) CGAL's perturb and
// exude, each timed; `start` is when building the domain began.
template <class C3t3, class Domain>
void refine(const Domain& domain, const CgalMesh3Options& options, std::chrono::steady_clock::time_point start,
            PeerRun& run) {
  using Criteria = CGAL::Mesh_criteria_3<typename C3t3::Triangulation>;
  namespace params = CGAL::parameters;
  run.seconds_setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
  to_stratified(c3t3, run.mesh);
  run.ok = true;
}

// The PSC as CGAL's polyhedral complex: one surface per patch with its two
// incident subdomains, the PSC's curves as features. For every PSC the
// single-volume domain does not take (several volumes, none, open patches).
void run_complex(const Psc& psc, const CgalMesh3Options& options, PeerRun& run);

}  // namespace delpsc::cgal_peer
