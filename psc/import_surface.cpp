// Feature detection on a triangle mesh, turning it into a PSC. Plain C++:
// every decision is a deterministic function of indices and coordinates.
#include "psc/import_surface.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>

#include "psc/edge_key.h"
#include "psc/errors.h"
#include "psc/psc_json.h"
#include "psc/surface_reader.h"
#include "psc/validate.h"

namespace delpsc {
namespace {

using Tri = std::array<int, 3>;

struct Vec {
  double x, y, z;
};
Vec sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(const Vec& u, const Vec& v) { return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x}; }
double dot(const Vec& u, const Vec& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
double norm(const Vec& u) { return std::sqrt(dot(u, u)); }

// Angle in degrees between two vectors; 0 when either is zero.
double angle_deg(const Vec& u, const Vec& v) {
  const double nu = norm(u), nv = norm(v);
  if (nu == 0 || nv == 0) return 0;
  const double c = std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

Vec normal(const std::vector<Point3>& pts, const Tri& t) {
  return cross(sub(pts[t[1]], pts[t[0]]), sub(pts[t[2]], pts[t[0]]));
}

// One use of an undirected edge by a triangle, with the direction it runs.
struct EdgeUse {
  int triangle;
  bool forward;  // the triangle runs lower index -> higher index
};

using EdgeMap = std::map<std::uint64_t, std::vector<EdgeUse>>;

EdgeMap build_edge_map(const std::vector<Tri>& tris) {
  EdgeMap edges;
  for (int t = 0; t < static_cast<int>(tris.size()); ++t)
    for (int i = 0; i < 3; ++i) {
      const int a = tris[t][i], b = tris[t][(i + 1) % 3];
      edges[edge_key(a, b)].push_back({t, a < b});
    }
  return edges;
}

// Welds exactly coincident points (STL soups repeat them per face) and drops
// triangles that are degenerate or repeat another's vertex set.
void weld_and_clean(std::vector<Point3>& pts, std::vector<Tri>& tris, ImportReport& rep) {
  std::map<Point3, int> first;
  std::vector<int> remap(pts.size());
  std::vector<Point3> kept;
  for (size_t i = 0; i < pts.size(); ++i) {
    auto [it, fresh] = first.emplace(pts[i], static_cast<int>(kept.size()));
    if (fresh) kept.push_back(pts[i]);
    remap[i] = it->second;
  }
  rep.merged_vertices = static_cast<int>(pts.size() - kept.size());
  std::set<Tri> seen;
  std::vector<Tri> clean;
  for (Tri t : tris) {
    for (int& v : t) v = remap[v];
    Tri sorted = t;
    std::sort(sorted.begin(), sorted.end());
    const bool degenerate = t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || norm(normal(kept, t)) == 0;
    if (degenerate || !seen.insert(sorted).second) {
      ++rep.dropped_triangles;
      continue;
    }
    clean.push_back(t);
  }
  // Drop points no triangle uses, keeping their order.
  std::vector<int> used(kept.size(), -1);
  std::vector<Point3> compact;
  for (Tri& t : clean)
    for (int& v : t) {
      if (used[v] < 0) {
        used[v] = static_cast<int>(compact.size());
        compact.push_back(kept[v]);
      }
      v = used[v];
    }
  pts = std::move(compact);
  tris = std::move(clean);
}

// Flips triangles so that neighbours across two-triangle edges agree, one
// connected component at a time (breadth-first from its lowest triangle).
void orient_consistently(std::vector<Tri>& tris, const EdgeMap& edges, std::vector<int>& component) {
  const int n = static_cast<int>(tris.size());
  std::vector<std::vector<std::pair<int, std::uint64_t>>> adjacent(n);
  for (const auto& [key, uses] : edges)
    for (size_t i = 0; i < uses.size(); ++i)
      for (size_t j = 0; j < uses.size(); ++j)
        if (i != j) adjacent[uses[i].triangle].push_back({uses[j].triangle, key});
  component.assign(n, -1);
  int next = 0;
  for (int seed = 0; seed < n; ++seed) {
    if (component[seed] >= 0) continue;
    std::deque<int> queue{seed};
    component[seed] = next;
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop_front();
      for (const auto& [u, key] : adjacent[t]) {
        if (component[u] >= 0) continue;
        component[u] = next;
        // Only two-triangle edges carry an orientation constraint.
        if (edges.at(key).size() == 2) {
          auto runs_forward = [&, key = key](int tri) {
            for (int i = 0; i < 3; ++i)
              if (edge_key(tris[tri][i], tris[tri][(i + 1) % 3]) == key) return tris[tri][i] < tris[tri][(i + 1) % 3];
            return false;
          };
          if (runs_forward(t) == runs_forward(u)) {
            std::swap(tris[u][1], tris[u][2]);
          }
        }
        queue.push_back(u);
      }
    }
    ++next;
  }
}

double signed_volume(const std::vector<Point3>& pts, const std::vector<Tri>& tris, const std::vector<int>& members) {
  double v = 0;
  for (int t : members) {
    const Point3 &a = pts[tris[t][0]], &b = pts[tris[t][1]], &c = pts[tris[t][2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6.0;
}

}  // namespace

Psc psc_from_triangles(const std::vector<Point3>& points_in, const std::vector<std::array<int, 3>>& triangles_in,
                       const ImportOptions& options, ImportReport* report_out) {
  ImportReport rep;
  rep.input_vertices = static_cast<int>(points_in.size());
  rep.input_triangles = static_cast<int>(triangles_in.size());
  for (size_t i = 0; i < points_in.size(); ++i)
    for (double c : points_in[i])
      if (!std::isfinite(c))
        throw InputError("vertex-finite", "vertex:" + std::to_string(i),
                         "vertex:" + std::to_string(i) + ": has a non-finite coordinate [vertex-finite]");
  for (size_t t = 0; t < triangles_in.size(); ++t)
    for (int v : triangles_in[t])
      if (v < 0 || v >= static_cast<int>(points_in.size()))
        throw InputError("index-range", "triangle:" + std::to_string(t),
                         "triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) + ", but there are " +
                             std::to_string(points_in.size()) + " vertices [index-range]");

  std::vector<Point3> pts = points_in;
  std::vector<Tri> tris = triangles_in;
  weld_and_clean(pts, tris, rep);
  if (tris.empty()) throw InputError("surface-readable", "file", "no non-degenerate triangle in the surface");

  EdgeMap edges = build_edge_map(tris);
  std::vector<int> component;
  orient_consistently(tris, edges, component);
  edges = build_edge_map(tris);  // directions changed

  // Feature edges: boundary, non-manifold, sharp.
  std::set<std::uint64_t> features;
  for (const auto& [key, uses] : edges) {
    if (uses.size() == 1) {
      ++rep.boundary_edges;
      features.insert(key);
    } else if (uses.size() > 2) {
      ++rep.nonmanifold_edges;
      features.insert(key);
    } else {
      Vec n0 = normal(pts, tris[uses[0].triangle]), n1 = normal(pts, tris[uses[1].triangle]);
      if (uses[0].forward == uses[1].forward) n1 = {-n1.x, -n1.y, -n1.z};  // non-orientable seam
      if (angle_deg(n0, n1) > options.angle_deg) {
        ++rep.sharp_edges;
        features.insert(key);
      }
    }
  }

  // The feature graph; corners where it branches, ends, or turns sharply.
  std::map<int, std::vector<int>> feature_nbrs;
  for (std::uint64_t key : features) {
    feature_nbrs[edge_key_first(key)].push_back(edge_key_second(key));
    feature_nbrs[edge_key_second(key)].push_back(edge_key_first(key));
  }
  std::set<int> corner_set;
  for (const auto& [v, nb] : feature_nbrs) {
    if (nb.size() != 2) {
      corner_set.insert(v);
      continue;
    }
    const Vec in = sub(pts[v], pts[nb[0]]), out = sub(pts[nb[1]], pts[v]);
    if (angle_deg(in, out) > options.turn_deg) corner_set.insert(v);
  }

  Psc psc;
  std::set<std::uint64_t> walked;
  auto walk = [&](int start, int next) {
    Curve c;
    c.vertices = {start};
    int prev = start, cur = next;
    walked.insert(edge_key(start, next));
    while (true) {
      c.vertices.push_back(cur);
      if (corner_set.count(cur) || cur == start) break;
      const auto& nb = feature_nbrs[cur];
      const int nxt = nb[0] == prev ? nb[1] : nb[0];
      if (walked.count(edge_key(cur, nxt))) break;
      walked.insert(edge_key(cur, nxt));
      prev = cur;
      cur = nxt;
    }
    return c;
  };
  for (int corner : corner_set) {
    std::vector<int> nb = feature_nbrs[corner];
    std::sort(nb.begin(), nb.end());
    for (int n : nb)
      if (!walked.count(edge_key(corner, n))) psc.curves.push_back(walk(corner, n));
  }
  // What is left are cycles without corners: closed curves.
  for (std::uint64_t key : features) {
    if (walked.count(key)) continue;
    Curve c = walk(edge_key_first(key), edge_key_second(key));
    c.vertices.pop_back();  // the walk ends back at its start
    c.closed = true;
    psc.curves.push_back(std::move(c));
  }

  // Patches: regions of triangles joined across non-feature edges.
  const int nt = static_cast<int>(tris.size());
  std::vector<int> patch_of(nt, -1);
  int np = 0;
  for (int seed = 0; seed < nt; ++seed) {
    if (patch_of[seed] >= 0) continue;
    std::deque<int> queue{seed};
    patch_of[seed] = np;
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const std::uint64_t key = edge_key(tris[t][i], tris[t][(i + 1) % 3]);
        if (features.count(key)) continue;
        for (const EdgeUse& u : edges[key])
          if (patch_of[u.triangle] < 0) {
            patch_of[u.triangle] = np;
            queue.push_back(u.triangle);
          }
      }
    }
    ++np;
  }
  psc.patches.resize(np);
  for (int t = 0; t < nt; ++t) psc.patches[patch_of[t]].triangles.push_back(tris[t]);

  // Two patches meeting at a vertex off every curve: make it a corner, as a
  // PSC lets patches meet only along curves and at corners.
  std::set<int> on_curve;
  for (const Curve& c : psc.curves) on_curve.insert(c.vertices.begin(), c.vertices.end());
  std::map<int, std::set<int>> patches_at_vertex;
  for (int t = 0; t < nt; ++t)
    for (int v : tris[t]) patches_at_vertex[v].insert(patch_of[t]);
  for (const auto& [v, ps] : patches_at_vertex)
    if (ps.size() > 1 && !on_curve.count(v)) corner_set.insert(v);
  psc.corners.assign(corner_set.begin(), corner_set.end());

  // Volumes: each closed, orientable, manifold component bounds one, with
  // its triangles turned to face outward (front = outside).
  const int ncomp = nt ? *std::max_element(component.begin(), component.end()) + 1 : 0;
  std::vector<std::vector<int>> members(ncomp);
  for (int t = 0; t < nt; ++t) members[component[t]].push_back(t);
  std::vector<bool> closed(ncomp, true);
  for (const auto& [key, uses] : edges)
    if (uses.size() != 2 || uses[0].forward == uses[1].forward) closed[component[uses[0].triangle]] = false;
  std::vector<int> volume_of_component(ncomp, -1);
  for (int c = 0; c < ncomp; ++c) {
    if (!closed[c]) continue;
    if (signed_volume(pts, tris, members[c]) < 0)
      for (int t : members[c]) std::swap(tris[t][1], tris[t][2]);
    volume_of_component[c] = static_cast<int>(psc.volumes.size());
    psc.volumes.push_back({ncomp == 1 ? "solid" : "solid-" + std::to_string(c)});
  }
  // Rebuild the patches' triangles with the final orientation.
  for (Patch& p : psc.patches) p.triangles.clear();
  for (int t = 0; t < nt; ++t) {
    Patch& p = psc.patches[patch_of[t]];
    p.triangles.push_back(tris[t]);
    p.volumes = {-1, volume_of_component[component[t]]};
  }

  psc.vertices = std::move(pts);
  rep.corners = static_cast<int>(psc.corners.size());
  rep.curves = static_cast<int>(psc.curves.size());
  rep.patches = static_cast<int>(psc.patches.size());
  rep.volumes = static_cast<int>(psc.volumes.size());
  rep.closed = !psc.volumes.empty();
  if (report_out) *report_out = rep;
  return psc;
}

bool is_surface_file(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == "off" || ext == "obj" || ext == "stl" || ext == "ply";
}

Psc import_surface(const std::string& path, const ImportOptions& options, ImportReport* report) {
  if (!(options.angle_deg >= 0 && options.angle_deg <= 180))
    throw InputError("import-angle", "--angle", "the feature angle must lie in [0, 180] degrees, got " +
                                                  std::to_string(options.angle_deg));
  TriangleSoup soup = read_triangle_soup(path);
  Psc psc = psc_from_triangles(soup.points, soup.triangles, options, report);
  std::string base = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  psc.name = base.substr(0, base.find_last_of('.'));
  return psc;
}

Psc load_psc(const std::string& path, const ImportOptions& options, ImportReport* report) {
  Psc psc = is_surface_file(path) ? import_surface(path, options, report) : read_psc_json(path);
  require_valid(psc);
  return psc;
}

}  // namespace delpsc
