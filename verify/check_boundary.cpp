// Check `boundary`: bd Skl_i S|sigma = Skl_{i-1} S|bd sigma for every element
// (T2), boundaries taken mod 2; for curves also T1: the mesh joins exactly the
// vertices that are adjacent along the curve (ordered by arc length).
#include <algorithm>

#include "verify/context.h"
#include "verify/mesh_predicates.h"
#include "verify/simplices.h"

namespace delpsc {
namespace {

template <size_t N>
std::vector<std::array<int, N>> unique_keys(std::vector<std::array<int, N>> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// Faces (of size N) used an odd number of times by the cells: the mod-2 boundary.
template <size_t N>
std::vector<std::array<int, N>> odd_faces(const std::vector<std::array<int, N>>& faces) {
  std::vector<std::array<int, N>> sorted = faces, out;
  std::sort(sorted.begin(), sorted.end());
  for (size_t a = 0; a < sorted.size();) {
    size_t b = a;
    while (b < sorted.size() && sorted[b] == sorted[a]) ++b;
    if ((b - a) % 2 == 1) out.push_back(sorted[a]);
    a = b;
  }
  return out;
}

template <size_t N>
std::vector<std::array<int, N>> minus(const std::vector<std::array<int, N>>& a, const std::vector<std::array<int, N>>& b) {
  std::vector<std::array<int, N>> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

void check_curve(const VerifyContext& ctx, int c, CheckResult& r, int& bad) {
  const auto& m = ctx.mesh;
  const std::string name = curve_name(c);
  const int before = r.total_findings;
  std::vector<std::array<int, 2>> edges;
  for (int e : ctx.curve_edges[c])
    if (m.edges[e].v[0] != m.edges[e].v[1]) edges.push_back(edge_key(m.edges[e].v[0], m.edges[e].v[1]));
  edges = unique_keys(edges);

  // T2 for curves: the odd-degree vertices are the end corners.
  std::vector<std::array<int, 1>> ends;
  for (const auto& e : edges) ends.push_back({e[0]}), ends.push_back({e[1]});
  const auto boundary = odd_faces(ends);
  const auto cc = ctx.inc.curve_corners[c];
  std::vector<std::array<int, 1>> expected_ends;
  const bool loop = !ctx.psc.curves[c].closed && cc[0] == cc[1];
  if (!ctx.psc.curves[c].closed && !loop)
    for (int k : cc)
      if (k >= 0 && ctx.corner_vertex[k] >= 0) expected_ends.push_back({ctx.corner_vertex[k]});
  expected_ends = unique_keys(expected_ends);
  for (const auto& v : minus(boundary, expected_ends))
    add_finding(r, ctx, "curve-end-not-corner", name, {v[0]},
                "the mesh of " + name + " ends at vertex " + std::to_string(v[0]) + ", which is not a corner at an end of the curve");
  for (const auto& v : minus(expected_ends, boundary))
    add_finding(r, ctx, "curve-corner-not-end", name, {v[0]},
                "corner vertex " + std::to_string(v[0]) + " at an end of " + name + " is not an end of its mesh");

  // T1: exactly the consecutive vertices along the curve are joined.
  std::vector<int> verts;
  for (const auto& e : edges) verts.insert(verts.end(), e.begin(), e.end());
  for (int k : cc)
    if (k >= 0 && ctx.corner_vertex[k] >= 0) verts.push_back(ctx.corner_vertex[k]);
  // And every vertex of the incident patches' meshes that lies on the curve:
  // a vertex the curve mesh skips still breaks adjacency.
  std::vector<int> candidates;
  for (int p : ctx.inc.curve_patches[c])
    for (int t : ctx.patch_triangles[p]) candidates.insert(candidates.end(), m.triangles[t].v.begin(), m.triangles[t].v.end());
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (int v : candidates)
    if (ctx.geometry.curve_distance(c, m.points[v]) <= ctx.tol) verts.push_back(v);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  std::vector<std::pair<double, int>> order;
  for (int v : verts) {
    double t = ctx.geometry.curve_parameter(c, m.points[v]);
    if (!ctx.psc.curves[c].closed && cc[0] >= 0 && v == ctx.corner_vertex[cc[0]]) t = 0;  // the start corner
    order.push_back({t, v});
  }
  std::sort(order.begin(), order.end());
  std::vector<std::array<int, 2>> adjacent;
  for (size_t i = 0; i + 1 < order.size(); ++i) adjacent.push_back(edge_key(order[i].second, order[i + 1].second));
  if ((ctx.psc.curves[c].closed || loop) && order.size() > 2) adjacent.push_back(edge_key(order.back().second, order.front().second));
  adjacent = unique_keys(adjacent);
  for (const auto& e : minus(edges, adjacent))
    add_finding(r, ctx, "non-adjacent-edge", name, {e[0], e[1]},
                "edge " + simplex_text(e) + " of " + name + " joins vertices that are not adjacent along the curve");
  for (const auto& e : minus(adjacent, edges))
    add_finding(r, ctx, "curve-gap", name, {e[0], e[1]},
                "vertices " + std::to_string(e[0]) + " and " + std::to_string(e[1]) + " are adjacent along " + name +
                    " but not joined by an edge");
  if (r.total_findings > before) ++bad;
}

void check_patch(const VerifyContext& ctx, int p, CheckResult& r, int& bad) {
  const auto& m = ctx.mesh;
  const std::string name = patch_name(p);
  const int before = r.total_findings;
  std::vector<std::array<int, 3>> tris;
  for (int t : ctx.patch_triangles[p]) tris.push_back(sorted_key(m.triangles[t].v));
  tris = unique_keys(tris);
  std::vector<std::array<int, 2>> faces;
  for (const auto& t : tris)
    for (int j = 0; j < 3; ++j)
      if (t[j] != t[(j + 1) % 3]) faces.push_back(edge_key(t[j], t[(j + 1) % 3]));
  const auto boundary = odd_faces(faces);
  std::vector<std::array<int, 2>> expected;
  for (int c : ctx.inc.patch_curves[p])
    for (int e : ctx.curve_edges[c]) expected.push_back(edge_key(m.edges[e].v[0], m.edges[e].v[1]));
  expected = unique_keys(expected);
  for (const auto& e : minus(boundary, expected))
    add_finding(r, ctx, "boundary-edge-not-on-curve", name, {e[0], e[1]},
                "edge " + simplex_text(e) + " bounds the mesh of " + name + " but is no edge of a curve bounding it");
  for (const auto& e : minus(expected, boundary))
    add_finding(r, ctx, "curve-edge-not-on-boundary", name, {e[0], e[1]},
                "curve edge " + simplex_text(e) + " on the boundary of " + name + " does not bound its mesh");
  if (r.total_findings > before) ++bad;
}

// Whether y is x in the same cyclic order (the same oriented triangle).
bool same_cycle(const std::array<int, 3>& x, const std::array<int, 3>& y) {
  for (int k = 0; k < 3; ++k)
    if (y[0] == x[k] && y[1] == x[(k + 1) % 3] && y[2] == x[(k + 2) % 3]) return true;
  return false;
}

// Each boundary face of the volume's mesh, oriented outward (its right-hand
// normal away from the tetrahedron's fourth vertex, by the exact sign):
// a patch naming the volume as its back side (volumes[1]) has its normal
// pointing out of the volume, so its triangles must be oriented outward; as
// its front side (volumes[0]), inward.
void check_volume_sides(const VerifyContext& ctx, int vol, CheckResult& r) {
  const auto& m = ctx.mesh;
  std::vector<std::pair<std::array<int, 3>, int>> faces;  // (sorted face, 4 * tet + opposite vertex)
  for (int t : ctx.volume_tets[vol])
    for (int j = 0; j < 4; ++j) {
      const auto& v = m.tets[t].v;
      faces.push_back({sorted_key(std::array<int, 3>{v[(j + 1) % 4], v[(j + 2) % 4], v[(j + 3) % 4]}), 4 * t + j});
    }
  const auto g = group_keys(faces);
  const std::string name = volume_name(vol);
  for (int p : ctx.inc.volume_patches[vol]) {
    const auto& sides = ctx.psc.patches[p].volumes;
    if (sides[0] == sides[1]) continue;
    for (int t : ctx.patch_triangles[p]) {
      const auto& tri = m.triangles[t].v;
      const auto key = sorted_key(tri);
      const auto it = std::lower_bound(g.keys.begin(), g.keys.end(), key);
      if (it == g.keys.end() || *it != key || g.owners[it - g.keys.begin()].size() != 1) continue;
      const int owner = g.owners[it - g.keys.begin()][0];
      const int w = m.tets[owner / 4].v[owner % 4];
      const int s = orientation_sign(m.points[key[0]], m.points[key[1]], m.points[key[2]], m.points[w]);
      if (s == 0) continue;  // a flat tetrahedron: degenerate-tet in manifold
      // (key[0], key[1], key[2]) is outward when the fourth vertex is on its negative side.
      const std::array<int, 3> outward = s < 0 ? key : std::array<int, 3>{key[0], key[2], key[1]};
      const bool want_outward = sides[1] == vol;
      if (same_cycle(outward, tri) != want_outward)
        add_finding(r, ctx, "boundary-side-mismatch", name, {tri.begin(), tri.end()},
                    "triangle " + simplex_text(tri) + " of " + patch_name(p) + " faces " +
                        (want_outward ? "into " : "out of ") + name + ", but " + patch_name(p) + " names " + name +
                        (want_outward ? " as its back side" : " as its front side"));
    }
  }
}

void check_volume(const VerifyContext& ctx, int vol, CheckResult& r, int& bad) {
  const auto& m = ctx.mesh;
  const std::string name = volume_name(vol);
  const int before = r.total_findings;
  std::vector<std::array<int, 4>> tets;
  for (int t : ctx.volume_tets[vol]) tets.push_back(sorted_key(m.tets[t].v));
  tets = unique_keys(tets);
  std::vector<std::array<int, 3>> faces;
  for (const auto& k : tets)
    for (int j = 0; j < 4; ++j) faces.push_back(sorted_key(std::array<int, 3>{k[(j + 1) % 4], k[(j + 2) % 4], k[(j + 3) % 4]}));
  const auto boundary = odd_faces(faces);
  std::vector<std::array<int, 3>> expected;
  for (int p : ctx.inc.volume_patches[vol]) {
    const auto& sides = ctx.psc.patches[p].volumes;
    if (sides[0] == sides[1]) continue;  // a wall inside the volume bounds nothing
    for (int t : ctx.patch_triangles[p]) expected.push_back(sorted_key(m.triangles[t].v));
  }
  expected = unique_keys(expected);
  for (const auto& f : minus(boundary, expected))
    add_finding(r, ctx, "boundary-triangle-not-on-patch", name, {f.begin(), f.end()},
                "triangle " + simplex_text(f) + " bounds the mesh of " + name + " but is no triangle of a patch bounding it");
  for (const auto& f : minus(expected, boundary))
    add_finding(r, ctx, "patch-triangle-not-on-boundary", name, {f.begin(), f.end()},
                "patch triangle " + simplex_text(f) + " on the boundary of " + name + " does not bound its mesh");
  if (!ctx.labels_foreign) check_volume_sides(ctx, vol, r);
  if (r.total_findings > before) ++bad;
}

}  // namespace

CheckResult check_boundary(const VerifyContext& ctx) {
  CheckResult r;
  int bad_curves = 0, bad_patches = 0, bad_volumes = 0;
  for (size_t c = 0; c < ctx.psc.curves.size(); ++c) check_curve(ctx, static_cast<int>(c), r, bad_curves);
  for (size_t p = 0; p < ctx.psc.patches.size(); ++p) check_patch(ctx, static_cast<int>(p), r, bad_patches);
  for (size_t v = 0; v < ctx.psc.volumes.size(); ++v) check_volume(ctx, static_cast<int>(v), r, bad_volumes);
  if (ctx.labels_foreign)
    r.notes.push_back("volume boundary sides not judged: a foreign mesher's triangles carry its own orientation");
  r.figures = {{"curves_failing", static_cast<double>(bad_curves)},
               {"patches_failing", static_cast<double>(bad_patches)},
               {"volumes_failing", static_cast<double>(bad_volumes)}};
  return r;
}

}  // namespace delpsc
