// The only CGAL translation unit of the generators: a constrained Delaunay
// triangulation of planar polygons with holes (caps of extrusions, pages).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <stdexcept>

#include "generators/builder.h"

namespace delpsc::gen {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Even-odd point-in-polygon (orientation-agnostic).
bool inside_loop(const std::vector<P2>& loop, const P2& q) {
  bool in = false;
  const std::size_t n = loop.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const P2& a = loop[i];
    const P2& b = loop[j];
    if ((a[1] > q[1]) != (b[1] > q[1]) && q[0] < (b[0] - a[0]) * (q[1] - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

}  // namespace

std::vector<Tri> triangulate_planar(const std::vector<Point3>& pts, const std::vector<int>& outer,
                                    const std::vector<std::vector<int>>& holes, const Point3& normal,
                                    const std::vector<int>& extra_points,
                                    const std::vector<std::array<int, 2>>& segments) {
  // A right-handed basis (u, v, normal): CCW in (u, v) is a +normal triangle.
  const Point3 nz = normalized(normal);
  const Point3 helper = std::fabs(nz[0]) < 0.9 ? Point3{1, 0, 0} : Point3{0, 1, 0};
  const Point3 u = normalized(cross(helper, nz));
  const Point3 v = cross(nz, u);
  auto project = [&](int id) { return P2{dot(pts[id], u), dot(pts[id], v)}; };

  Cdt cdt;
  std::map<int, Cdt::Vertex_handle> handle;
  auto insert = [&](int id) {
    if (handle.count(id)) return handle[id];
    const P2 q = project(id);
    Cdt::Vertex_handle h = cdt.insert(K::Point_2(q[0], q[1]));
    h->info() = id;
    handle[id] = h;
    return h;
  };
  std::vector<std::vector<P2>> loops2;
  std::size_t boundary_vertices = 0;
  auto add_loop = [&](const std::vector<int>& loop) {
    std::vector<P2> l2;
    for (int id : loop) {
      insert(id);
      l2.push_back(project(id));
    }
    for (std::size_t i = 0; i < loop.size(); ++i)
      cdt.insert_constraint(handle[loop[i]], handle[loop[(i + 1) % loop.size()]]);
    loops2.push_back(std::move(l2));
    boundary_vertices += loop.size();
  };
  add_loop(outer);
  for (const auto& hole : holes) add_loop(hole);
  for (int id : extra_points) insert(id);
  for (const auto& s : segments) cdt.insert_constraint(insert(s[0]), insert(s[1]));
  if (cdt.number_of_vertices() != handle.size())
    throw std::logic_error("triangulate_planar: constraints crossed (new vertices appeared)");

  std::vector<Tri> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    P2 c{0, 0};
    for (int k = 0; k < 3; ++k) {
      c[0] += f->vertex(k)->point().x() / 3;
      c[1] += f->vertex(k)->point().y() / 3;
    }
    bool in = inside_loop(loops2[0], c);
    for (std::size_t h = 1; h < loops2.size() && in; ++h) in = !inside_loop(loops2[h], c);
    if (in) out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  // Euler: a disk with h holes, B boundary and I interior points has B + 2I + 2h - 2 triangles.
  const std::size_t expected = boundary_vertices + 2 * (handle.size() - boundary_vertices) + 2 * holes.size() - 2;
  if (out.size() != expected) throw std::logic_error("triangulate_planar: region triangulation has wrong size");
  return out;
}

}  // namespace delpsc::gen
