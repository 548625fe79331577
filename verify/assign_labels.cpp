// Foreign meshes (CGAL Mesh_3, TetGen): their labels mean nothing here, so
// each cell is given to the input element it lies on, by geometry alone:
// corners by position, edges to the nearest curve, triangles to the nearest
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

// The curve all the sample points lie on (within tol), else -1.
int curve_of(const InputGeometry& g, int ncurves, const std::vector<Point3>& samples, double tol) {
  int best = -1;
  double best_d = tol;
  for (int c = 0; c < ncurves; ++c) {
    double d = 0;
    for (const auto& s : samples) d = std::max(d, g.curve_distance(c, s));
    if (d <= best_d) best = c, best_d = d;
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

  // Edges: the file's own, or when it has none, the triangle edges lying on a curve.
  if (m.edges.empty() && ncurves > 0) {
    std::vector<std::array<int, 2>> cand;
    for (const auto& t : m.triangles)
      for (int j = 0; j < 3; ++j) cand.push_back(edge_key(t.v[j], t.v[(j + 1) % 3]));
    for (const auto& t : m.tets)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) cand.push_back(edge_key(t.v[i], t.v[j]));
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    for (const auto& e : cand) {
      const Point3& a = m.points[e[0]];
      const Point3& b = m.points[e[1]];
      const int c = curve_of(g, ncurves, {a, b, {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}}, tol);
      if (c >= 0) m.edges.push_back({e, c});
    }
    notes.push_back("the mesh has no edges: " + std::to_string(m.edges.size()) +
                    " edges of its triangles and tetrahedra that lie on curves were taken as the curve meshes");
  } else {
    int unassigned = 0;
    for (auto& e : m.edges) {
      const Point3& a = m.points[e.v[0]];
      const Point3& b = m.points[e.v[1]];
      e.curve = curve_of(g, ncurves, {a, b, {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}}, tol);
      if (e.curve < 0) {
        // Keep it, on the nearest curve, so the vertices check names it.
        e.curve = g.nearest_curve(mean({a, b})).first;
        ++unassigned;
      }
    }
    if (unassigned > 0) notes.push_back(std::to_string(unassigned) + " edges lie on no curve; each was given to the nearest");
  }
  for (auto& t : m.triangles) t.patch = g.nearest_patch(mean({m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]]})).first;
  int outside = 0;
  for (auto& t : m.tets) {
    t.volume = g.volume_containing(mean({m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]], m.points[t.v[3]]}));
    if (t.volume < 0) ++outside;
  }
  notes.insert(notes.begin(), "the mesh's labels are foreign: every cell was assigned to an input element by geometry "
                              "(corners by position, edges to curves, triangles to the nearest patch, tetrahedra to the "
                              "volume containing their centroid)");
  if (corners_missing > 0) notes.push_back(std::to_string(corners_missing) + " corners have no mesh vertex at their position");
  if (outside > 0) notes.push_back(std::to_string(outside) + " tetrahedra have their centroid in no volume");
  return m;
}

}  // namespace delpsc
