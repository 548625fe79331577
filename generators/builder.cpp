#include "generators/builder.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace delpsc::gen {

Rotation Rotation::random(Rng& rng) {
  // Shoemake's uniform unit quaternion from three portable uniforms.
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), c = std::sqrt(u1);
  const double x = a * std::sin(2 * kPi * u2), y = a * std::cos(2 * kPi * u2);
  const double z = c * std::sin(2 * kPi * u3), w = c * std::cos(2 * kPi * u3);
  Rotation r;
  r.rows[0] = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)};
  r.rows[1] = {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)};
  r.rows[2] = {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)};
  return r;
}

double Params::num(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("generator reads undeclared parameter " + key);
  return it->second;
}

Builder::Builder(std::string name) { psc_.name = std::move(name); }

int Builder::vertex(const Point3& p) {
  psc_.vertices.push_back(p);
  return static_cast<int>(psc_.vertices.size()) - 1;
}

int Builder::corner(int v) {
  auto [it, inserted] = corner_of_vertex_.emplace(v, static_cast<int>(psc_.corners.size()));
  if (inserted) psc_.corners.push_back(v);
  return it->second;
}

int Builder::curve(std::vector<int> vertices, bool closed) {
  Curve c;
  c.vertices = std::move(vertices);
  c.closed = closed;
  psc_.curves.push_back(std::move(c));
  ExpectedElement e;
  e.closed = closed;
  // A closed curve, or an open one looping through one corner, is a circle.
  const bool circle = closed || psc_.curves.back().vertices.front() == psc_.curves.back().vertices.back();
  e.betti = circle ? std::vector<int>{1, 1} : std::vector<int>{1, 0};
  expected_.curves.push_back(e);
  return static_cast<int>(psc_.curves.size()) - 1;
}

int Builder::patch(std::vector<Tri> triangles, int front, int back, std::vector<int> betti, int boundary_loops,
                   bool orientable) {
  Patch p;
  p.triangles = std::move(triangles);
  p.volumes = {front, back};
  psc_.patches.push_back(std::move(p));
  ExpectedElement e;
  e.betti = std::move(betti);
  e.boundary_loops = boundary_loops;
  e.orientable = orientable;
  expected_.patches.push_back(e);
  return static_cast<int>(psc_.patches.size()) - 1;
}

int Builder::volume(std::string name, std::vector<int> betti) {
  Volume v;
  v.name = std::move(name);
  psc_.volumes.push_back(std::move(v));
  ExpectedElement e;
  e.betti = std::move(betti);
  expected_.volumes.push_back(e);
  return static_cast<int>(psc_.volumes.size()) - 1;
}

void Builder::transform(const Rotation& rotation, const Point3& shift) {
  for (Point3& p : psc_.vertices) p = rotation.apply(p) + shift;
}

Psc Builder::finish() {
  if (complex_betti_.empty()) throw std::logic_error("generator did not set the complex betti numbers");
  expected_.complex_betti = complex_betti_;
  psc_.expected = expected_;
  return psc_;
}

std::vector<P2> circle_polygon(const P2& center, double radius, int segments, double phase) {
  std::vector<P2> out;
  for (int i = 0; i < segments; ++i) {
    const double t = phase + 2 * kPi * i / segments;
    out.push_back({center[0] + radius * std::cos(t), center[1] + radius * std::sin(t)});
  }
  return out;
}

ExtrudeResult extrude(Builder& b, const ExtrudeSpec& spec, int volume) {
  ExtrudeResult r;
  const int n = static_cast<int>(spec.outer.size());
  for (const P2& q : spec.outer) {
    r.bottom.push_back(b.vertex({q[0], q[1], spec.z0}));
    r.top.push_back(b.vertex({q[0], q[1], spec.z1}));
  }
  for (int i = 0; i < n; ++i) {
    b.corner(r.bottom[i]);
    b.corner(r.top[i]);
  }
  // Straight curves along the outer polygon's edges, bottom and top, then the verticals.
  for (int i = 0; i < n; ++i) b.curve({r.bottom[i], r.bottom[(i + 1) % n]}, false);
  for (int i = 0; i < n; ++i) b.curve({r.top[i], r.top[(i + 1) % n]}, false);
  for (int i = 0; i < n; ++i) r.vertical.push_back(b.curve({r.bottom[i], r.top[i]}, false));
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    // (a0, b0, b1) has normal (dy, -dx, 0)*height: outward for a CCW polygon.
    r.side.push_back(b.disk_patch({Tri{r.bottom[i], r.bottom[j], r.top[j]}, Tri{r.bottom[i], r.top[j], r.top[i]}},
                                  -1, volume));
  }
  const int layers = std::max(1, spec.wall_layers);
  std::vector<std::vector<int>> hole_bottom, hole_top;
  for (const std::vector<P2>& hole : spec.holes) {
    const int m = static_cast<int>(hole.size());
    std::vector<std::vector<int>> rings(layers + 1);
    for (int k = 0; k <= layers; ++k) {
      const double z = spec.z0 + (spec.z1 - spec.z0) * k / layers;
      for (const P2& q : hole) rings[k].push_back(b.vertex({q[0], q[1], z}));
    }
    b.curve(rings.front(), true);
    b.curve(rings.back(), true);
    std::vector<Tri> wall;
    for (int k = 0; k < layers; ++k)
      for (int i = 0; i < m; ++i) {
        const int j = (i + 1) % m;
        // Reversed w.r.t. the outer sides: the solid lies outside the hole.
        wall.push_back({rings[k][i], rings[k + 1][j], rings[k][j]});
        wall.push_back({rings[k][i], rings[k + 1][i], rings[k + 1][j]});
      }
    b.patch(std::move(wall), -1, volume, {1, 1, 0}, 2);
    hole_bottom.push_back(rings.front());
    hole_top.push_back(rings.back());
  }
  const int h = static_cast<int>(spec.holes.size());
  std::vector<int> seg_points;
  for (const auto& s : spec.bottom_segments) seg_points.insert(seg_points.end(), s.begin(), s.end());
  std::sort(seg_points.begin(), seg_points.end());
  seg_points.erase(std::unique(seg_points.begin(), seg_points.end()), seg_points.end());
  r.bottom_cap = b.patch(triangulate_planar(b.points(), r.bottom, hole_bottom, {0, 0, -1}, seg_points, spec.bottom_segments),
                         -1, volume, {1, h, 0}, h + 1);
  r.top_cap = b.patch(triangulate_planar(b.points(), r.top, hole_top, {0, 0, 1}), -1, volume, {1, h, 0}, h + 1);
  return r;
}

void add_convex_faces(Builder& b, const std::vector<ConvexFace>& faces) {
  std::map<std::pair<int, int>, int> edge_curve;
  for (const ConvexFace& f : faces) {
    const int n = static_cast<int>(f.loop.size());
    for (int i = 0; i < n; ++i) {
      const int u = f.loop[i], v = f.loop[(i + 1) % n];
      b.corner(u);
      const auto key = std::minmax(u, v);
      if (!edge_curve.count(key)) edge_curve[key] = b.curve({key.first, key.second}, false);
    }
  }
  for (const ConvexFace& f : faces) {
    std::vector<Tri> fan;
    for (std::size_t i = 1; i + 1 < f.loop.size(); ++i) fan.push_back({f.loop[0], f.loop[i], f.loop[i + 1]});
    b.disk_patch(std::move(fan), f.front, f.back);
  }
}

SurfaceMesh marching_tetrahedra(const std::function<double(const Point3&)>& f, const Point3& lo, const Point3& hi,
                                double h) {
  std::array<int, 3> n{};
  for (int k = 0; k < 3; ++k) n[k] = std::max(2, static_cast<int>(std::ceil((hi[k] - lo[k]) / h)));
  auto node_id = [&](int i, int j, int k) { return (static_cast<long>(k) * (n[1] + 1) + j) * (n[0] + 1) + i; };
  auto node_pos = [&](int i, int j, int k) {
    return Point3{lo[0] + (hi[0] - lo[0]) * i / n[0], lo[1] + (hi[1] - lo[1]) * j / n[1],
                  lo[2] + (hi[2] - lo[2]) * k / n[2]};
  };
  std::vector<double> value(static_cast<std::size_t>((n[0] + 1)) * (n[1] + 1) * (n[2] + 1));
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) value[node_id(i, j, k)] = f(node_pos(i, j, k));

  SurfaceMesh mesh;
  std::unordered_map<long long, int> edge_vertex;
  const long long stride = static_cast<long long>(value.size());
  auto crossing = [&](long a, long b, const Point3& pa, const Point3& pb) {
    const long long key = std::min(a, b) * stride + std::max(a, b);
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    // Clamped away from the nodes so no triangle degenerates; the clamped
    // point still lies on its own grid edge, so the surface stays embedded.
    double t = value[a] / (value[a] - value[b]);
    t = std::clamp(t, 0.05, 0.95);
    mesh.points.push_back(pa + t * (pb - pa));
    const int id = static_cast<int>(mesh.points.size()) - 1;
    edge_vertex.emplace(key, id);
    return id;
  };
  // Kuhn subdivision: one tetrahedron per axis permutation, all sharing the
  // cube's main diagonal, so neighbouring cubes agree on their shared faces.
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& perm : perms) {
          std::array<int, 3> c{i, j, k};
          std::array<long, 4> id{};
          std::array<Point3, 4> pos{};
          id[0] = node_id(c[0], c[1], c[2]);
          pos[0] = node_pos(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[perm[s]];
            id[s + 1] = node_id(c[0], c[1], c[2]);
            pos[s + 1] = node_pos(c[0], c[1], c[2]);
          }
          std::vector<int> in, out;
          for (int s = 0; s < 4; ++s) (value[id[s]] > 0 ? in : out).push_back(s);
          if (in.empty() || out.empty()) continue;
          auto X = [&](int a, int b) { return crossing(id[a], id[b], pos[a], pos[b]); };
          // Orients t so its normal points from inside node `a` to outside node `b`.
          auto emit = [&](Tri t, int a, int b) {
            const Point3 nrm = cross(mesh.points[t[1]] - mesh.points[t[0]], mesh.points[t[2]] - mesh.points[t[0]]);
            if (dot(nrm, pos[b] - pos[a]) < 0) std::swap(t[1], t[2]);
            mesh.triangles.push_back(t);
          };
          if (in.size() == 1 || out.size() == 1) {
            const bool lone_in = in.size() == 1;
            const int a = lone_in ? in[0] : out[0];
            const std::vector<int>& others = lone_in ? out : in;
            Tri t{X(a, others[0]), X(a, others[1]), X(a, others[2])};
            if (lone_in) emit(t, a, others[0]);
            else emit(t, others[0], a);
          } else {
            const int a = in[0], b = in[1], c2 = out[0], d = out[1];
            const int ac = X(a, c2), ad = X(a, d), bc = X(b, c2), bd = X(b, d);
            emit({ac, ad, bd}, a, c2);
            emit({ac, bd, bc}, a, c2);
          }
        }
  return mesh;
}

MeshTopology mesh_topology(const std::vector<Tri>& triangles) {
  std::map<int, int> parent;
  std::function<int(int)> find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<std::pair<int, int>, int> edges;
  for (const Tri& t : triangles) {
    for (int v : t) parent.emplace(v, v);
    for (int s = 0; s < 3; ++s) edges[std::minmax(t[s], t[(s + 1) % 3])]++;
  }
  for (const Tri& t : triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  MeshTopology topo;
  for (auto& [v, p] : parent)
    if (find(v) == v) ++topo.components;
  topo.euler = static_cast<int>(parent.size()) - static_cast<int>(edges.size()) + static_cast<int>(triangles.size());
  return topo;
}

std::vector<Tri> add_surface(Builder& b, const SurfaceMesh& mesh) {
  const int base = b.vertex_count();
  for (const Point3& p : mesh.points) b.vertex(p);
  std::vector<Tri> out;
  for (const Tri& t : mesh.triangles) out.push_back({t[0] + base, t[1] + base, t[2] + base});
  return out;
}

}  // namespace delpsc::gen
