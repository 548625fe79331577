#include "psc/crossings.h"

#include <algorithm>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

namespace delpsc {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, std::size_t,
                                                        CGAL::Box_intersection_d::ID_EXPLICIT>;

struct Flat {
  TriangleRef ref;
  std::array<int, 3> v;
};

P point(const Psc& psc, int i) {
  const Point3& p = psc.vertices[i];
  return P(p[0], p[1], p[2]);
}

// Exact test: do triangles a and b meet other than along what they share?
bool crosses(const Psc& psc, const Flat& a, const Flat& b) {
  int shared = 0;
  std::array<bool, 3> a_shared{false, false, false}, b_shared{false, false, false};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a.v[i] == b.v[j]) {
        ++shared;
        a_shared[i] = b_shared[j] = true;
      }
  const K::Triangle_3 ta(point(psc, a.v[0]), point(psc, a.v[1]), point(psc, a.v[2]));
  const K::Triangle_3 tb(point(psc, b.v[0]), point(psc, b.v[1]), point(psc, b.v[2]));
  if (shared == 0) return CGAL::do_intersect(ta, tb);
  if (shared == 1) {
    // They touch at the shared vertex; they cross if the edge of either that
    // avoids it meets the other triangle.
    auto far_edge = [&](const Flat& t, const std::array<bool, 3>& s) {
      int i = 0;
      while (s[i]) ++i;
      int j = (i + 1) % 3;
      if (s[j]) j = (i + 2) % 3;
      return K::Segment_3(point(psc, t.v[i]), point(psc, t.v[j]));
    };
    return CGAL::do_intersect(far_edge(a, a_shared), tb) || CGAL::do_intersect(far_edge(b, b_shared), ta);
  }
  if (shared == 2) {
    // A shared edge: they overlap only when coplanar with both third vertices
    // on the same side of the edge (a fold back onto itself).
    int ia = 0, ib = 0;
    while (a_shared[ia]) ++ia;
    while (b_shared[ib]) ++ib;
    int e0 = -1, e1 = -1;
    for (int i = 0; i < 3; ++i)
      if (a_shared[i]) (e0 < 0 ? e0 : e1) = a.v[i];
    const P p0 = point(psc, e0), p1 = point(psc, e1), qa = point(psc, a.v[ia]), qb = point(psc, b.v[ib]);
    if (CGAL::orientation(p0, p1, qa, qb) != CGAL::COPLANAR) return false;
    return CGAL::coplanar_orientation(p0, p1, qa, qb) == CGAL::POSITIVE;
  }
  return false;  // same vertex set: reported as a repeated triangle elsewhere
}

}  // namespace

std::vector<std::pair<TriangleRef, TriangleRef>> find_crossing_triangles(const Psc& psc,
                                                                         int max_pairs) {
  std::vector<Flat> flat;
  for (int p = 0; p < static_cast<int>(psc.patches.size()); ++p)
    for (int t = 0; t < static_cast<int>(psc.patches[p].triangles.size()); ++t)
      flat.push_back({{p, t}, psc.patches[p].triangles[t]});

  std::vector<Box> boxes;
  boxes.reserve(flat.size());
  for (std::size_t i = 0; i < flat.size(); ++i) {
    const auto& v = flat[i].v;
    const CGAL::Bbox_3 b = point(psc, v[0]).bbox() + point(psc, v[1]).bbox() + point(psc, v[2]).bbox();
    boxes.emplace_back(b, i);
  }

  std::vector<std::pair<std::size_t, std::size_t>> hits;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    const std::size_t i = std::min(x.handle(), y.handle()), j = std::max(x.handle(), y.handle());
    if (crosses(psc, flat[i], flat[j])) hits.emplace_back(i, j);
  });
  // The box traversal order is not part of our contract: sort for determinism.
  std::sort(hits.begin(), hits.end());
  std::vector<std::pair<TriangleRef, TriangleRef>> out;
  for (const auto& [i, j] : hits) {
    if (static_cast<int>(out.size()) >= max_pairs) break;
    out.push_back({flat[i].ref, flat[j].ref});
  }
  return out;
}

}  // namespace delpsc
