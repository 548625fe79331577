#include "peers/rt3_ceiling.h"

#include <chrono>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>

#include "harness/peak_memory.h"

namespace delpsc {

PeerRun run_rt3_ceiling(const StratifiedMesh& mesh) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Rt = CGAL::Regular_triangulation_3<K>;
  PeerRun run;
  run.tool = "rt3-ceiling";
  run.command = "Regular_triangulation_3::insert(range) of the mesh's weighted points (spatially sorted by CGAL)";
  std::vector<Rt::Weighted_point> points;
  points.reserve(mesh.points.size());
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    const double r = i < mesh.weights.size() ? mesh.weights[i] : 0.0;
    points.emplace_back(K::Point_3(mesh.points[i][0], mesh.points[i][1], mesh.points[i][2]), r * r);
  }
  run.peak_rss_start_kb = peak_rss_kb();
  const auto start = std::chrono::steady_clock::now();
  Rt rt;
  rt.insert(points.begin(), points.end());
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.peak_rss_kb = peak_rss_kb();
  run.mesh.points = mesh.points;
  run.mesh.weights = mesh.weights;
  run.mesh.point_dimension.assign(mesh.points.size(), -1);
  run.mesh.labels_trusted = false;
  run.ok = rt.number_of_vertices() > 0 || mesh.points.empty();
  if (!run.ok) run.message = "the regular triangulation kept no vertex";
  return run;
}

}  // namespace delpsc
