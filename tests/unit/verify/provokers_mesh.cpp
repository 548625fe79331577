// Provokers of the vertices, manifold, boundary, topology and quality kinds:
// one mutation each of a DelPSC mesh of the box (or of three boxes sharing
// faces), and two hand-made patches where only a construction gives the case.
#include <algorithm>

#include "complexes.h"
#include "delpsc_cases.h"
#include "provokers.h"

namespace delpsc::testing {
namespace {

const Case& box() {
  static const Case c = delpsc_case("box", 0.1);
  return c;
}
const Case& boxes() {
  static const Case c = delpsc_case("multi-volume-3", 0.1);
  return c;
}


// Indices of the cells of one element.
std::vector<int> edges_of(const StratifiedMesh& m, int curve) {
  std::vector<int> out;
  for (size_t i = 0; i < m.edges.size(); ++i)
    if (m.edges[i].curve == curve) out.push_back(static_cast<int>(i));
  return out;
}
std::vector<int> triangles_of(const StratifiedMesh& m, int patch) {
  std::vector<int> out;
  for (size_t i = 0; i < m.triangles.size(); ++i)
    if (m.triangles[i].patch == patch) out.push_back(static_cast<int>(i));
  return out;
}

// The vertices of curve c's mesh in order along it (an open curve with >= 2 edges).
std::vector<int> curve_path(const StratifiedMesh& m, int c) {
  std::vector<std::array<int, 2>> e;
  for (int i : edges_of(m, c)) e.push_back(m.edges[i].v);
  std::vector<int> path;
  for (const auto& a : e) {  // start at a vertex used once
    for (int v : a) {
      int uses = 0;
      for (const auto& b : e) uses += (b[0] == v) + (b[1] == v);
      if (uses == 1 && path.empty()) path.push_back(v);
    }
  }
  while (path.size() <= e.size()) {
    const int last = path.back();
    bool grown = false;
    for (const auto& a : e)
      for (int j = 0; j < 2 && !grown; ++j)
        if (a[j] == last && (path.size() < 2 || a[1 - j] != path[path.size() - 2])) {
          path.push_back(a[1 - j]);
          grown = true;
        }
    if (!grown) break;
  }
  return path;
}

// A triangle of patch p that has an edge of a curve, and that edge.
int triangle_on_a_curve(const StratifiedMesh& m, int p) {
  for (int t : triangles_of(m, p))
    for (const auto& e : m.edges)
      for (int j = 0; j < 3; ++j) {
        const int a = m.triangles[t].v[j], b = m.triangles[t].v[(j + 1) % 3];
        if ((e.v[0] == a && e.v[1] == b) || (e.v[0] == b && e.v[1] == a)) return t;
      }
  return -1;
}

// A triangle of patch p none of whose vertices lies on a curve: removing it makes a hole.
int interior_triangle(const StratifiedMesh& m, int p) {
  for (int t : triangles_of(m, p)) {
    const auto& v = m.triangles[t].v;
    if (m.point_dimension[v[0]] == 2 && m.point_dimension[v[1]] == 2 && m.point_dimension[v[2]] == 2) return t;
  }
  return -1;
}

void add_point(StratifiedMesh& m, const Point3& p, int dimension) {
  m.points.push_back(p);
  m.point_dimension.push_back(dimension);
  if (m.has_weights) m.weights.push_back(0);
}

ProvokerTable vertices_provokers() {
  ProvokerTable t;
  t["corner-missing"] = [] {
    Case c = box();
    c.mesh.corners.erase(c.mesh.corners.begin());
    return judge(c, {"vertices"});
  };
  t["vertex-off-corner"] = [] {
    Case c = box();
    c.mesh.corners[0].vertex = c.mesh.corners[1].vertex;
    return judge(c, {"vertices"});
  };
  t["vertex-off-curve"] = [] {
    Case c = box();
    const int v = vertex_of_dimension(c.mesh, 1);
    for (double& x : c.mesh.points[v]) x = 0.9 * x + 0.05;  // toward the box's inside
    return judge(c, {"vertices"});
  };
  t["vertex-off-patch"] = [] {
    Case c = box();
    const int v = vertex_of_dimension(c.mesh, 2);
    for (double& x : c.mesh.points[v]) x = 0.9 * x + 0.05;
    return judge(c, {"vertices"});
  };
  t["vertex-outside-volume"] = [] {
    Case c = box();
    const int v = vertex_of_dimension(c.mesh, 3);
    for (double& x : c.mesh.points[v]) x += 10;
    return judge(c, {"vertices"});
  };
  t["point-dimension-mismatch"] = [] {
    Case c = box();
    c.mesh.point_dimension[vertex_of_dimension(c.mesh, 2)] = 3;
    return judge(c, {"vertices"});
  };
  t["cell-unassigned"] = [] {
    // A foreign mesh with a tetrahedron far outside the box: no volume claims it.
    Case c = box();
    const int n = static_cast<int>(c.mesh.points.size());
    for (const Point3& p : {Point3{10, 10, 10}, Point3{11, 10, 10}, Point3{10, 11, 10}, Point3{10, 10, 11}})
      add_point(c.mesh, p, -1);
    c.mesh.tets.push_back({{n, n + 1, n + 2, n + 3}, -1});
    c.mesh.labels_trusted = false;
    c.mesh.has_weights = false;
    return judge(c, {"vertices"});
  };
  return t;
}

ProvokerTable manifold_provokers() {
  ProvokerTable t;
  t["empty-element"] = [] {
    Case c = box();
    for (int i : edges_of(c.mesh, 0)) c.mesh.edges[i].curve = 1;
    return judge(c, {"manifold"});
  };
  t["degenerate-edge"] = [] {
    Case c = box();
    c.mesh.edges.push_back({{c.mesh.edges[0].v[0], c.mesh.edges[0].v[0]}, c.mesh.edges[0].curve});
    return judge(c, {"manifold"});
  };
  t["degenerate-triangle"] = [] {
    Case c = box();
    c.mesh.triangles[0].v[2] = c.mesh.triangles[0].v[0];
    return judge(c, {"manifold"});
  };
  t["degenerate-tet"] = [] {
    Case c = box();
    c.mesh.tets[0].v[3] = c.mesh.tets[0].v[0];
    return judge(c, {"manifold"});
  };
  t["duplicate-edge"] = [] {
    Case c = box();
    c.mesh.edges.push_back(c.mesh.edges[0]);
    return judge(c, {"manifold"});
  };
  t["duplicate-triangle"] = [] {
    Case c = box();
    c.mesh.triangles.push_back(c.mesh.triangles[0]);
    return judge(c, {"manifold"});
  };
  t["duplicate-tet"] = [] {
    Case c = box();
    c.mesh.tets.push_back(c.mesh.tets[0]);
    return judge(c, {"manifold"});
  };
  t["curve-vertex-degree"] = [] {
    Case c = box();
    const auto path = curve_path(c.mesh, 0);
    c.mesh.edges.push_back({{path[1], path.back()}, 0});
    return judge(c, {"manifold"});
  };
  t["curve-disconnected"] = [] {
    Case c = box();
    const auto e = edges_of(c.mesh, 0);
    const auto path = curve_path(c.mesh, 0);
    for (int i : e)  // an inner edge of the path
      if (c.mesh.edges[i].v[0] != path.front() && c.mesh.edges[i].v[1] != path.front() &&
          c.mesh.edges[i].v[0] != path.back() && c.mesh.edges[i].v[1] != path.back()) {
        c.mesh.edges.erase(c.mesh.edges.begin() + i);
        break;
      }
    return judge(c, {"manifold"});
  };
  t["edge-in-three-triangles"] = [] {
    Case c = box();
    auto tri = c.mesh.triangles[triangles_of(c.mesh, 0).back()];
    for (int w : c.mesh.triangles[triangles_of(c.mesh, 0).front()].v)
      if (w != tri.v[0] && w != tri.v[1] && w != tri.v[2]) tri.v[2] = w;
    // Twice: the edge (v0, v1) now has its two triangles and two more.
    c.mesh.triangles.push_back(tri);
    std::swap(tri.v[0], tri.v[1]);
    for (int w : c.mesh.triangles[triangles_of(c.mesh, 0)[1]].v)
      if (w != tri.v[0] && w != tri.v[1] && w != tri.v[2]) tri.v[2] = w;
    c.mesh.triangles.push_back(tri);
    return judge(c, {"manifold"});
  };
  t["vertex-link-not-disk"] = [] {
    // A second fan at a vertex of patch 0: a triangle with two far vertices of the patch.
    Case c = box();
    const auto tris = triangles_of(c.mesh, 0);
    const auto& first = c.mesh.triangles[tris.front()].v;
    const auto& last = c.mesh.triangles[tris.back()].v;
    c.mesh.triangles.push_back({{first[0], last[0], last[1]}, 0});
    return judge(c, {"manifold"});
  };
  t["triangle-in-three-tets"] = [] {
    Case c = box();
    auto tet = c.mesh.tets[0];
    for (const auto& other : c.mesh.tets)
      for (int w : other.v)
        if (std::find(c.mesh.tets[0].v.begin(), c.mesh.tets[0].v.end(), w) == c.mesh.tets[0].v.end()) tet.v[3] = w;
    c.mesh.tets.push_back(tet);
    c.mesh.tets.push_back(tet);
    std::swap(c.mesh.tets.back().v[0], c.mesh.tets.back().v[1]);
    return judge(c, {"manifold"});
  };
  t["inverted-tet"] = [] {
    Case c = box();
    std::swap(c.mesh.tets[0].v[0], c.mesh.tets[0].v[1]);
    return judge(c, {"manifold"});
  };
  t["inconsistent-orientation"] = t["inverted-tet"];
  t["vertex-link-not-sphere-or-disk"] = [] {
    // A tetrahedron hanging from one vertex of the volume by that vertex alone.
    Case c = box();
    const int v = c.mesh.tets[0].v[0];
    const Point3 p = c.mesh.points[v];
    const int n = static_cast<int>(c.mesh.points.size());
    for (int k = 0; k < 3; ++k) {
      Point3 q = p;
      q[k] += 0.01;
      add_point(c.mesh, q, 3);
    }
    c.mesh.tets.push_back({{v, n, n + 1, n + 2}, 0});
    return judge(c, {"manifold"});
  };
  t["triangle-in-two-patches"] = [] {
    Case c = box();
    auto tri = c.mesh.triangles[0];
    tri.patch = (tri.patch + 1) % 6;
    c.mesh.triangles.push_back(tri);
    return judge(c, {"manifold"});
  };
  t["tet-in-two-volumes"] = [] {
    Case c = boxes();
    auto tet = c.mesh.tets[0];
    tet.volume = (tet.volume + 1) % 3;
    c.mesh.tets.push_back(tet);
    return judge(c, {"manifold"});
  };
  t["triangle-orientation-mismatch"] = [] {
    Case c = box();
    std::swap(c.mesh.triangles[0].v[1], c.mesh.triangles[0].v[2]);
    return judge(c, {"manifold"});
  };
  return t;
}

ProvokerTable boundary_provokers() {
  ProvokerTable t;
  t["curve-end-not-corner"] = [] {
    Case c = box();
    const auto path = curve_path(c.mesh, 0);
    for (size_t i = 0; i < c.mesh.edges.size(); ++i)  // the edge at the curve's first end
      if (c.mesh.edges[i].curve == 0 && (c.mesh.edges[i].v[0] == path[0] || c.mesh.edges[i].v[1] == path[0])) {
        c.mesh.edges.erase(c.mesh.edges.begin() + static_cast<long>(i));
        break;
      }
    return judge(c, {"boundary"});
  };
  t["curve-corner-not-end"] = t["curve-end-not-corner"];
  t["non-adjacent-edge"] = [] {
    Case c = box();
    const auto path = curve_path(c.mesh, 0);
    c.mesh.edges.push_back({{path[0], path[2]}, 0});
    return judge(c, {"boundary"});
  };
  t["curve-gap"] = t["curve-end-not-corner"];
  t["boundary-edge-not-on-curve"] = [] {
    Case c = box();
    c.mesh.triangles.erase(c.mesh.triangles.begin() + interior_triangle(c.mesh, 0));
    return judge(c, {"boundary"});
  };
  t["curve-edge-not-on-boundary"] = [] {
    Case c = box();
    c.mesh.triangles.erase(c.mesh.triangles.begin() + triangle_on_a_curve(c.mesh, 0));
    return judge(c, {"boundary"});
  };
  t["boundary-triangle-not-on-patch"] = [] {
    Case c = box();
    c.mesh.tets.erase(c.mesh.tets.begin() + static_cast<long>(c.mesh.tets.size() / 2));
    return judge(c, {"boundary"});
  };
  t["patch-triangle-not-on-boundary"] = [] {
    // The tetrahedra on the first patch triangle are removed.
    Case c = box();
    auto key = c.mesh.triangles[0].v;
    std::sort(key.begin(), key.end());
    auto& tets = c.mesh.tets;
    tets.erase(std::remove_if(tets.begin(), tets.end(),
                              [&](const StratifiedMesh::Tetra& x) {
                                int shared = 0;
                                for (int w : x.v) shared += std::binary_search(key.begin(), key.end(), w);
                                return shared == 3;
                              }),
               tets.end());
    return judge(c, {"boundary"});
  };
  t["boundary-side-mismatch"] = [] {
    // Every triangle of patch 0 flipped: consistent within the patch, against its side.
    Case c = box();
    for (int i : triangles_of(c.mesh, 0)) std::swap(c.mesh.triangles[i].v[1], c.mesh.triangles[i].v[2]);
    return judge(c, {"boundary"});
  };
  return t;
}

// A patch of two disjoint annuli meshed as a punctured torus and a triangle:
// the same Betti numbers and Euler characteristic, other components.
Case annuli_meshed_as_torus_and_disk() {
  Case c;
  Patch p;
  p.volumes = {-1, -1};
  const auto annulus = annulus_surface();
  int n = 0;
  for (const auto& tri : annulus) n = std::max({n, tri[0] + 1, tri[1] + 1, tri[2] + 1});
  for (int copy = 0; copy < 2; ++copy)
    for (auto tri : annulus) {
      for (int& v : tri) v += copy * n;
      p.triangles.push_back(tri);
    }
  c.psc.patches.push_back(p);
  auto torus = torus_surface();
  torus.pop_back();
  int m = 0;
  for (const auto& tri : torus) m = std::max({m, tri[0] + 1, tri[1] + 1, tri[2] + 1});
  for (const auto& tri : torus) c.mesh.triangles.push_back({tri, 0});
  c.mesh.triangles.push_back({{m, m + 1, m + 2}, 0});
  const int points = std::max(2 * n, m + 3);
  for (int i = 0; i < points; ++i) {
    c.psc.vertices.push_back({static_cast<double>(i), 0.5 * i * i, 0.1 * i * i * i});
    c.mesh.points.push_back(c.psc.vertices.back());
  }
  c.mesh.point_dimension.assign(points, 2);
  c.mesh.weights.assign(points, 0);
  return c;
}

ProvokerTable topology_provokers() {
  ProvokerTable t;
  const Provoker hole = [] {
    Case c = box();
    c.mesh.triangles.erase(c.mesh.triangles.begin() + interior_triangle(c.mesh, 0));
    return judge(c, {"topology"});
  };
  t["betti-mismatch"] = hole;
  t["euler-mismatch"] = hole;
  t["boundary-loops-mismatch"] = hole;
  t["orientability-mismatch"] = [] {
    // The file claims patch 0 is not orientable; its mesh (a disk) is.
    Case c = box();
    c.psc.expected->patches[0].orientable = false;
    return judge(c, {"topology"});
  };
  t["component-mismatch"] = [] { return judge(annuli_meshed_as_torus_and_disk(), {"topology"}); };
  t["incidence-mismatch"] = [] {
    Case c = box();
    for (int i : edges_of(c.mesh, 0)) c.mesh.edges[i].curve = 1;
    return judge(c, {"topology"});
  };
  return t;
}

ProvokerTable quality_provokers() {
  ProvokerTable t;
  const auto with = [](void (*set)(QualityThresholds&)) {
    return [set] {
      VerifyOptions o;
      o.checks = {"quality"};
      set(o.quality);
      return verify_mesh(box().psc, box().mesh, o);
    };
  };
  t["radius-edge-above-threshold"] = with([](QualityThresholds& q) { q.max_radius_edge = 1.0; });
  t["dihedral-below-threshold"] = with([](QualityThresholds& q) { q.min_dihedral_deg = 80; });
  t["triangle-angle-below-threshold"] = with([](QualityThresholds& q) { q.min_triangle_angle_deg = 59; });
  t["hausdorff-above-threshold"] = [] {
    Case c = box();
    const int v = vertex_of_dimension(c.mesh, 2);
    for (double& x : c.mesh.points[v]) x = 0.9 * x + 0.05;
    VerifyOptions o;
    o.checks = {"quality"};
    o.quality.max_hausdorff_rel = 1e-4;
    return verify_mesh(c.psc, c.mesh, o);
  };
  return t;
}

}  // namespace

ProvokerTable mesh_provokers() {
  ProvokerTable all;
  for (const auto& part : {vertices_provokers(), manifold_provokers(), boundary_provokers(), topology_provokers(),
                           quality_provokers()})
    all.insert(part.begin(), part.end());
  return all;
}

VerifyReport judge(const Case& c, std::vector<std::string> checks) {
  VerifyOptions o;
  o.checks = std::move(checks);
  o.max_findings = 100000;
  return verify_mesh(c.psc, c.mesh, o);
}

const ProvokerTable& provokers() {
  static const ProvokerTable all = [] {
    ProvokerTable t = mesh_provokers();
    const auto tbp = tbp_provokers();
    t.insert(tbp.begin(), tbp.end());
    return t;
  }();
  return all;
}

}  // namespace delpsc::testing
