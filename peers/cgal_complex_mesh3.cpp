// CGAL Mesh_3 on a Polyhedral_complex_mesh_domain_3: non-manifold,
// multi-volume and open PSCs, which the single-volume polyhedral domain
// cannot express. Its own translation unit: Mesh_3 is slow to compile.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_polyhedron_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedral_complex_mesh_domain_3.h>

#include "peers/detail/cgal_mesh3_run.h"

namespace delpsc::cgal_peer {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Mesh_polyhedron_3<K>::type;
using Domain = CGAL::Polyhedral_complex_mesh_domain_3<K, Polyhedron>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;

// The patch's triangles as given (their right-hand normal towards the front);
// false when they are not an oriented 2-manifold with boundary.
bool patch_polyhedron(const Psc& psc, const Patch& patch, Polyhedron& poly) {
  std::vector<K::Point_3> points;
  std::map<int, std::size_t> local;
  std::vector<std::vector<std::size_t>> faces;
  for (const auto& t : patch.triangles) {
    std::vector<std::size_t> f;
    for (int v : t) {
      auto [it, fresh] = local.emplace(v, points.size());
      if (fresh) points.emplace_back(psc.vertices[v][0], psc.vertices[v][1], psc.vertices[v][2]);
      f.push_back(it->second);
    }
    faces.push_back(f);
  }
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(faces)) return false;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, poly);
  return true;
}

}  // namespace

void run_complex(const Psc& psc, const CgalMesh3Options& options, PeerRun& run) {
  run.command += " domain=polyhedral_complex features=the PSC's curves";
  std::vector<Polyhedron> patches(psc.patches.size());
  // Per patch (back, front) subdomains, 0 outside every volume: CGAL puts the
  // first where orientation(a, b, c, p) is negative, against the right-hand
  // normal, i.e. on our back side.
  std::vector<std::pair<int, int>> sides;
  for (size_t p = 0; p < psc.patches.size(); ++p) {
    if (!patch_polyhedron(psc, psc.patches[p], patches[p])) {
      run.message = "patch:" + std::to_string(p) +
                    "'s triangles are not an oriented 2-manifold polygon mesh, as CGAL's polyhedral complex needs";
      return;
    }
    sides.emplace_back(psc.patches[p].volumes[1] + 1, psc.patches[p].volumes[0] + 1);
  }
  std::vector<std::vector<K::Point_3>> polylines;
  for (const Curve& c : psc.curves) {
    std::vector<K::Point_3> line;
    for (int v : c.vertices) line.emplace_back(psc.vertices[v][0], psc.vertices[v][1], psc.vertices[v][2]);
    if (c.closed && !line.empty()) line.push_back(line.front());
    if (line.size() >= 2) polylines.push_back(std::move(line));
  }
  run.peak_rss_start_kb = peak_rss_kb();
  const auto start = std::chrono::steady_clock::now();
  Domain domain(patches.begin(), patches.end(), sides.begin(), sides.end());
  domain.add_features(polylines.begin(), polylines.end());
  refine<C3t3>(domain, options, start, run);
}

}  // namespace delpsc::cgal_peer
