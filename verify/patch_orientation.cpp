// How a patch mesh's orientation is judged, in two stages:
// 1. combinatorially: triangles joined through an edge of exactly two
//    triangles must traverse it in opposite directions; this splits each
//    component into two classes (a non-orientable component has no classes
//    and is left to topology's orientability-mismatch);
// 2. by the input: each triangle of the first kVotes of a component votes with
//    the exact sign of its normal against the normal of the input triangle of
//    the patch that a short segment along its normal through its centroid
//    meets nearest the centroid. The class the votes' majority says is
//    oriented like the input is right; the other class's triangles are
//    findings. A component without votes, or a tie, is undecided.
#include "verify/patch_orientation.h"

#include <cmath>

#include "verify/mesh_predicates.h"
#include "verify/simplices.h"

namespace delpsc {
namespace {

constexpr int kVotes = 64;

// True when every edge of the input patch used by two triangles is traversed
// in opposite directions and none by more than two.
bool input_coherent(const Patch& patch) {
  std::vector<std::array<int, 2>> directed;
  for (const auto& t : patch.triangles)
    for (int j = 0; j < 3; ++j) directed.push_back({t[j], t[(j + 1) % 3]});
  std::sort(directed.begin(), directed.end());
  return std::adjacent_find(directed.begin(), directed.end()) == directed.end();
}

// Class (+1 / -1) of each triangle relative to its component's first
// triangle, and the component of each; false when some component cannot be
// coherently oriented.
bool orientation_classes(const std::vector<std::array<int, 3>>& tris, std::vector<int>& cls, std::vector<int>& comp) {
  std::vector<std::pair<std::array<int, 2>, int>> uses;  // owner: 2 * triangle + (edge reversed)
  for (size_t i = 0; i < tris.size(); ++i)
    for (int j = 0; j < 3; ++j) {
      const int a = tris[i][j], b = tris[i][(j + 1) % 3];
      uses.push_back({edge_key(a, b), 2 * static_cast<int>(i) + (a > b)});
    }
  const auto g = group_keys(uses);
  std::vector<std::vector<std::pair<int, int>>> next(tris.size());  // (neighbour, same class?)
  for (const auto& o : g.owners)
    if (o.size() == 2) {
      const int same = (o[0] % 2) != (o[1] % 2);  // opposite directions: coherent, same class
      next[o[0] / 2].push_back({o[1] / 2, same});
      next[o[1] / 2].push_back({o[0] / 2, same});
    }
  cls.assign(tris.size(), 0);
  comp.assign(tris.size(), -1);
  bool ok = true;
  int components = 0;
  for (size_t s = 0; s < tris.size(); ++s) {
    if (comp[s] >= 0) continue;
    std::vector<int> stack{static_cast<int>(s)};
    comp[s] = components;
    cls[s] = 1;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (const auto& [u, same] : next[t]) {
        const int want = same ? cls[t] : -cls[t];
        if (comp[u] < 0) {
          comp[u] = components, cls[u] = want;
          stack.push_back(u);
        } else if (cls[u] != want) {
          ok = false;
        }
      }
    }
    ++components;
  }
  return ok;
}

}  // namespace

int patch_orientation_vote(const VerifyContext& ctx, int p, const std::array<int, 3>& t) {
  const auto& P = ctx.mesh.points;
  const Point3 &a = P[t[0]], &b = P[t[1]], &c = P[t[2]];
  Point3 g, n;
  double longest = 0;
  for (int k = 0; k < 3; ++k) g[k] = (a[k] + b[k] + c[k]) / 3;
  n = {(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
       (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
       (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])};
  for (const auto* e : {&a, &b, &c})
    for (const auto* f : {&a, &b, &c}) longest = std::max(longest, std::hypot((*e)[0] - (*f)[0], (*e)[1] - (*f)[1], (*e)[2] - (*f)[2]));
  const double len = std::hypot(n[0], n[1], n[2]);
  if (!(len > 0)) return 0;
  const double h = longest + ctx.tol;
  Point3 from, to;
  for (int k = 0; k < 3; ++k) from[k] = g[k] - h * n[k] / len, to[k] = g[k] + h * n[k] / len;
  const Patch& patch = ctx.psc.patches[p];
  int best = -1;
  double best_gap = 2;
  for (const auto& hit : ctx.geometry.segment_triangle_hits(from, to))
    if (hit.patch == p && std::abs(hit.t - 0.5) < best_gap) best = hit.triangle, best_gap = std::abs(hit.t - 0.5);
  if (best < 0) return 0;
  const auto& in = patch.triangles[best];
  const auto& V = ctx.psc.vertices;
  return normals_agree_sign(a, b, c, V[in[0]], V[in[1]], V[in[2]]);
}

void check_patch_orientation(const VerifyContext& ctx, int p, CheckResult& r) {
  const Patch& patch = ctx.psc.patches[p];
  const auto* ex = ctx.psc.expected && p < static_cast<int>(ctx.psc.expected->patches.size())
                       ? &ctx.psc.expected->patches[p] : nullptr;
  if ((ex && ex->orientable && !*ex->orientable) || !input_coherent(patch)) return;
  // One copy of each triangle (duplicates and degenerate ones are findings elsewhere).
  std::vector<std::array<int, 3>> tris;
  std::vector<std::array<int, 3>> keys;
  for (int t : ctx.patch_triangles[p]) {
    const auto& v = ctx.mesh.triangles[t].v;
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    keys.push_back(sorted_key(v));
    tris.push_back(v);
  }
  std::vector<int> order(tris.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return keys[x] < keys[y]; });
  std::vector<std::array<int, 3>> unique;
  for (size_t i = 0; i < order.size(); ++i)
    if (i == 0 || keys[order[i]] != keys[order[i - 1]]) unique.push_back(tris[order[i]]);
  std::vector<int> cls, comp;
  if (!orientation_classes(unique, cls, comp)) return;
  const int components = unique.empty() ? 0 : *std::max_element(comp.begin(), comp.end()) + 1;
  std::vector<int> score(components, 0), votes(components, 0);
  for (size_t i = 0; i < unique.size(); ++i)
    if (votes[comp[i]] < kVotes) {
      const int v = patch_orientation_vote(ctx, p, unique[i]);
      if (v != 0) ++votes[comp[i]], score[comp[i]] += v * cls[i];
    }
  const std::string name = patch_name(p);
  int undecided = 0;
  for (size_t i = 0; i < unique.size(); ++i) {
    const int s = score[comp[i]];
    if (s == 0) continue;
    if ((s > 0 ? 1 : -1) != cls[i])
      add_finding(r, ctx, "triangle-orientation-mismatch", name, {unique[i].begin(), unique[i].end()},
                  "triangle " + simplex_text(unique[i]) + " of " + name + " is oriented against the patch's input triangles");
  }
  for (int c = 0; c < components; ++c) undecided += score[c] == 0;
  if (undecided > 0)
    mark_undecided(r, name + ": " + std::to_string(undecided) + " mesh component(s) whose orientation against the input "
                      "could not be told (no probe met the patch, or the votes tie)");
}

}  // namespace delpsc
