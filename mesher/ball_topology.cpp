#include "mesher/ball_topology.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "mesher/polyline.h"

namespace delpsc::mesher {

namespace {

Point3 sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

std::pair<int, int> edge_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

struct UnionFind {
  std::vector<int> up;
  explicit UnionFind(size_t n) : up(n) { std::iota(up.begin(), up.end(), 0); }
  int find(int x) {
    while (up[x] != x) x = up[x] = up[up[x]];
    return x;
  }
  void unite(int a, int b) { up[find(a)] = find(b); }
};

}  // namespace

double point_segment_distance(const Point3& p, const Point3& a, const Point3& b) {
  const Point3 ab = sub(b, a), ap = sub(p, a);
  const double len2 = dot(ab, ab);
  double t = len2 > 0 ? dot(ap, ab) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const Point3 d{ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]};
  return std::sqrt(dot(d, d));
}

double point_triangle_distance(const Point3& p, const Point3& a, const Point3& b, const Point3& c) {
  const Point3 n = cross(sub(b, a), sub(c, a));
  const double n2 = dot(n, n);
  if (n2 > 0) {
    // The projection of p onto the plane, when inside the triangle, is the
    // closest point; otherwise the closest point is on an edge.
    const double h = dot(sub(p, a), n) / n2;
    const Point3 q{p[0] - h * n[0], p[1] - h * n[1], p[2] - h * n[2]};
    if (dot(cross(sub(b, a), sub(q, a)), n) >= 0 && dot(cross(sub(c, b), sub(q, b)), n) >= 0 &&
        dot(cross(sub(a, c), sub(q, c)), n) >= 0)
      return std::abs(h) * std::sqrt(n2);
  }
  return std::min({point_segment_distance(p, a, b), point_segment_distance(p, b, c), point_segment_distance(p, c, a)});
}

bool BallTopology::patch_is_disk(int patch, const Point3& c, double R) const {
  const auto& tris = psc_.patches[patch].triangles;
  const auto& V = psc_.vertices;
  std::vector<int> in;  // triangles the open ball meets
  std::vector<int> near;
  boxes_.near(patch, c, R, near);
  for (int t : near)
    if (point_triangle_distance(c, V[tris[t][0]], V[tris[t][1]], V[tris[t][2]]) < R) in.push_back(t);
  if (in.empty()) return true;
  // The edges and vertices the ball meets, once per triangle (index into
  // `in`) around them. Every triangle around such a cell meets the ball too,
  // so an edge listed once is on the patch's boundary (a curve with the
  // patch on both sides, fandisk's, is not).
  struct Cell {
    std::pair<int, int> key;
    int tri;
    bool operator<(const Cell& o) const { return key != o.key ? key < o.key : tri < o.tri; }
  };
  std::vector<Cell> edges, verts;
  for (size_t i = 0; i < in.size(); ++i) {
    const auto& t = tris[in[i]];
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      if (point_segment_distance(c, V[a], V[b]) < R) edges.push_back(Cell{edge_key(a, b), static_cast<int>(i)});
      if (distance(c, V[a]) < R) verts.push_back(Cell{{a, a}, static_cast<int>(i)});
    }
  }
  std::sort(edges.begin(), edges.end());
  std::sort(verts.begin(), verts.end());
  UnionFind uf(in.size());
  long chi = static_cast<long>(in.size());
  std::vector<int> boundary_verts;
  for (size_t i = 0, j; i < edges.size(); i = j) {
    for (j = i + 1; j < edges.size() && edges[j].key == edges[i].key; ++j) uf.unite(edges[j].tri, edges[i].tri);
    if (j - i == 1) {
      boundary_verts.push_back(edges[i].key.first);
      boundary_verts.push_back(edges[i].key.second);
    } else {
      --chi;
    }
  }
  std::sort(boundary_verts.begin(), boundary_verts.end());
  for (size_t i = 0, j; i < verts.size(); i = j) {
    for (j = i + 1; j < verts.size() && verts[j].key == verts[i].key; ++j) {}
    if (std::binary_search(boundary_verts.begin(), boundary_verts.end(), verts[i].key.first)) continue;
    ++chi;
    for (size_t k = i + 1; k < j; ++k) uf.unite(verts[k].tri, verts[i].tri);
  }
  int components = 0;
  for (size_t i = 0; i < in.size(); ++i)
    if (uf.find(static_cast<int>(i)) == static_cast<int>(i)) ++components;
  return components == 1 && chi == 1;
}

bool BallTopology::curve_is_arc(int curve, const Point3& c, double R) const {
  const Curve& cv = psc_.curves[curve];
  const auto& V = psc_.vertices;
  const int n = static_cast<int>(cv.vertices.size());
  // Pieces: segments the ball meets, joined at the inner vertices inside it.
  int segments = 0, joints = 0;
  for (int i = 0; i < cv.edge_count(); ++i)
    if (point_segment_distance(c, V[cv.vertices[i]], V[cv.vertices[(i + 1) % n]]) < R) ++segments;
  for (int i = cv.closed ? 0 : 1; i < (cv.closed ? n : n - 1); ++i)
    if (distance(c, V[cv.vertices[i]]) < R) ++joints;
  if (segments == 0) return true;
  // A closed curve entirely inside: as many joints as segments.
  return segments - joints == 1;
}

}  // namespace delpsc::mesher
