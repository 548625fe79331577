// The output: the stratified mesh Skl_i S|sigma of every element, numbered
// in a fixed order (by element dimension, element, position along it), with
// the refinement's structures freed first so the peak memory is mesh3's.
#include <algorithm>
#if defined(__GLIBC__)
#include <malloc.h>  // malloc_trim
#endif

#include "mesher/detail/mesher.h"

namespace delpsc::mesher {
namespace {

// What the refinement freed is scattered through the heap (hash nodes,
// deque blocks, the queues' blocks): no hole fits an output array, which
// would go on top of it. output() gives the free pages back to the system
// before allocating each of them.
void give_back_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace

// The search structures and queues of the refinement are done with: their
// memory goes to the output (the large arrays below are reserved to their
// exact sizes, so none of them doubles while the triangulation lives).
void Mesher::release_refinement() {
  domain_.release_search_structures();
  release(dirty_);
  release(in_dirty_);
  release(ball_settled_);
  release(starved_);
  release(star_);
  release(conflict_boundary_);
  release(conflict_internal_);
  release(conflict_cells_);
  release(old_);
  release(points_);
  release(size_queue_);
  release(ball_grid_);
}

// The points in the fixed numbering (by element dimension, element,
// position along it), then the corners and curve edges from the balls; frees
// the vertex records. Returns the new index of each record (-1 dropped).
std::vector<int> Mesher::output_points() {
  StratifiedMesh& m = result_.mesh;
  std::vector<int> order;
  order.reserve(records_.size());
  for (size_t i = 0; i < records_.size(); ++i)
    if (records_[i].dim >= 0) order.push_back(static_cast<int>(i));
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const VertexRecord &p = records_[a], &q = records_[b];
    return std::tie(p.dim, p.element, p.order, a) < std::tie(q.dim, q.element, q.order, b);
  });
  std::vector<int> index(records_.size(), -1);
  m.points.reserve(order.size());
  m.weights.reserve(order.size());
  m.point_dimension.reserve(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    const VertexRecord& r = records_[order[i]];
    index[order[i]] = static_cast<int>(i);
    m.points.push_back(r.p);
    m.weights.push_back(r.radius);  // the format's "weight" is the radius
    m.point_dimension.push_back(std::min(r.dim, 3));
  }
  release(order);
  std::vector<int> of_ball(protection_->balls().size(), -1);
  for (size_t i = 0; i < records_.size(); ++i)
    if (records_[i].ball >= 0 && records_[i].dim >= 0) of_ball[records_[i].ball] = index[i];
  // From here on the triangulation's vertex ids go through `index` only.
  release(records_);
  for (size_t k = 0; k < psc_.corners.size(); ++k)
    if (of_ball[k] >= 0) m.corners.push_back({of_ball[k], static_cast<int>(k)});
  const auto& seqs = protection_->curve_sequences();
  for (size_t c = 0; c < seqs.size(); ++c)
    for (size_t i = 0; i + 1 < seqs[c].size(); ++i) {
      const int a = of_ball[seqs[c][i]], b = of_ball[seqs[c][i + 1]];
      if (a >= 0 && b >= 0 && a != b) m.edges.push_back({{a, b}, static_cast<int>(c)});
    }
  return index;
}

// The restricted triangles of each patch, oriented like the input triangle
// their dual met; frees the table of restricted facets.
void Mesher::output_triangles(const std::vector<int>& index) {
  StratifiedMesh& m = result_.mesh;
  size_t triangles = 0;
  for (const auto& [k, entry] : restricted_)
    if (index[k[0]] >= 0 && index[k[1]] >= 0 && index[k[2]] >= 0) triangles += entry.hits.size();
  m.triangles.reserve(triangles);
  for (const auto& [k, entry] : restricted_) {
    const Hits& hits = entry.hits;
    std::array<int, 3> v{index[k[0]], index[k[1]], index[k[2]]};
    if (v[0] < 0 || v[1] < 0 || v[2] < 0) continue;
    for (const Hit& h : hits) {
      const K::Triangle_3& t = domain_.triangle(h.tri);
      const V3 n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
      const P3 a = to_cgal(m.points[v[0]]), b = to_cgal(m.points[v[1]]), c = to_cgal(m.points[v[2]]);
      std::array<int, 3> w = v;
      if (CGAL::cross_product(b - a, c - a) * n < 0) std::swap(w[1], w[2]);
      m.triangles.push_back({w, h.patch});
    }
  }
  restricted_.release();
  give_back_free_memory();
  std::sort(m.triangles.begin(), m.triangles.end(), [](const auto& a, const auto& b) {
    return std::tie(a.patch, a.v) < std::tie(b.patch, b.v);
  });
}

// The labelled cells whose vertices are all in the output, positively
// oriented, sorted, smallest index first.
void Mesher::output_tets(const std::vector<int>& index) {
  StratifiedMesh& m = result_.mesh;
  auto tet_of = [&](CH c, std::array<int, 4>& v) {
    if (c->info().id < 0) return false;
    for (int i = 0; i < 4; ++i) {
      v[i] = index[c->vertex(i)->info().id];
      if (v[i] < 0) return false;
    }
    return true;
  };
  size_t tets = 0;
  std::array<int, 4> v;
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) tets += tet_of(c, v);
  m.tets.reserve(tets);
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) {
    if (!tet_of(c, v)) continue;
    const P3 p0 = to_cgal(m.points[v[0]]), p1 = to_cgal(m.points[v[1]]), p2 = to_cgal(m.points[v[2]]),
             p3 = to_cgal(m.points[v[3]]);
    if (CGAL::orientation(p0, p1, p2, p3) == CGAL::NEGATIVE) std::swap(v[2], v[3]);
    m.tets.push_back({v, c->info().id});
  }
  std::sort(m.tets.begin(), m.tets.end(), [](const auto& a, const auto& b) {
    auto sa = a.v, sb = b.v;
    std::sort(sa.begin(), sa.end());
    std::sort(sb.begin(), sb.end());
    return std::tie(a.volume, sa) < std::tie(b.volume, sb);
  });
  for (auto& t : m.tets) {
    // Even permutation putting the smallest index first.
    auto& w = t.v;
    const int i = static_cast<int>(std::min_element(w.begin(), w.end()) - w.begin());
    static const int perm[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
    const auto u = w;
    for (int j = 0; j < 4; ++j) w[j] = u[perm[i][j]];
  }
}

void Mesher::output() {
  release_refinement();
  const std::vector<int> index = output_points();
  give_back_free_memory();
  output_triangles(index);
  if (!params_.surface_only) output_tets(index);
  result_.mesh.has_weights = true;
  result_.mesh.labels_trusted = true;
}

}  // namespace delpsc::mesher
