// Check `manifold`: each curve mesh is a path or a cycle, each patch mesh a
// 2-manifold with boundary, each volume mesh a 3-manifold with boundary,
// consistently oriented. Purely combinatorial, except the tetrahedra's
// orientations (exact signs, mesh_predicates.h).
#include <algorithm>
#include <cmath>

#include "verify/context.h"
#include "verify/mesh_predicates.h"
#include "verify/patch_orientation.h"
#include "verify/simplices.h"
#include "verify/surface_topology.h"

namespace delpsc {
namespace {

// Parity of the permutation taking `order` to `target` (same four values).
int parity(std::array<int, 4> order, const std::array<int, 4>& target) {
  int swaps = 0;
  for (int i = 0; i < 4; ++i) {
    int j = i;
    while (order[j] != target[i]) ++j;
    if (j != i) {
      std::swap(order[i], order[j]);
      ++swaps;
    }
  }
  return swaps % 2;
}

void check_curve(const VerifyContext& ctx, int c, CheckResult& r, int& bad) {
  const auto& m = ctx.mesh;
  const std::string name = curve_name(c);
  const auto& cells = ctx.curve_edges[c];
  if (cells.empty()) {
    add_finding(r, ctx, "empty-element", name, {}, name + " has no edges in the mesh");
    ++bad;
    return;
  }
  std::vector<std::pair<std::array<int, 2>, int>> uses;
  std::vector<std::pair<std::array<int, 1>, int>> vuses;
  for (int e : cells) {
    const auto& ed = m.edges[e];
    if (ed.v[0] == ed.v[1]) {
      add_finding(r, ctx, "degenerate-edge", name, {ed.v[0], ed.v[1]}, "edge " + std::to_string(e) + " of " + name + " repeats a vertex");
      continue;
    }
    uses.push_back({edge_key(ed.v[0], ed.v[1]), e});
  }
  const auto g = group_keys(uses);
  const int before = r.total_findings;
  std::vector<int> verts;
  for (size_t i = 0; i < g.keys.size(); ++i) {
    if (g.owners[i].size() > 1)
      add_finding(r, ctx, "duplicate-edge", name, {g.keys[i][0], g.keys[i][1]},
                  "edge " + simplex_text(g.keys[i]) + " appears " + std::to_string(g.owners[i].size()) + " times in " + name);
    vuses.push_back({{g.keys[i][0]}, static_cast<int>(i)});
    vuses.push_back({{g.keys[i][1]}, static_cast<int>(i)});
  }
  const auto vg = group_keys(vuses);
  for (size_t i = 0; i < vg.keys.size(); ++i)
    if (vg.owners[i].size() > 2)
      add_finding(r, ctx, "curve-vertex-degree", name, {vg.keys[i][0]},
                  "vertex " + std::to_string(vg.keys[i][0]) + " has " + std::to_string(vg.owners[i].size()) + " edges in " + name);
  UnionFind uf(static_cast<int>(g.keys.size()));
  for (const auto& owners : vg.owners)
    for (size_t i = 1; i < owners.size(); ++i) uf.unite(owners[0], owners[i]);
  const int comps = uf.components(static_cast<int>(g.keys.size()));
  if (comps > 1)
    add_finding(r, ctx, "curve-disconnected", name, {}, "the mesh of " + name + " has " + std::to_string(comps) + " components");
  if (r.total_findings > before) ++bad;
}

void check_patch(const VerifyContext& ctx, int p, CheckResult& r, int& bad) {
  const auto& m = ctx.mesh;
  const std::string name = patch_name(p);
  const auto& cells = ctx.patch_triangles[p];
  if (cells.empty()) {
    add_finding(r, ctx, "empty-element", name, {}, name + " has no triangles in the mesh");
    ++bad;
    return;
  }
  const int before = r.total_findings;
  std::vector<std::pair<std::array<int, 3>, int>> tuses;
  for (int t : cells) {
    const auto& v = m.triangles[t].v;
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      add_finding(r, ctx, "degenerate-triangle", name, {v.begin(), v.end()}, "triangle " + std::to_string(t) + " of " + name + " repeats a vertex");
      continue;
    }
    tuses.push_back({sorted_key(v), t});
  }
  const auto tg = group_keys(tuses);
  std::vector<std::pair<std::array<int, 2>, int>> euses;
  std::vector<std::pair<std::array<int, 1>, int>> vuses;  // vertex -> unique triangle index
  for (size_t i = 0; i < tg.keys.size(); ++i) {
    const auto& k = tg.keys[i];
    if (tg.owners[i].size() > 1)
      add_finding(r, ctx, "duplicate-triangle", name, {k.begin(), k.end()},
                  "triangle " + simplex_text(k) + " appears " + std::to_string(tg.owners[i].size()) + " times in " + name);
    for (int j = 0; j < 3; ++j) {
      euses.push_back({edge_key(k[j], k[(j + 1) % 3]), static_cast<int>(i)});
      vuses.push_back({{k[j]}, static_cast<int>(i)});
    }
  }
  const auto eg = group_keys(euses);
  for (size_t i = 0; i < eg.keys.size(); ++i)
    if (eg.owners[i].size() > 2)
      add_finding(r, ctx, "edge-in-three-triangles", name, {eg.keys[i][0], eg.keys[i][1]},
                  "edge " + simplex_text(eg.keys[i]) + " is in " + std::to_string(eg.owners[i].size()) + " triangles of " + name);
  // Vertex links: the edges opposite the vertex must form one path or one cycle.
  const auto vg = group_keys(vuses);
  for (size_t i = 0; i < vg.keys.size(); ++i) {
    const int v = vg.keys[i][0];
    std::vector<std::array<int, 2>> link;
    for (int ti : vg.owners[i]) {
      std::array<int, 2> e{};
      int k = 0;
      for (int w : tg.keys[ti])
        if (w != v) e[k++] = w;
      link.push_back(e);
    }
    std::vector<int> lv;
    for (const auto& e : link) lv.insert(lv.end(), e.begin(), e.end());
    std::sort(lv.begin(), lv.end());
    int max_degree = 0;
    for (size_t a = 0; a < lv.size();) {
      size_t b = a;
      while (b < lv.size() && lv[b] == lv[a]) ++b;
      max_degree = std::max(max_degree, static_cast<int>(b - a));
      a = b;
    }
    lv.erase(std::unique(lv.begin(), lv.end()), lv.end());
    UnionFind uf(static_cast<int>(lv.size()));
    auto idx = [&](int w) { return static_cast<int>(std::lower_bound(lv.begin(), lv.end(), w) - lv.begin()); };
    for (const auto& e : link) uf.unite(idx(e[0]), idx(e[1]));
    const int comps = uf.components(static_cast<int>(lv.size()));
    if (comps != 1 || max_degree > 2)
      add_finding(r, ctx, "vertex-link-not-disk", name, {v},
                  "the link of vertex " + std::to_string(v) + " in " + name + " has " + std::to_string(comps) +
                      " component(s) and a vertex of degree " + std::to_string(max_degree) + ": not one path or one cycle");
  }
  if (!ctx.labels_foreign) check_patch_orientation(ctx, p, r);
  if (r.total_findings > before) ++bad;
}

void check_volume(const VerifyContext& ctx, int vol, CheckResult& r, int& bad) {
  const auto& m = ctx.mesh;
  const std::string name = volume_name(vol);
  const auto& cells = ctx.volume_tets[vol];
  if (cells.empty()) {
    add_finding(r, ctx, "empty-element", name, {}, name + " has no tetrahedra in the mesh");
    ++bad;
    return;
  }
  const int before = r.total_findings;
  std::vector<std::pair<std::array<int, 4>, int>> tuses;
  std::vector<std::pair<int, int>> signs;  // (tet, exact orientation sign)
  int positive = 0, negative = 0;
  for (int t : cells) {
    const auto& v = m.tets[t].v;
    const auto k = sorted_key(v);
    if (std::adjacent_find(k.begin(), k.end()) != k.end()) {
      add_finding(r, ctx, "degenerate-tet", name, {v.begin(), v.end()}, "tetrahedron " + std::to_string(t) + " of " + name + " repeats a vertex");
      continue;
    }
    tuses.push_back({k, t});
    const int o = orientation_sign(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]);
    if (o == 0)
      add_finding(r, ctx, "degenerate-tet", name, {v.begin(), v.end()},
                  "tetrahedron " + std::to_string(t) + " " + simplex_text(v) + " of " + name + " has zero volume (exactly)");
    signs.push_back({t, o});
    positive += o > 0;
    negative += o < 0;
  }
  // Orientation by majority (a foreign file may write every tetrahedron
  // negatively): the minority's tetrahedra are inverted.
  const int majority = positive >= negative ? 1 : -1;
  for (const auto& [t, o] : signs) {
    const auto& v = m.tets[t].v;
    if (o == -majority)
      add_finding(r, ctx, "inverted-tet", name, {v.begin(), v.end()},
                  "tetrahedron " + std::to_string(t) + " " + simplex_text(v) + " of " + name + " is inverted against the others");
  }
  const auto tg = group_keys(tuses);
  std::vector<std::pair<std::array<int, 3>, int>> fuses;  // face -> unique tet index
  std::vector<std::pair<std::array<int, 1>, int>> vuses;
  for (size_t i = 0; i < tg.keys.size(); ++i) {
    const auto& k = tg.keys[i];
    if (tg.owners[i].size() > 1)
      add_finding(r, ctx, "duplicate-tet", name, {k.begin(), k.end()},
                  "tetrahedron " + simplex_text(k) + " appears " + std::to_string(tg.owners[i].size()) + " times in " + name);
    for (int j = 0; j < 4; ++j) {
      fuses.push_back({{k[(j + 1) % 4], k[(j + 2) % 4], k[(j + 3) % 4]}, static_cast<int>(i)});
      std::sort(fuses.back().first.begin(), fuses.back().first.end());
      vuses.push_back({{k[j]}, static_cast<int>(i)});
    }
  }
  const auto fg = group_keys(fuses);
  for (size_t i = 0; i < fg.keys.size(); ++i) {
    const auto& f = fg.keys[i];
    if (fg.owners[i].size() > 2) {
      add_finding(r, ctx, "triangle-in-three-tets", name, {f.begin(), f.end()},
                  "triangle " + simplex_text(f) + " is in " + std::to_string(fg.owners[i].size()) + " tetrahedra of " + name);
    } else if (fg.owners[i].size() == 2) {
      int s[2];
      for (int j = 0; j < 2; ++j) {
        const int t = tg.owners[fg.owners[i][j]][0];
        const auto& v = m.tets[t].v;
        int w = -1;
        for (int x : v)
          if (x != f[0] && x != f[1] && x != f[2]) w = x;
        s[j] = parity(v, {w, f[0], f[1], f[2]});
      }
      // Two consistently oriented tetrahedra induce opposite orientations on their common face.
      if (s[0] == s[1])
        add_finding(r, ctx, "inconsistent-orientation", name, {f.begin(), f.end()},
                    "the two tetrahedra of " + name + " at triangle " + simplex_text(f) + " are oriented inconsistently");
    }
  }
  // Vertex links: a 2-sphere (interior vertex) or a 2-disk (boundary vertex).
  const auto vg = group_keys(vuses);
  for (size_t i = 0; i < vg.keys.size(); ++i) {
    const int v = vg.keys[i][0];
    std::vector<std::array<int, 3>> link;
    for (int ti : vg.owners[i]) {
      std::array<int, 3> f{};
      int k = 0;
      for (int w : tg.keys[ti])
        if (w != v) f[k++] = w;
      link.push_back(f);
    }
    const auto comps = analyze_surface(link);
    const bool ok = comps.size() == 1 && comps[0].manifold &&
                    ((comps[0].boundary_loops == 0 && comps[0].euler == 2) ||
                     (comps[0].boundary_loops == 1 && comps[0].euler == 1));
    if (!ok)
      add_finding(r, ctx, "vertex-link-not-sphere-or-disk", name, {v},
                  "the link of vertex " + std::to_string(v) + " in " + name + " has " + std::to_string(comps.size()) +
                      " component(s)" + (comps.empty() ? "" : ", Euler characteristic " + std::to_string(comps[0].euler)) +
                      ": neither a 2-sphere nor a 2-disk");
  }
  if (r.total_findings > before) ++bad;
}

}  // namespace

CheckResult check_manifold(const VerifyContext& ctx) {
  CheckResult r;
  int bad_curves = 0, bad_patches = 0, bad_volumes = 0;
  for (size_t c = 0; c < ctx.psc.curves.size(); ++c) check_curve(ctx, static_cast<int>(c), r, bad_curves);
  for (size_t p = 0; p < ctx.psc.patches.size(); ++p) check_patch(ctx, static_cast<int>(p), r, bad_patches);
  for (size_t v = 0; v < ctx.psc.volumes.size(); ++v) check_volume(ctx, static_cast<int>(v), r, bad_volumes);

  // A simplex of one stratum belongs to one element (disk condition (i)).
  const auto& m = ctx.mesh;
  {
    std::vector<std::pair<std::array<int, 3>, int>> uses;
    for (const auto& t : m.triangles)
      if (t.patch >= 0) uses.push_back({sorted_key(t.v), t.patch});
    const auto g = group_keys(uses);
    for (size_t i = 0; i < g.keys.size(); ++i) {
      std::vector<int> owners(g.owners[i].begin(), g.owners[i].end());
      std::sort(owners.begin(), owners.end());
      owners.erase(std::unique(owners.begin(), owners.end()), owners.end());
      if (owners.size() > 1)
        add_finding(r, ctx, "triangle-in-two-patches", patch_name(owners[0]), {g.keys[i].begin(), g.keys[i].end()},
                    "triangle " + simplex_text(g.keys[i]) + " belongs to " + patch_name(owners[0]) + " and " + patch_name(owners[1]));
    }
  }
  {
    std::vector<std::pair<std::array<int, 4>, int>> uses;
    for (const auto& t : m.tets)
      if (t.volume >= 0) uses.push_back({sorted_key(t.v), t.volume});
    const auto g = group_keys(uses);
    for (size_t i = 0; i < g.keys.size(); ++i) {
      std::vector<int> owners(g.owners[i].begin(), g.owners[i].end());
      std::sort(owners.begin(), owners.end());
      owners.erase(std::unique(owners.begin(), owners.end()), owners.end());
      if (owners.size() > 1)
        add_finding(r, ctx, "tet-in-two-volumes", volume_name(owners[0]), {g.keys[i].begin(), g.keys[i].end()},
                    "tetrahedron " + simplex_text(g.keys[i]) + " belongs to " + volume_name(owners[0]) + " and " + volume_name(owners[1]));
    }
  }
  if (ctx.labels_foreign)
    r.notes.push_back("patch orientations not judged: a foreign mesher's triangles carry its own orientation");
  r.figures = {{"curves_not_manifold", static_cast<double>(bad_curves)},
               {"patches_not_manifold", static_cast<double>(bad_patches)},
               {"volumes_not_manifold", static_cast<double>(bad_volumes)}};
  return r;
}

}  // namespace delpsc
