// Stage 4c of tbp: Voronoi facets (k = 2) and cells (k = 3), cell by cell.
//  (2,2) F n patch is one arc: the F n T segments form a connected graph
//        without a cycle;
//  (2,3) F n V is a disk: its boundary (pieces of F's edges inside V, and
//        F n bd V) is one loop;
//  (3,2) Vp n patch is a disk: the 2-complex (input vertices in Vp, b- and
//        c-nodes; input-edge pieces and F n T segments; T n Vp) is connected
//        with Euler characteristic 1 and one boundary loop;
//  (3,3) Vp n V is a ball: S = (Vp n bd V) u (bd Vp n V) is connected with
//        Euler characteristic 2 (a sphere, which bounds a ball in R^3);
//        chi(S) = chi(Vp n bd V) + chi(bd Vp n V) - chi(bd Vp n bd V), the
//        middle term by inclusion-exclusion over Vp's facets (each a disk by
//        (2,3)), edges and vertices inside V;
//  P2 of facets and cells.
#include <algorithm>

#include "verify/tbp/tbp.h"

namespace delpsc::tbp {
namespace {

// Union-find over node ids gathered from anywhere; reused (clear()) so that
// judging a facet allocates nothing once the buffers have grown.
struct NodeGraph {
  std::vector<int> nodes;
  std::vector<std::array<int, 2>> arcs;
  void clear() {
    nodes.clear();
    arcs.clear();
  }
  void add(int a, int b) {
    nodes.push_back(a);
    nodes.push_back(b);
    arcs.push_back({a, b});
  }
  // Components among the nodes that arcs use (sorts `nodes`).
  int components() {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    auto idx = [&](int n) { return static_cast<int>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin()); };
    parent_.resize(nodes.size());
    for (size_t i = 0; i < nodes.size(); ++i) parent_[i] = static_cast<int>(i);
    auto find = [&](int x) {
      while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
      return x;
    };
    for (const auto& a : arcs) parent_[find(idx(a[0]))] = find(idx(a[1]));
    int k = 0;
    for (size_t i = 0; i < nodes.size(); ++i) k += find(static_cast<int>(i)) == static_cast<int>(i);
    return k;
  }

 private:
  std::vector<int> parent_;
};

// Vp n (a set of input triangles) as a 2-complex.
struct Piece {
  std::vector<int> tris;  // sorted
  int nv = 0, ne = 0, nb = 0, nc = 0, nseg = 0, components = 0, loops = 0;
  bool ok = true;
  std::vector<std::array<int, 2>> unions;  // local triangle pairs joined through an edge or vertex
  int chi() const { return nv + nb + nc - ne - nseg + static_cast<int>(tris.size()); }
};

// A Voronoi edge against a volume: whether it meets it (an end inside, or a
// crossing of its boundary), ok when its ends' volumes agree with its
// crossings, and how many pieces (arcs between Voronoi vertices and c-nodes
// on the volume's boundary) lie inside.
struct EdgeInVolume {
  bool met = false, ok = true;
  int arcs = 0;
};

// A facet of the current cell against one volume.
struct FacetVol {
  bool met = false, disk = true, ok = true;
};

class CellJudge {
 public:
  CellJudge(Judge& j, const PowerDiagram& d, const InputComplex& in, const Walks& w, const Crossings& x,
            const std::vector<Seg>& segs, const Restricted& rs)
      : j_(j), psc_(j.ctx.psc), d_(d), in_(in), w_(w), x_(x), segs_(segs), rs_(rs),
        nvol_(static_cast<int>(psc_.volumes.size())) {
    index_cells();
    for (size_t k = 0; k < psc_.corners.size(); ++k) corner_cells_.push_back({w_.corner_cells[k], static_cast<int>(k)});
    std::sort(corner_cells_.begin(), corner_cells_.end());
  }
  long facets_checked = 0;

  void judge_cell(int p);
  // P2 of every judged cell, in vertex order (after all cells, as the findings' order expects).
  void judge_cells_p2();

 private:
  using SegRange = std::pair<std::vector<Seg>::const_iterator, std::vector<Seg>::const_iterator>;
  void index_cells();
  // Voronoi edge f against volume v; its arcs inside v go to `graph` when given.
  EdgeInVolume edge_in_volume(int f, int v, NodeGraph* graph) const;
  template <typename InGroup>
  Piece piece(int p, const InGroup& in_group);
  void star(int p);
  void judge_facet(int p, size_t qi);
  bool facet_meets_only_volume(int p, size_t qi, SegRange segs, std::vector<Elem>& met);
  void judge_facet_patches(int p, int q, SegRange segs, std::vector<Elem>& met);
  void judge_facet_volumes(int p, size_t qi, SegRange segs, bool report, std::vector<Elem>& met);
  void judge_facet_p2(int p, int q, std::vector<Elem> met);
  void judge_cell_patches(int p, std::vector<Elem>& met);
  void judge_cell_volume(int p, int v, std::vector<Elem>& met);
  void cell_p2_elements(int p, std::vector<Elem>& met) const;
  bool on_boundary_of(int t, int v) const { return in_.on_boundary_of(psc_, t, v); }
  SegRange segs_of_edge(int p, int q) const;
  // The Voronoi edges around facet (p, qs_[qi]).
  std::pair<const int*, const int*> around(size_t qi) const {
    return {around_.data() + around_off_[qi], around_.data() + around_off_[qi + 1]};
  }
  std::vector<FacetVol>::iterator fvol_at(size_t qi) { return fvol_.begin() + static_cast<long>(qi * static_cast<size_t>(nvol_)); }
  int qindex(int q) const { return static_cast<int>(std::lower_bound(qs_.begin(), qs_.end(), q) - qs_.begin()); }

  Judge& j_;
  const Psc& psc_;
  const PowerDiagram& d_;
  const InputComplex& in_;
  const Walks& w_;
  const Crossings& x_;
  const std::vector<Seg>& segs_;
  const Restricted& rs_;
  const int nvol_;
  // What each Voronoi cell meets: triangles, edge pieces (edge, position in
  // its walk), c-nodes (triangle, node), segments.
  std::vector<std::vector<int>> cell_tris_, cell_segs_;
  std::vector<std::vector<std::pair<int, int>>> cell_edges_, cell_cnodes_;
  std::vector<std::pair<int, int>> corner_cells_;  // (mesh vertex, corner), sorted
  // The current cell's star: neighbours q (sorted), the Voronoi edges around
  // each facet (p, q) (around_off_ per neighbour), the Voronoi edges of the
  // cell, per-facet volume state; scratch graphs.
  std::vector<int> qs_;
  std::vector<std::pair<int, int>> around_pairs_;
  std::vector<int> around_, around_off_;
  std::vector<int> cell_edges_of_p_;
  std::vector<FacetVol> fvol_;
  NodeGraph graph_, piece_graph_;
  // What each judged cell met, for its P2 (only cells meeting two or more).
  std::vector<std::pair<int, std::vector<Elem>>> cell_met_;
};

void CellJudge::index_cells() {
  const int npts = static_cast<int>(d_.sites.size());
  cell_tris_.resize(npts);
  cell_segs_.resize(npts);
  cell_edges_.resize(npts);
  cell_cnodes_.resize(npts);
  for (int e = 0; e < in_.edge_count(); ++e)
    for (int k = w_.off[e]; k < w_.off[e + 1]; ++k) {
      const int p = w_.cells[k];
      cell_edges_[p].push_back({e, k - w_.off[e]});
      for (int t : in_.edge_tris[e]) cell_tris_[p].push_back(t);
    }
  for (int f = 0; f < static_cast<int>(d_.edges.size()); ++f)
    for (int h = 0; h < x_.count(f); ++h)
      for (int p : d_.edges[f].key) {
        cell_tris_[p].push_back(x_.tri(f, h));
        cell_cnodes_[p].push_back({x_.tri(f, h), x_.cnode(f, h)});
      }
  for (size_t s = 0; s < segs_.size(); ++s) {
    cell_segs_[segs_[s].p].push_back(static_cast<int>(s));
    cell_segs_[segs_[s].q].push_back(static_cast<int>(s));
  }
  for (auto& v : cell_tris_) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
}

EdgeInVolume CellJudge::edge_in_volume(int f, int v, NodeGraph* graph) const {
  const VoronoiEdge& e = d_.edges[f];
  const bool a_in = x_.cell_volume[e.c0] == v, b_in = x_.cell_volume[e.c1] == v;
  EdgeInVolume ev;
  ev.met = a_in || b_in;
  for (int h = 0; h < x_.count(f) && !ev.met; ++h) ev.met = on_boundary_of(x_.tri(f, h), v);
  if (!ev.met) return ev;
  bool inside = a_in;
  int prev = x_.vnode(e.c0);
  auto arc = [&](int a, int b) {
    ++ev.arcs;
    if (graph) graph->add(a, b);
  };
  for (int h = 0; h < x_.count(f); ++h) {
    if (!on_boundary_of(x_.tri(f, h), v)) continue;
    const int node = x_.cnode(f, h);
    if (inside) arc(prev, node);
    inside = !inside;
    prev = node;
  }
  if (inside != b_in) ev.ok = false;  // a degenerate position: the ends disagree with the crossings
  if (inside && b_in) arc(prev, x_.vnode(e.c1));
  return ev;
}

CellJudge::SegRange CellJudge::segs_of_edge(int p, int q) const {
  const auto k = edge_key(p, q);
  auto lo = std::lower_bound(segs_.begin(), segs_.end(), k, [](const Seg& s, const std::array<int, 2>& x) {
    return s.p != x[0] ? s.p < x[0] : s.q < x[1];
  });
  auto hi = lo;
  while (hi != segs_.end() && hi->p == k[0] && hi->q == k[1]) ++hi;
  return {lo, hi};
}

template <typename InGroup>
Piece CellJudge::piece(int p, const InGroup& in_group) {
  Piece pc;
  for (int t : cell_tris_[p])
    if (in_group(t)) pc.tris.push_back(t);
  if (pc.tris.empty()) return pc;
  auto local = [&](int t) { return static_cast<int>(std::lower_bound(pc.tris.begin(), pc.tris.end(), t) - pc.tris.begin()); };
  NodeGraph& boundary = piece_graph_;
  boundary.clear();
  std::vector<int> verts;
  for (const auto& [e, k] : cell_edges_[p]) {
    int first = -1, deg = 0;
    for (int t : in_.edge_tris[e])
      if (in_group(t)) {
        ++deg;
        if (first < 0) first = t;
        else pc.unions.push_back({local(first), local(t)});
      }
    if (deg == 0) continue;
    ++pc.ne;
    const int last = w_.last(e);
    const auto& ends = in_.edges.keys[e];
    pc.nb += (k > 0) + (k < last);
    if (k == 0) verts.push_back(ends[0]);
    if (k == last) verts.push_back(ends[1]);
    if (deg == 1)
      boundary.add(k == 0 ? ends[0] : w_.bnode_first[e] + k - 1, k == last ? ends[1] : w_.bnode_first[e] + k);
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  pc.nv = static_cast<int>(verts.size());
  std::vector<std::pair<int, int>> at;  // (input vertex in Vp, local triangle)
  for (size_t i = 0; i < pc.tris.size(); ++i)
    for (int v : in_.tri_verts[pc.tris[i]])
      if (w_.vcell[v] == p) at.push_back({v, static_cast<int>(i)});
  std::sort(at.begin(), at.end());
  for (size_t i = 1; i < at.size(); ++i)
    if (at[i].first == at[i - 1].first) pc.unions.push_back({at[i - 1].second, at[i].second});
  for (const auto& [t, node] : cell_cnodes_[p]) pc.nc += in_group(t) ? 1 : 0;
  for (int s : cell_segs_[p])
    if (in_group(segs_[s].t)) {
      ++pc.nseg;
      if (!segs_[s].ok) pc.ok = false;
      else boundary.add(segs_[s].n0, segs_[s].n1);
    }
  UnionFind uf(static_cast<int>(pc.tris.size()));
  for (const auto& u : pc.unions) uf.unite(u[0], u[1]);
  pc.components = uf.components(static_cast<int>(pc.tris.size()));
  pc.loops = boundary.components();
  return pc;
}

// The cell's neighbours, the Voronoi edges around each of its facets, its Voronoi edges.
void CellJudge::star(int p) {
  qs_.assign(d_.adj.begin() + d_.adj_off[p], d_.adj.begin() + d_.adj_off[p + 1]);
  std::sort(qs_.begin(), qs_.end());
  around_pairs_.clear();
  cell_edges_of_p_.clear();
  for (int k = d_.star_off[p]; k < d_.star_off[p + 1]; ++k) {
    const int c = d_.star[k];
    const auto& cv = d_.cells[c];
    for (int iq = 0; iq < 4; ++iq) {
      if (cv[iq] == p) continue;
      cell_edges_of_p_.push_back(d_.edge_of(c, iq));
      for (int i = 0; i < 4; ++i)
        if (cv[i] != p && i != iq) around_pairs_.push_back({qindex(cv[iq]), d_.edge_of(c, i)});
    }
  }
  std::sort(around_pairs_.begin(), around_pairs_.end());
  around_pairs_.erase(std::unique(around_pairs_.begin(), around_pairs_.end()), around_pairs_.end());
  around_.clear();
  around_off_.assign(qs_.size() + 1, 0);
  for (const auto& [qi, f] : around_pairs_) {
    around_.push_back(f);
    ++around_off_[qi + 1];
  }
  for (size_t qi = 0; qi < qs_.size(); ++qi) around_off_[qi + 1] += around_off_[qi];
  std::sort(cell_edges_of_p_.begin(), cell_edges_of_p_.end());
  cell_edges_of_p_.erase(std::unique(cell_edges_of_p_.begin(), cell_edges_of_p_.end()), cell_edges_of_p_.end());
  fvol_.assign(qs_.size() * static_cast<size_t>(nvol_), FacetVol{});
}

// (2,2): the segments on each patch form one path.
void CellJudge::judge_facet_patches(int p, int q, SegRange segs, std::vector<Elem>& met) {
  const auto key = edge_key(p, q);
  // The segments are sorted by triangle, and a patch's triangles are consecutive.
  for (auto run = segs.first; run != segs.second;) {
    const int pa = in_.tri_patch[run->t];
    auto end = run;
    while (end != segs.second && in_.tri_patch[end->t] == pa) ++end;
    met.push_back({2, pa});
    bool ok = true;
    NodeGraph& gr = graph_;
    gr.clear();
    for (auto s = run; s != end; ++s)
      if (!s->ok) ok = false;
      else gr.add(s->n0, s->n1);
    run = end;
    if (!ok) {
      ++j_.undecided_22;
      continue;
    }
    const int arcs = static_cast<int>(gr.arcs.size());
    const int comps = gr.components();
    const int nodes = static_cast<int>(gr.nodes.size());
    const std::string face = "the Voronoi facet dual to edge " + simplex_text(key) + " meets " + patch_name(pa);
    if (comps > 1)
      j_.violation(2, 2, "facet-meets-patch-in-several-arcs", patch_name(pa), {key[0], key[1]},
                   face + " in " + std::to_string(comps) + " pieces");
    else if (arcs >= nodes)
      j_.violation(2, 2, "facet-meets-patch-in-a-loop", patch_name(pa), {key[0], key[1]},
                   face + " in a closed loop, not an arc");
  }
}

// A facet that meets no input (no segment, no crossing on its edges) lies
// inside one volume or outside all: no graph to build. True when nothing is
// left to judge (only a volume met, or none, and no curve crosses it).
bool CellJudge::facet_meets_only_volume(int p, size_t qi, SegRange segs, std::vector<Elem>& met) {
  const int q = qs_[qi];
  const auto [alo, ahi] = around(qi);
  bool meets_input = segs.first != segs.second;
  for (const int* f = alo; f != ahi; ++f) meets_input = meets_input || x_.count(*f) > 0;
  if (meets_input) return false;
  int label = -2;
  bool bounded = true, uniform = true;
  for (const int* f = alo; f != ahi; ++f)
    for (int cell : {d_.edges[*f].c0, d_.edges[*f].c1}) {
      if (!d_.finite(cell)) bounded = false;
      const int l = x_.cell_volume[cell];
      if (label == -2) label = l;
      uniform = uniform && l == label;
    }
  if (!uniform) return false;
  if (bounded && label >= 0) {
    fvol_at(qi)[label].met = true;  // all of F: a disk
    if (p < q) met.push_back({3, label});
  }
  // Only a volume met: P2 holds unless a curve crosses the facet.
  return rs_.facet_curves.find(edge_key(p, q)) == rs_.facet_curves.end();
}

// (2,3): the boundary of F n V is one loop.
void CellJudge::judge_facet_volumes(int p, size_t qi, SegRange segs, bool report, std::vector<Elem>& met) {
  const auto key = edge_key(p, qs_[qi]);
  const auto [alo, ahi] = around(qi);
  for (int v = 0; v < nvol_; ++v) {
    NodeGraph& gr = graph_;
    gr.clear();
    bool ok = true;
    for (const int* f = alo; f != ahi; ++f) {
      const EdgeInVolume ev = edge_in_volume(*f, v, &gr);
      if (ev.met) ok = ok && ev.ok;
    }
    for (auto s = segs.first; s != segs.second; ++s)
      if (on_boundary_of(s->t, v)) {
        if (!s->ok) ok = false;
        else gr.add(s->n0, s->n1);
      }
    if (gr.arcs.empty()) {
      // Wholly inside or outside without a piece of edge: a bounded facet inside V has its edges inside.
      if (!ok) fvol_at(qi)[v].ok = false;
      continue;
    }
    auto& fv = fvol_at(qi)[v];
    fv.met = true;
    fv.ok = ok;
    const int loops = gr.components();
    fv.disk = loops == 1;
    if (!report) continue;
    met.push_back({3, v});
    if (!ok)
      ++j_.undecided_23;
    else if (loops > 1)
      j_.violation(2, 3, "facet-meets-volume-not-in-a-disk", volume_name(v), {key[0], key[1]},
                   "the Voronoi facet dual to edge " + simplex_text(key) + " meets " + volume_name(v) +
                       " in a region bounded by " + std::to_string(loops) + " loops, not a disk");
  }
}

// P2 of the facet: curves it crosses, patches it meets, volumes.
void CellJudge::judge_facet_p2(int p, int q, std::vector<Elem> met) {
  const auto key = edge_key(p, q);
  std::set<int> vols;
  const auto [alo, ahi] = around(static_cast<size_t>(qindex(q)));
  for (const int* pf = alo; pf != ahi; ++pf) {
    const int f = *pf;
    for (int cell : {d_.edges[f].c0, d_.edges[f].c1})
      if (x_.cell_volume[cell] >= 0) vols.insert(x_.cell_volume[cell]);
    for (int h = 0; h < x_.count(f); ++h) met.push_back({2, in_.tri_patch[x_.tri(f, h)]});
  }
  const auto ec = rs_.facet_curves.find(key);
  if (ec != rs_.facet_curves.end())
    for (int c : ec->second) {
      met.push_back({1, c});
      for (int pa : j_.ctx.inc.curve_patches[c])
        if (std::find(j_.ctx.inc.patch_curves[pa].begin(), j_.ctx.inc.patch_curves[pa].end(), c) !=
            j_.ctx.inc.patch_curves[pa].end())
          met.push_back({2, pa});
    }
  for (const auto& x : met)
    if (x.first == 2)
      for (int v : psc_.patches[x.second].volumes)
        if (v >= 0) vols.insert(v);
  for (int v : vols) met.push_back({3, v});
  j_.p2(2, std::move(met), {key[0], key[1]}, "the Voronoi facet dual to edge " + simplex_text(key));
}

// Each facet is judged from its lower vertex; the other fills only the
// per-volume state the cell's (3,3) needs.
void CellJudge::judge_facet(int p, size_t qi) {
  const int q = qs_[qi];
  const bool report = p < q;
  if (report) ++facets_checked;
  std::vector<Elem> met;
  const SegRange segs = segs_of_edge(p, q);
  if (report) judge_facet_patches(p, q, segs, met);
  if (facet_meets_only_volume(p, qi, segs, met)) return;
  judge_facet_volumes(p, qi, segs, report, met);
  if (report) judge_facet_p2(p, q, std::move(met));
}

// (3,2): Vp n sigma is a disk.
void CellJudge::judge_cell_patches(int p, std::vector<Elem>& met) {
  std::vector<int> patches_met;
  for (int t : cell_tris_[p]) patches_met.push_back(in_.tri_patch[t]);
  patches_met.erase(std::unique(patches_met.begin(), patches_met.end()), patches_met.end());  // tris sorted by patch
  for (int pa : patches_met) {
    met.push_back({2, pa});
    const Piece pc = piece(p, [&](int t) { return in_.tri_patch[t] == pa; });
    if (!pc.ok) {
      ++j_.undecided_32;
      continue;
    }
    const int chi = pc.chi();
    if (pc.components != 1 || chi != 1 || pc.loops != 1)
      j_.violation(3, 2, "cell-meets-patch-not-in-a-disk", patch_name(pa), {p},
                   "the Voronoi cell of vertex " + std::to_string(p) + " meets " + patch_name(pa) + " in " +
                       std::to_string(pc.components) + " component(s), Euler characteristic " + std::to_string(chi) +
                       ", " + std::to_string(pc.loops) + " boundary loop(s), not a disk");
  }
}

// (3,3): Vp n V is a ball: S = (Vp n bd V) u (bd Vp n V) is one sphere.
void CellJudge::judge_cell_volume(int p, int v, std::vector<Elem>& met) {
  const Piece a = piece(p, [&](int t) { return on_boundary_of(t, v); });
  int nvv = 0;
  for (int k = d_.star_off[p]; k < d_.star_off[p + 1]; ++k) nvv += x_.cell_volume[d_.star[k]] == v;
  int nf = 0;
  bool decided = a.ok;
  for (size_t qi = 0; qi < qs_.size(); ++qi) {
    const auto& fv = fvol_at(qi)[v];
    nf += fv.met;
    decided = decided && fv.ok && (!fv.met || fv.disk);
  }
  if (a.tris.empty() && nvv == 0 && nf == 0) return;
  met.push_back({3, v});
  if (!decided) {
    ++j_.undecided_33;
    return;
  }
  int ne = 0;
  const int nt = static_cast<int>(a.tris.size());
  UnionFind uf(nt + static_cast<int>(qs_.size()));
  for (const auto& u : a.unions) uf.unite(u[0], u[1]);
  for (int f : cell_edges_of_p_) {
    const EdgeInVolume ev = edge_in_volume(f, v, nullptr);
    if (ev.arcs == 0) continue;
    ne += ev.arcs;
    std::vector<int> others;
    for (int y : d_.edges[f].key)
      if (y != p) others.push_back(y);
    uf.unite(nt + qindex(others[0]), nt + qindex(others[1]));
  }
  for (int s : cell_segs_[p])
    if (on_boundary_of(segs_[s].t, v)) {
      const int q = segs_[s].p == p ? segs_[s].q : segs_[s].p;
      uf.unite(static_cast<int>(std::lower_bound(a.tris.begin(), a.tris.end(), segs_[s].t) - a.tris.begin()), nt + qindex(q));
    }
  int comps = uf.components(nt);
  for (size_t qi = 0; qi < qs_.size(); ++qi)
    if (fvol_at(qi)[v].met) comps += uf.find(nt + static_cast<int>(qi)) == nt + static_cast<int>(qi);
  // chi(A) - chi(A n B) = nv - ne + F; chi(B) = facets - edge pieces + vertices inside.
  const int chi = a.nv - a.ne + nt + nf - ne + nvv;
  if (comps != 1 || chi != 2)
    j_.violation(3, 3, "cell-meets-volume-not-in-a-ball", volume_name(v), {p},
                 "the Voronoi cell of vertex " + std::to_string(p) + " meets " + volume_name(v) +
                     " in a region whose boundary has " + std::to_string(comps) + " component(s) and Euler characteristic " +
                     std::to_string(chi) + ", not a 2-sphere");
}

// The elements the cell of p meets besides those judge_cell found: corners
// in it, curves through it, patches its Voronoi edges cross, volumes of its
// Voronoi vertices; then what meeting a curve or a patch implies.
void CellJudge::cell_p2_elements(int p, std::vector<Elem>& met) const {
  for (auto it = std::lower_bound(corner_cells_.begin(), corner_cells_.end(), std::pair<int, int>{p, -1});
       it != corner_cells_.end() && it->first == p; ++it)
    met.push_back({0, it->second});
  if (const auto cc = rs_.cell_curves.find(p); cc != rs_.cell_curves.end())
    for (int c : cc->second) met.push_back({1, c});
  for (int f : cell_edges_of_p_)
    for (int h = 0; h < x_.count(f); ++h) met.push_back({2, in_.tri_patch[x_.tri(f, h)]});
  for (int k = d_.star_off[p]; k < d_.star_off[p + 1]; ++k)
    if (x_.cell_volume[d_.star[k]] >= 0) met.push_back({3, x_.cell_volume[d_.star[k]]});
  for (size_t a = 0, n = met.size(); a < n; ++a)
    if (met[a].first == 1)
      for (int pa : j_.ctx.inc.curve_patches[met[a].second]) met.push_back({2, pa});
  for (size_t a = 0, n = met.size(); a < n; ++a)
    if (met[a].first == 2)
      for (int vol : psc_.patches[met[a].second].volumes)
        if (vol >= 0) met.push_back({3, vol});
}

void CellJudge::judge_cell(int p) {
  star(p);
  for (size_t qi = 0; qi < qs_.size(); ++qi) judge_facet(p, qi);
  std::vector<Elem> met;
  judge_cell_patches(p, met);
  for (int v = 0; v < nvol_; ++v) judge_cell_volume(p, v, met);
  cell_p2_elements(p, met);
  std::sort(met.begin(), met.end());
  met.erase(std::unique(met.begin(), met.end()), met.end());
  if (met.size() >= 2) cell_met_.push_back({p, std::move(met)});
}

void CellJudge::judge_cells_p2() {
  for (auto& [p, met] : cell_met_) j_.p2(3, std::move(met), {p}, "the Voronoi cell of vertex " + std::to_string(p));
  cell_met_.clear();
}

}  // namespace

FaceCounts judge_facets_and_cells(Judge& j, const PowerDiagram& d, const InputComplex& in, const Walks& w,
                                  const Crossings& x, const std::vector<Seg>& segs, const Restricted& rs) {
  CellJudge cj(j, d, in, w, x, segs, rs);
  for (int p = 0; p < static_cast<int>(d.sites.size()); ++p)
    if (d.present[p]) cj.judge_cell(p);
  cj.judge_cells_p2();
  return {cj.facets_checked};
}

}  // namespace delpsc::tbp
