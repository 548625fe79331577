// Stage 3 of tbp: every Voronoi edge against the input triangles (c-nodes),
// the volume of every Voronoi vertex, and the segments F n T.
#include <algorithm>
#include <cmath>
#include <limits>

#include "verify/tbp/tbp.h"
#include "verify/voronoi_edge_cover.h"

namespace delpsc::tbp {
namespace {

// The triangles that may meet the edge: those meeting the boxes that cover
// it for certain (voronoi_edge_cover.h), so the exact tests below find every
// crossing. Pieces of 1/64 of the diagonal keep the boxes of long edges (the
// rays, and near-flat cells with orthocenters far away) from sweeping up the
// domain.
std::vector<int> proposed_triangles(const VerifyContext& ctx, const PowerDiagram& d, const VoronoiEdge& e) {
  const PowerSite &p = d.sites[e.key[0]], &q = d.sites[e.key[1]], &r = d.sites[e.key[2]], &s0 = d.sites[e.apex0];
  const PowerSite* s1 = e.apex1 < 0 ? nullptr : &d.sites[e.apex1];
  std::vector<int> cand;
  for (const Box3& b : voronoi_edge_cover(p, q, r, s0, s1, ctx.geometry.box(), ctx.geometry.diagonal() / 64))
    ctx.geometry.triangles_meeting_box(b, cand);
  std::sort(cand.begin(), cand.end());
  cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  return cand;
}

// The exact crossings of one Voronoi edge, sorted along it from c0 by the
// exact (perturbed) order.
std::vector<int> edge_hits(const VerifyContext& ctx, const PowerDiagram& d, const InputComplex& in, const VoronoiEdge& e,
                           Crossings& x) {
  const PowerSite &p = d.sites[e.key[0]], &q = d.sites[e.key[1]], &r = d.sites[e.key[2]], &s0 = d.sites[e.apex0];
  const PowerSite* s1 = e.apex1 < 0 ? nullptr : &d.sites[e.apex1];
  const auto& V = ctx.psc.vertices;
  auto corners = [&](int t) {
    const auto& tv = in.tri_verts[t];
    return std::array<std::array<double, 3>, 3>{V[tv[0]], V[tv[1]], V[tv[2]]};
  };
  std::vector<int> out;
  for (int t : proposed_triangles(ctx, d, e)) {
    const auto c = corners(t);
    const EdgeTriangleCrossing hit = voronoi_edge_meets_triangle(p, q, r, s0, s1, c[0], c[1], c[2]);
    x.perturbed += hit.perturbed;
    if (hit.kind == EdgeTriangleCrossing::Miss) continue;
    if (hit.kind == EdgeTriangleCrossing::Boundary) ++x.boundary_crossings;
    out.push_back(t);
  }
  PredicateStats stats;
  std::sort(out.begin(), out.end(), [&](int a, int b) {
    const int s = a == b ? 0 : compare_along_voronoi_edge(p, q, r, s0, corners(a), corners(b), &stats);
    return s != 0 ? s < 0 : a < b;  // 0: one plane, which the moved edge cannot meet twice
  });
  x.perturbed += stats.perturbed;
  return out;
}

}  // namespace

Crossings cross_voronoi_edges(const VerifyContext& ctx, const PowerDiagram& d, const InputComplex& in, int cnode_base) {
  Crossings x;
  x.cnode_base = cnode_base;
  x.hit_off.reserve(d.edges.size() + 1);
  for (const VoronoiEdge& e : d.edges) {
    const std::vector<int> hits = edge_hits(ctx, d, in, e, x);
    x.hit_tri.insert(x.hit_tri.end(), hits.begin(), hits.end());
    x.hit_off.push_back(static_cast<int>(x.hit_tri.size()));
  }
  x.hit_tri.shrink_to_fit();
  x.next_cnode = cnode_base + static_cast<int>(x.hit_tri.size());
  return x;
}

namespace {

// The patches Voronoi edge f crosses, in order from c0.
std::vector<int> patch_sequence(const InputComplex& in, const Crossings& x, int f) {
  std::vector<int> out;
  for (int h = 0; h < x.count(f); ++h) out.push_back(in.tri_patch[x.tri(f, h)]);
  return out;
}

}  // namespace

// Every volume is bounded, so a ray's far end is outside all of them; along
// a Voronoi edge the volume changes at each (exact) crossing of a patch from
// one of its sides to the other. Rays label the cells they start from, and a
// breadth-first walk over the Voronoi edges labels the rest (the finite
// cells are connected through their facets, so it reaches all). A cell
// reached with two labels (which the moved input excludes: it would take a
// patch with inconsistent sides) keeps the first, and the edge's pieces are
// then undecided.
void label_voronoi_vertices(const VerifyContext& ctx, const PowerDiagram& d, const InputComplex& in, Crossings& x) {
  const int ncells = d.cell_count();
  x.cell_volume.assign(ncells, -1);
  if (ctx.psc.volumes.empty()) return;
  auto across = [&](int label, int patch) {
    const auto& sides = ctx.psc.patches[patch].volumes;
    return label == sides[0] ? sides[1] : label == sides[1] ? sides[0] : label;
  };
  std::vector<char> known(ncells, 0);
  std::vector<int> queue;
  auto assign = [&](int cell, int label) {
    if (known[cell]) {
      x.label_conflicts += x.cell_volume[cell] != label;
      return;
    }
    known[cell] = 1;
    x.cell_volume[cell] = label;
    queue.push_back(cell);
  };
  for (size_t f = 0; f < d.edges.size(); ++f)
    if (d.edges[f].apex1 < 0) {
      const auto seq = patch_sequence(in, x, static_cast<int>(f));
      int label = -1;
      for (auto it = seq.rbegin(); it != seq.rend(); ++it) label = across(label, *it);
      assign(d.edges[f].c0, label);
    }
  for (size_t qi = 0; qi < queue.size(); ++qi) {
    const int cell = queue[qi];
    for (int i = 0; i < 4; ++i) {
      const int f = d.edge_of(cell, i);
      if (f < 0) continue;
      const VoronoiEdge& e = d.edges[f];
      const int other = e.c0 == cell ? e.c1 : e.c0;
      if (!d.finite(other)) continue;
      const auto seq = patch_sequence(in, x, static_cast<int>(f));
      int label = x.cell_volume[cell];
      if (e.c0 == cell)
        for (int pa : seq) label = across(label, pa);
      else
        for (auto it = seq.rbegin(); it != seq.rend(); ++it) label = across(label, *it);
      assign(other, label);
    }
  }
  for (int c = 0; c < ncells; ++c) x.unlabelled += d.finite(c) && !known[c];
}

std::vector<Seg> facet_triangle_segments(const PowerDiagram& d, const InputComplex& in, const Walks& w,
                                         const Crossings& x) {
  std::vector<std::pair<std::array<int, 3>, int>> items;  // ((p, q, T), node)
  for (int e = 0; e < in.edge_count(); ++e)
    for (int k = w.off[e]; k + 1 < w.off[e + 1]; ++k) {
      const auto pq = edge_key(w.cells[k], w.cells[k + 1]);
      const int node = w.bnode_first[e] + (k - w.off[e]);
      for (int t : in.edge_tris[e]) items.push_back({{pq[0], pq[1], t}, node});
    }
  for (size_t f = 0; f < d.edges.size(); ++f) {
    const auto& k = d.edges[f].key;
    for (int h = 0; h < x.count(static_cast<int>(f)); ++h) {
      const int node = x.cnode(static_cast<int>(f), h);
      const int t = x.tri(static_cast<int>(f), h);
      items.push_back({{k[0], k[1], t}, node});
      items.push_back({{k[0], k[2], t}, node});
      items.push_back({{k[1], k[2], t}, node});
    }
  }
  const auto groups = group_keys(std::move(items));
  std::vector<Seg> segs;
  for (size_t i = 0; i < groups.keys.size(); ++i) {
    Seg s{groups.keys[i][0], groups.keys[i][1], groups.keys[i][2]};
    s.ok = groups.owners[i].size() == 2;
    s.n0 = groups.owners[i][0];
    s.n1 = groups.owners[i].size() > 1 ? groups.owners[i][1] : -1;
    segs.push_back(s);
  }
  return segs;
}

}  // namespace delpsc::tbp
