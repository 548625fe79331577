// Foreign meshes (CGAL Mesh_3, TetGen): their labels mean nothing here, so
// each cell is given to the input element it lies on, by geometry alone:
// corners by position, edges to the curve both ends lie on (or, when the
// mesh has none, edges joining consecutive vertices along a curve), triangles to the nearest
// patch, tetrahedra to the volume containing their centroid.
#include <algorithm>
#include <cmath>

#include "verify/context.h"
#include "verify/simplices.h"

namespace delpsc {
namespace {

Point3 mean(const std::vector<Point3>& pts) {
  Point3 c{0, 0, 0};
  for (const auto& p : pts)
    for (int k = 0; k < 3; ++k) c[k] += p[k] / static_cast<double>(pts.size());
  return c;
}

// The curve both ends of an edge lie on (within tol), else -1. The chord of
// a curved feature leaves the curve, so the midpoint only breaks ties (both
// ends at corners shared by several curves).
int curve_of(const InputGeometry& g, int ncurves, const Point3& a, const Point3& b, double tol) {
  int best = -1;
  double best_mid = 0;
  const Point3 mid{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
  for (int c = 0; c < ncurves; ++c) {
    if (std::max(g.curve_distance(c, a), g.curve_distance(c, b)) > tol) continue;
    const double dm = g.curve_distance(c, mid);
    if (best < 0 || dm < best_mid) best = c, best_mid = dm;
  }
  return best;
}

}  // namespace

StratifiedMesh assign_labels_by_geometry(const Psc& psc, const StratifiedMesh& in, const InputGeometry& g, double tol,
                                         std::vector<std::string>& notes) {
  StratifiedMesh m = in;
  m.labels_trusted = true;  // from here on the labels are ours
  m.point_dimension.assign(m.points.size(), -1);
  const int ncurves = static_cast<int>(psc.curves.size());

  // Corners: the mesh vertex at each corner's position.
  m.corners.clear();
  int corners_missing = 0;
  for (size_t k = 0; k < psc.corners.size(); ++k) {
    const Point3& q = psc.vertices[psc.corners[k]];
    int best = -1;
    double best_d = tol;
    for (size_t v = 0; v < m.points.size(); ++v) {
      const Point3& p = m.points[v];
      const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (d <= best_d) best = static_cast<int>(v), best_d = d;
    }
    if (best >= 0) m.corners.push_back({best, static_cast<int>(k)});
    else ++corners_missing;
  }

  // Edges: the file's own, or when it has none, the triangle (and tet)
  // edges joining mesh vertices that are consecutive along a curve: the mesh
  // vertices within tol of each curve, ordered by arc length (a closed curve
  // wraps around). The chord between consecutive vertices of a coarse mesh of
  // a curved curve may leave the curve by far more than tol, so no distance
  // test on the chord; an edge across the curve joins vertices that are not
  // consecutive and is left out.
  if (m.edges.empty() && ncurves > 0) {
    std::vector<std::array<int, 2>> cand;
    for (const auto& t : m.triangles)
      for (int j = 0; j < 3; ++j) cand.push_back(edge_key(t.v[j], t.v[(j + 1) % 3]));
    for (const auto& t : m.tets)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) cand.push_back(edge_key(t.v[i], t.v[j]));
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    // Curves lie on patches: with triangles, only their vertices are looked at.
    std::vector<int> used;
    for (const auto& t : m.triangles) used.insert(used.end(), t.v.begin(), t.v.end());
    if (m.triangles.empty())
      for (const auto& e : cand) used.insert(used.end(), e.begin(), e.end());
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    // (curve, edge key) of every pair consecutive along a curve.
    std::vector<std::pair<std::array<int, 2>, int>> along;
    for (int c = 0; c < ncurves; ++c) {
      const Curve& curve = psc.curves[c];
      const double length = g.curve_length(c);
      std::vector<std::pair<double, int>> on;  // (arc length, mesh vertex)
      for (int v : used)
        if (g.curve_distance(c, m.points[v]) <= tol) on.push_back({g.curve_parameter(c, m.points[v]), v});
      if (!curve.closed && !curve.vertices.empty()) {
        // The ends sit at 0 and at the full length, also where both are one corner (a loop).
        const Point3& first = psc.vertices[curve.vertices.front()];
        const Point3& last = psc.vertices[curve.vertices.back()];
        for (auto& [t, v] : on) {
          const Point3& p = m.points[v];
          if (std::hypot(p[0] - first[0], p[1] - first[1], p[2] - first[2]) <= tol) t = 0;
          if (std::hypot(p[0] - last[0], p[1] - last[1], p[2] - last[2]) <= tol) {
            if (t == 0 && curve.vertices.front() == curve.vertices.back()) on.push_back({length, v});
            else t = length;
          }
        }
      }
      std::sort(on.begin(), on.end());
      for (size_t i = 1; i < on.size(); ++i)
        if (on[i].second != on[i - 1].second) along.push_back({edge_key(on[i - 1].second, on[i].second), c});
      if (curve.closed && on.size() > 2) along.push_back({edge_key(on.back().second, on.front().second), c});
    }
    std::sort(along.begin(), along.end());
    for (const auto& e : cand) {
      const auto it = std::lower_bound(along.begin(), along.end(), std::make_pair(e, -1));
      if (it != along.end() && it->first == e) m.edges.push_back({e, it->second});
    }
    notes.push_back("the mesh has no edges: " + std::to_string(m.edges.size()) +
                    " edges of its triangles and tetrahedra that join consecutive vertices along a curve were taken "
                    "as the curve meshes");
  } else {
    int unassigned = 0;
    for (auto& e : m.edges) {
      const Point3& a = m.points[e.v[0]];
      const Point3& b = m.points[e.v[1]];
      e.curve = curve_of(g, ncurves, a, b, tol);
      if (e.curve < 0) {
        // Keep it, on the nearest curve, so the vertices check names it.
        e.curve = g.nearest_curve(mean({a, b})).first;
        ++unassigned;
      }
    }
    if (unassigned > 0) notes.push_back(std::to_string(unassigned) + " edges lie on no curve; each was given to the nearest");
  }
  for (auto& t : m.triangles) t.patch = g.nearest_patch(mean({m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]]})).first;
  // Tetrahedra: regions of tets joined through faces that are not mesh
  // triangles; each region goes to the volume most of its centroids lie in
  // (a boundary sliver's centroid may fall just outside a curved input).
  int outside = 0;
  {
    std::vector<std::array<int, 3>> walls;
    for (const auto& t : m.triangles) walls.push_back(sorted_key(t.v));
    std::sort(walls.begin(), walls.end());
    std::vector<std::pair<std::array<int, 3>, int>> faces;
    for (size_t i = 0; i < m.tets.size(); ++i) {
      const auto& v = m.tets[i].v;
      for (int j = 0; j < 4; ++j)
        faces.push_back({sorted_key(std::array<int, 3>{v[(j + 1) % 4], v[(j + 2) % 4], v[(j + 3) % 4]}), static_cast<int>(i)});
    }
    const auto fg = group_keys(faces);
    UnionFind uf(static_cast<int>(m.tets.size()));
    for (size_t i = 0; i < fg.keys.size(); ++i)
      if (fg.owners[i].size() == 2 && !std::binary_search(walls.begin(), walls.end(), fg.keys[i]))
        uf.unite(fg.owners[i][0], fg.owners[i][1]);
    // Per region, (volume + 1) -> votes; -1 (outside) counts too. A region
    // votes with at most kVoters of its tetrahedra (in index order): enough
    // to outvote slivers, and cheap on a million tetrahedra.
    constexpr int kVoters = 31;
    std::vector<std::vector<int>> tally(m.tets.size());
    std::vector<int> voters(m.tets.size(), 0);
    const int nv = static_cast<int>(psc.volumes.size());
    for (size_t i = 0; i < m.tets.size(); ++i) {
      const int root = uf.find(static_cast<int>(i));
      if (voters[root] >= kVoters) continue;
      ++voters[root];
      const auto& v = m.tets[i].v;
      const int vote = g.volume_containing(mean({m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]}));
      if (vote < 0) ++outside;
      auto& t = tally[root];
      if (t.empty()) t.assign(nv + 1, 0);
      t[vote + 1]++;
    }
    for (size_t i = 0; i < m.tets.size(); ++i) {
      const auto& t = tally[uf.find(static_cast<int>(i))];
      m.tets[i].volume = static_cast<int>(std::max_element(t.begin(), t.end()) - t.begin()) - 1;
    }
  }
  notes.insert(notes.begin(), "the mesh's labels are foreign: every cell was assigned to an input element by geometry "
                              "(corners by position, edges to curves, triangles to the nearest patch, tetrahedra to the "
                              "volume containing their centroid)");
  if (corners_missing > 0) notes.push_back(std::to_string(corners_missing) + " corners have no mesh vertex at their position");
  if (outside > 0)
    notes.push_back(std::to_string(outside) + " of the tetrahedra polled have their centroid in no volume; every "
                    "tetrahedron took the majority volume of its region (tetrahedra joined through faces that are no "
                    "mesh triangle)");
  return m;
}

}  // namespace delpsc
