// Check `vertices`: every vertex of Skl_i S|sigma lies on sigma (T2's
// "vertices only in sigma"), measured against the input geometry with a
// tolerance relative to the bounding box, decided exactly (on_element.h).
// Also the corners are present and each point's recorded dimension agrees
// with where it lies.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "verify/context.h"
#include "verify/on_element.h"
#include "verify/simplices.h"

namespace delpsc {
namespace {

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

// Unique (vertex, element) pairs of a stratum, so a vertex shared by many
// cells is judged (and reported) once per element.
template <typename VerticesOf>
std::vector<std::array<int, 2>> vertex_element_pairs(const std::vector<std::vector<int>>& cells_per_element,
                                                     const VerticesOf& vertices_of) {
  std::vector<std::array<int, 2>> pairs;
  for (size_t e = 0; e < cells_per_element.size(); ++e)
    for (int cell : cells_per_element[e])
      for (int v : vertices_of(cell)) pairs.push_back({v, static_cast<int>(e)});
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace

CheckResult check_vertices(const VerifyContext& ctx) {
  CheckResult r;
  const auto& m = ctx.mesh;
  const double diag = ctx.geometry.diagonal() > 0 ? ctx.geometry.diagonal() : 1.0;
  double max_corner = 0, max_curve = 0, max_patch = 0;
  int outside_volume = 0, undecided_inside = 0;

  for (size_t k = 0; k < ctx.psc.corners.size(); ++k) {
    const int v = ctx.corner_vertex[k];
    if (v < 0) {
      add_finding(r, ctx, "corner-missing", corner_name(static_cast<int>(k)), {},
                  corner_name(static_cast<int>(k)) + " has no corner cell in the mesh");
      continue;
    }
    const Point3& a = m.points[v];
    const Point3& b = ctx.psc.vertices[ctx.psc.corners[k]];
    const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    max_corner = std::max(max_corner, d);
    if (!on_corner(ctx, static_cast<int>(k), a))
      add_finding(r, ctx, "vertex-off-corner", corner_name(static_cast<int>(k)), {v},
                  "vertex " + std::to_string(v) + " of " + corner_name(static_cast<int>(k)) + " is " + fmt(d / diag) +
                      " diagonals from the corner");
  }

  for (const auto& [v, c] : vertex_element_pairs(ctx.curve_edges, [&](int e) {
         return m.edges[e].v;
       })) {
    const double d = ctx.geometry.curve_distance(c, m.points[v]);
    max_curve = std::max(max_curve, d);
    if (!on_curve(ctx, c, m.points[v], d))
      add_finding(r, ctx, "vertex-off-curve", curve_name(c), {v},
                  "vertex " + std::to_string(v) + " of the mesh of " + curve_name(c) + " is " + fmt(d / diag) +
                      " diagonals off the curve");
  }

  std::vector<std::array<int, 2>> on_pairs;  // (vertex, patch) with the vertex on the patch
  for (const auto& [v, p] : vertex_element_pairs(ctx.patch_triangles, [&](int t) {
         return m.triangles[t].v;
       })) {
    const double d = ctx.geometry.patch_distance(p, m.points[v]);
    max_patch = std::max(max_patch, d);
    if (on_patch(ctx, p, m.points[v], d)) on_pairs.push_back({v, p});
    else
      add_finding(r, ctx, "vertex-off-patch", patch_name(p), {v},
                  "vertex " + std::to_string(v) + " of the mesh of " + patch_name(p) + " is " + fmt(d / diag) +
                      " diagonals off the patch");
  }

  // Vertices of the volume's boundary patches are judged against those
  // patches above; the others must lie inside (ray parity).
  std::vector<std::vector<char>> on_boundary(ctx.psc.volumes.size());
  for (size_t vol = 0; vol < ctx.psc.volumes.size(); ++vol) {
    on_boundary[vol].assign(m.points.size(), 0);
    const auto& patches = ctx.inc.volume_patches[vol];
    for (const auto& [v, p] : on_pairs)
      if (std::find(patches.begin(), patches.end(), p) != patches.end()) on_boundary[vol][v] = 1;
  }
  for (const auto& [v, vol] : vertex_element_pairs(ctx.volume_tets, [&](int t) {
         return m.tets[t].v;
       })) {
    if (on_boundary[vol][v]) continue;
    const int inside = in_volume_exact(ctx, vol, m.points[v]);
    if (inside == 0) ++undecided_inside;
    if (inside < 0) {
      ++outside_volume;
      add_finding(r, ctx, "vertex-outside-volume", volume_name(vol), {v},
                  "vertex " + std::to_string(v) + " of the mesh of " + volume_name(vol) + " lies outside the volume");
    }
  }

  for (int e : ctx.unassigned_edges)
    add_finding(r, ctx, "cell-unassigned", "mesh", {m.edges[e].v[0], m.edges[e].v[1]},
                "edge " + std::to_string(e) + " lies on no curve");
  for (int t : ctx.unassigned_triangles)
    add_finding(r, ctx, "cell-unassigned", "mesh", {m.triangles[t].v.begin(), m.triangles[t].v.end()},
                "triangle " + std::to_string(t) + " lies on no patch");
  for (int t : ctx.unassigned_tets)
    add_finding(r, ctx, "cell-unassigned", "mesh", {m.tets[t].v.begin(), m.tets[t].v.end()},
                "tetrahedron " + std::to_string(t) + " lies in no volume");

  // The recorded dimension of each used point against where it lies.
  int dimension_checked = 0;
  if (m.labels_trusted && m.point_dimension.size() == m.points.size()) {
    std::vector<char> used(m.points.size(), 0);
    for (const auto& e : m.edges) for (int v : e.v) used[v] = 1;
    for (const auto& t : m.triangles) for (int v : t.v) used[v] = 1;
    for (const auto& t : m.tets) for (int v : t.v) used[v] = 1;
    for (const auto& c : m.corners) used[c.vertex] = 1;
    for (size_t v = 0; v < m.points.size(); ++v) {
      const int dim = m.point_dimension[v];
      if (!used[v] || dim < 0) continue;
      ++dimension_checked;
      const Point3& p = m.points[v];
      const int actual = on_some_corner(ctx, p) ? 0 : on_some_curve(ctx, p) ? 1 : on_some_patch(ctx, p) ? 2 : 3;
      if (actual != dim)
        add_finding(r, ctx, "point-dimension-mismatch", "mesh", {static_cast<int>(v)},
                    "vertex " + std::to_string(v) + " is recorded with dimension " + std::to_string(dim) +
                        " but lies on an element of dimension " + std::to_string(actual));
    }
  }

  if (undecided_inside > 0)
    mark_undecided(r, std::to_string(undecided_inside) + " volume vertices whose every probe passes exactly through an "
                          "edge or vertex of the volume's boundary: inside or outside not decided");
  r.figures = {{"max_corner_distance_rel", max_corner / diag},
               {"max_curve_distance_rel", max_curve / diag},
               {"max_patch_distance_rel", max_patch / diag},
               {"vertices_outside_volume", static_cast<double>(outside_volume)},
               {"point_dimensions_checked", static_cast<double>(dimension_checked)},
               {"tolerance_rel", ctx.options.tolerance_rel}};
  return r;
}

}  // namespace delpsc
