// Stage 1 of tbp: the weighted Voronoi diagram of the mesh's own vertices,
// as CGAL's Regular_triangulation_3 (Epick predicates; co-orthospherical
// sites resolved by its symbolic perturbation), copied into plain arrays so
// that no other stage needs CGAL. The only CGAL-heavy unit of tbp.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Robust_weighted_circumcenter_filtered_traits_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "verify/tbp/tbp.h"

namespace delpsc::tbp {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Gt = CGAL::Robust_weighted_circumcenter_filtered_traits_3<K>;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, Gt, CGAL::Regular_triangulation_vertex_base_3<Gt>>;
// Hidden points are not kept (no removal follows): the cells stay smaller.
using Cb = CGAL::Triangulation_cell_base_with_info_3<
    int, Gt,
    CGAL::Regular_triangulation_cell_base_3<Gt, CGAL::Triangulation_cell_base_3<Gt>, CGAL::Discard_hidden_points>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Rt = CGAL::Regular_triangulation_3<Gt, Tds>;
using WP = Rt::Weighted_point;
using BP = Rt::Bare_point;
using VH = Rt::Vertex_handle;
using CH = Rt::Cell_handle;

int vertex_id(const Rt& rt, VH v) { return rt.is_infinite(v) ? -1 : v->info(); }

// Neighbours and stars in CGAL's own order (walk ties go to the lowest index).
void copy_stars(const Rt& rt, int npts, PowerDiagram& d) {
  std::vector<VH> vh(npts);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) vh[v->info()] = v;
  d.adj_off.assign(npts + 1, 0);
  d.star_off.assign(npts + 1, 0);
  d.adj.reserve(2 * rt.number_of_finite_edges());
  d.star.reserve(4 * rt.number_of_finite_cells());
  std::vector<VH> adj;
  std::vector<CH> star;
  for (int p = 0; p < npts; ++p) {
    if (vh[p] != VH()) {
      adj.clear();
      star.clear();
      rt.finite_adjacent_vertices(vh[p], std::back_inserter(adj));
      rt.finite_incident_cells(vh[p], std::back_inserter(star));
      for (VH u : adj) d.adj.push_back(u->info());
      for (CH c : star) d.star.push_back(c->info());
    }
    d.adj_off[p + 1] = static_cast<int>(d.adj.size());
    d.star_off[p + 1] = static_cast<int>(d.star.size());
  }
}

// Everything that needs the triangulation itself; it is freed before the
// orthocenters are computed, so the two never take memory at once.
void copy_triangulation(const StratifiedMesh& m, const std::vector<Point3>& queries, PowerDiagram& d) {
  const int npts = static_cast<int>(m.points.size());
  Rt rt;
  {
    std::vector<std::pair<WP, int>> pts;
    pts.reserve(npts);
    d.sites.reserve(npts);
    for (int i = 0; i < npts; ++i) {
      const double w = m.weights[i];
      pts.push_back({WP(BP(m.points[i][0], m.points[i][1], m.points[i][2]), w * w), i});
      d.sites.push_back({m.points[i][0], m.points[i][1], m.points[i][2], w * w});
    }
    rt.insert(pts.begin(), pts.end());
  }
  d.dimension = rt.dimension();
  if (d.dimension < 3) return;
  d.present.assign(npts, 0);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) d.present[v->info()] = 1;

  int ncells = 0;
  for (auto c = rt.all_cells_begin(); c != rt.all_cells_end(); ++c) c->info() = ncells++;
  d.cells.resize(ncells);
  for (auto c = rt.all_cells_begin(); c != rt.all_cells_end(); ++c)
    for (int j = 0; j < 4; ++j) d.cells[c->info()][j] = vertex_id(rt, c->vertex(j));

  d.facet_edge.assign(static_cast<size_t>(ncells) * 4, -1);
  d.edges.reserve(rt.number_of_finite_facets());
  for (auto f = rt.finite_facets_begin(); f != rt.finite_facets_end(); ++f) {
    CH c = f->first;
    int i = f->second;
    if (rt.is_infinite(c)) {
      const CH nb = c->neighbor(i);
      i = nb->index(c);
      c = nb;
    }
    const CH nb = c->neighbor(i);
    VoronoiEdge e;
    for (int j = 0, k = 0; j < 4; ++j)
      if (j != i) e.key[k++] = c->vertex(j)->info();
    e.key = sorted_key(e.key);
    e.c0 = c->info();
    e.c1 = nb->info();
    e.apex0 = c->vertex(i)->info();
    e.apex1 = rt.is_infinite(nb) ? -1 : nb->vertex(nb->index(c))->info();
    const int id = static_cast<int>(d.edges.size());
    d.facet_edge[static_cast<size_t>(c->info()) * 4 + i] = id;
    d.facet_edge[static_cast<size_t>(nb->info()) * 4 + nb->index(c)] = id;
    d.edges.push_back(e);
  }
  copy_stars(rt, npts, d);

  d.located.assign(queries.size(), -1);
  CH hint;
  for (size_t q = 0; q < queries.size(); ++q) {
    const Point3& x = queries[q];
    const VH v = rt.nearest_power_vertex(BP(x[0], x[1], x[2]), hint);
    d.located[q] = v->info();
    hint = v->cell();
  }
}

}  // namespace

PowerDiagram build_power_diagram(const StratifiedMesh& m, const std::vector<Point3>& queries) {
  PowerDiagram d;
  copy_triangulation(m, queries, d);
  if (d.dimension < 3) return d;
  // Orthocenters certified to within rounding (CGAL's rt.dual(c) may be far
  // off on a sliver): the rounded Voronoi edges propose the exact tests.
  d.ortho.assign(d.cells.size(), {0, 0, 0});
  for (int c = 0; c < d.cell_count(); ++c)
    if (d.finite(c)) {
      const auto& k = d.cells[c];
      d.ortho[c] = power_orthocenter(d.sites[k[0]], d.sites[k[1]], d.sites[k[2]], d.sites[k[3]]);
    }
  return d;
}

}  // namespace delpsc::tbp
