// The oracle's only CGAL translation unit.
#include "verify/oracle/weighted_delaunay.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

namespace delpsc::oracle {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K, CGAL::Regular_triangulation_vertex_base_3<K>>;
using Cb = CGAL::Regular_triangulation_cell_base_3<K>;
using Rt = CGAL::Regular_triangulation_3<K, CGAL::Triangulation_data_structure_3<Vb, Cb>>;

}  // namespace

WeightedDelaunay weighted_delaunay(const std::vector<Point3>& points, const std::vector<double>& radii) {
  std::vector<std::pair<Rt::Weighted_point, int>> sites;
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    sites.push_back({Rt::Weighted_point(K::Point_3(p[0], p[1], p[2]), radii[i] * radii[i]), static_cast<int>(i)});
  }
  Rt rt(sites.begin(), sites.end());
  WeightedDelaunay out;
  out.dimension = rt.dimension();
  std::vector<char> present(points.size(), 0);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) present[v->info()] = 1;
  for (size_t i = 0; i < points.size(); ++i)
    if (!present[i]) out.hidden.push_back(static_cast<int>(i));
  if (out.dimension < 3) return out;
  for (auto c = rt.all_cells_begin(); c != rt.all_cells_end(); ++c) {
    std::array<int, 4> cell;
    for (int k = 0; k < 4; ++k) cell[k] = rt.is_infinite(c->vertex(k)) ? -1 : c->vertex(k)->info();
    out.cells.push_back(cell);
  }
  return out;
}

}  // namespace delpsc::oracle
