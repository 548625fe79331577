// Stage 3 of tbp: every Voronoi edge against the input triangles (c-nodes),
// the volume of every Voronoi vertex, and the segments F n T.
#include <algorithm>
#include <cmath>
#include <limits>

#include "verify/tbp/tbp.h"

namespace delpsc::tbp {
namespace {

// The line of equal power to an edge's three sites: {C + t dir}, C its point
// nearest the domain's centre, dir the unit normal of the sites' plane
// oriented away from the apex of c0 (so t grows from c0 to c1).
struct EdgeLine {
  Point3 C, dir;
  double along(const Point3& x) const {
    return (x[0] - C[0]) * dir[0] + (x[1] - C[1]) * dir[1] + (x[2] - C[2]) * dir[2];
  }
  Point3 at(double t) const { return {C[0] + t * dir[0], C[1] + t * dir[1], C[2] + t * dir[2]}; }
};

EdgeLine edge_line(const PowerDiagram& d, const VoronoiEdge& e, const Point3& domain_mid) {
  const PowerSite &p = d.sites[e.key[0]], &q = d.sites[e.key[1]], &r = d.sites[e.key[2]], &s0 = d.sites[e.apex0];
  EdgeLine l;
  l.C = voronoi_line_point(p, q, r, domain_mid);
  const double u[3] = {q.x - p.x, q.y - p.y, q.z - p.z}, v[3] = {r.x - p.x, r.y - p.y, r.z - p.z};
  double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  if (n[0] * (s0.x - p.x) + n[1] * (s0.y - p.y) + n[2] * (s0.z - p.z) > 0)
    for (double& c : n) c = -c;
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  l.dir = {n[0] / len, n[1] / len, n[2] / len};
  return l;
}

// The triangles the rounded edge proposes: the line's piece between the two
// orthocenters, within a diagonal of the centre (near-flat cells have their
// orthocenters astronomically far away, where a rounded segment or ray
// misses the domain), widened a little because rounding may move the ends
// of a very short edge past each other. The exact test only confirms.
std::vector<int> proposed_triangles(const VerifyContext& ctx, const PowerDiagram& d, const InputComplex& in,
                                    const VoronoiEdge& e, const EdgeLine& l) {
  const double reach = ctx.geometry.diagonal(), slack = 1e-9 * reach;
  double t0 = l.along(d.ortho[e.c0]);
  double t1 = e.apex1 < 0 ? std::numeric_limits<double>::infinity() : l.along(d.ortho[e.c1]);
  if (t0 > t1) std::swap(t0, t1);  // a segment only: a ray's t1 is infinite
  t0 = std::max(t0 - slack, -reach);
  t1 = std::min(t1 + slack, reach);
  std::vector<int> cand;
  if (t0 <= t1)
    for (const auto& h : ctx.geometry.segment_triangle_hits(l.at(t0), l.at(t1)))
      cand.push_back(in.tri_offset[h.patch] + h.triangle);
  std::sort(cand.begin(), cand.end());
  cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  return cand;
}

// The exact crossings of one Voronoi edge: the proposed triangles and, where
// one is not confirmed as a hit inside it or was decided by the perturbation
// (rounding may have moved the crossing to a neighbour, and at a degenerate
// position the moved crossing may lie in one), every triangle sharing a
// vertex with it. Sorted along the edge by the exact (perturbed) order.
std::vector<int> edge_hits(const VerifyContext& ctx, const PowerDiagram& d, const InputComplex& in, const VoronoiEdge& e,
                           const Point3& domain_mid, Crossings& x) {
  const EdgeLine l = edge_line(d, e, domain_mid);
  const std::vector<int> cand = proposed_triangles(ctx, d, in, e, l);
  const PowerSite &p = d.sites[e.key[0]], &q = d.sites[e.key[1]], &r = d.sites[e.key[2]], &s0 = d.sites[e.apex0];
  const PowerSite* s1 = e.apex1 < 0 ? nullptr : &d.sites[e.apex1];
  const auto& V = ctx.psc.vertices;
  auto corners = [&](int t) {
    const auto& tv = in.tri_verts[t];
    return std::array<std::array<double, 3>, 3>{V[tv[0]], V[tv[1]], V[tv[2]]};
  };
  std::vector<std::pair<int, EdgeTriangleCrossing>> tested;
  auto test = [&](int t) {
    const auto c = corners(t);
    tested.push_back({t, voronoi_edge_meets_triangle(p, q, r, s0, s1, c[0], c[1], c[2])});
    x.perturbed += tested.back().second.perturbed;
    return tested.back().second;
  };
  std::vector<int> more;
  for (int t : cand) {
    const EdgeTriangleCrossing c = test(t);
    if (c.kind != EdgeTriangleCrossing::Hit || c.perturbed)
      for (int v : in.tri_verts[t]) more.insert(more.end(), in.vertex_tris[v].begin(), in.vertex_tris[v].end());
  }
  std::sort(more.begin(), more.end());
  more.erase(std::unique(more.begin(), more.end()), more.end());
  for (int t : more)
    if (!std::binary_search(cand.begin(), cand.end(), t)) test(t);
  std::vector<int> out;
  for (const auto& [t, c] : tested) {
    if (c.kind == EdgeTriangleCrossing::Miss) continue;
    if (c.kind == EdgeTriangleCrossing::Boundary) ++x.boundary_crossings;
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
  const Box3 box = bounding_box(ctx.psc.vertices);
  const Point3 mid{0.5 * (box.min[0] + box.max[0]), 0.5 * (box.min[1] + box.max[1]), 0.5 * (box.min[2] + box.max[2])};
  x.cnode_base = cnode_base;
  x.hit_off.reserve(d.edges.size() + 1);
  for (const VoronoiEdge& e : d.edges) {
    const std::vector<int> hits = edge_hits(ctx, d, in, e, mid, x);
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
