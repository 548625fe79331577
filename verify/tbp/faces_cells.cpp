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

// Union-find over node ids gathered from anywhere.
struct NodeGraph {
  std::vector<int> nodes;
  std::vector<std::array<int, 2>> arcs;
  void add(int a, int b) {
    nodes.push_back(a);
    nodes.push_back(b);
    arcs.push_back({a, b});
  }
  // Components among the nodes that arcs use.
  int components() {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    auto idx = [&](int n) { return static_cast<int>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin()); };
    UnionFind uf(static_cast<int>(nodes.size()));
    for (const auto& a : arcs) uf.unite(idx(a[0]), idx(a[1]));
    return uf.components(static_cast<int>(nodes.size()));
  }
};

// Vp n (a set of input triangles) as a 2-complex.
struct Piece {
  std::vector<int> tris;  // sorted
  int nv = 0, ne = 0, nb = 0, nc = 0, nseg = 0, components = 0, loops = 0;
  bool ok = true;
  std::vector<std::array<int, 2>> unions;  // local triangle pairs joined through an edge or vertex
  int chi() const { return nv + nb + nc - ne - nseg + static_cast<int>(tris.size()); }
};

// A Voronoi edge's pieces inside a volume, as arcs between nodes (Voronoi
// vertices and c-nodes on the volume's boundary); ok when its ends' volumes
// agree with its crossings.
struct EdgeInVolume {
  int volume;
  bool ok;
  std::vector<std::array<int, 2>> arcs;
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
    edges_in_volumes();
  }
  long facets_checked = 0;
  std::map<int, std::vector<Elem>> cell_met;

  void judge_cell(int p);

 private:
  void index_cells();
  void edges_in_volumes();
  const EdgeInVolume* edge_in_volume(int f, int v) const {
    for (const auto& ev : facet_volumes_[f])
      if (ev.volume == v) return &ev;
    return nullptr;
  }
  template <typename InGroup>
  Piece piece(int p, const InGroup& in_group) const;
  void star(int p);
  void judge_facet(int p, size_t qi);
  bool facet_meets_only_volume(int p, size_t qi, std::vector<Elem>& met);
  void judge_facet_patches(int p, int q, std::vector<Elem>& met);
  void judge_facet_volumes(int p, size_t qi, bool report, std::vector<Elem>& met);
  void judge_facet_p2(int p, int q, std::vector<Elem> met);
  void judge_cell_patches(int p);
  void judge_cell_volume(int p, int v);
  bool on_boundary_of(int t, int v) const { return in_.on_boundary_of(psc_, t, v); }
  std::pair<std::vector<Seg>::const_iterator, std::vector<Seg>::const_iterator> segs_of_edge(int p, int q) const;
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
  std::vector<std::vector<EdgeInVolume>> facet_volumes_;
  // The current cell's star: neighbours q (sorted), the Voronoi edges around
  // each facet (p, q), the Voronoi edges of the cell, per-facet volume state.
  std::vector<int> qs_;
  std::vector<std::vector<int>> around_;
  std::vector<int> cell_edges_of_p_;
  std::vector<FacetVol> fvol_;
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
  for (size_t f = 0; f < d_.edges.size(); ++f) {
    const EdgeHits& eh = x_.edges[f];
    for (size_t h = 0; h < eh.hits.size(); ++h)
      for (int p : d_.edges[f].key) {
        cell_tris_[p].push_back(eh.hits[h].first);
        cell_cnodes_[p].push_back({eh.hits[h].first, eh.cnode_first + static_cast<int>(h)});
      }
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

void CellJudge::edges_in_volumes() {
  facet_volumes_.resize(d_.edges.size());
  for (size_t f = 0; f < d_.edges.size(); ++f) {
    const VoronoiEdge& e = d_.edges[f];
    const EdgeHits& eh = x_.edges[f];
    for (int v = 0; v < nvol_; ++v) {
      const bool a_in = x_.cell_volume[e.c0] == v, b_in = x_.cell_volume[e.c1] == v;
      bool any = a_in || b_in;
      for (const auto& h : eh.hits) any = any || on_boundary_of(h.first, v);
      if (!any) continue;
      EdgeInVolume ev{v, true, {}};
      bool inside = a_in;
      int prev = x_.vnode(e.c0);
      for (size_t h = 0; h < eh.hits.size(); ++h) {
        if (!on_boundary_of(eh.hits[h].first, v)) continue;
        const int node = eh.cnode_first + static_cast<int>(h);
        if (inside) ev.arcs.push_back({prev, node});
        inside = !inside;
        prev = node;
      }
      if (inside != b_in) ev.ok = false;  // a degenerate position: the ends disagree with the crossings
      if (inside && b_in) ev.arcs.push_back({prev, x_.vnode(e.c1)});
      facet_volumes_[f].push_back(std::move(ev));
    }
  }
}

std::pair<std::vector<Seg>::const_iterator, std::vector<Seg>::const_iterator> CellJudge::segs_of_edge(int p, int q) const {
  const auto k = edge_key(p, q);
  auto lo = std::lower_bound(segs_.begin(), segs_.end(), k, [](const Seg& s, const std::array<int, 2>& x) {
    return s.p != x[0] ? s.p < x[0] : s.q < x[1];
  });
  auto hi = lo;
  while (hi != segs_.end() && hi->p == k[0] && hi->q == k[1]) ++hi;
  return {lo, hi};
}

template <typename InGroup>
Piece CellJudge::piece(int p, const InGroup& in_group) const {
  Piece pc;
  for (int t : cell_tris_[p])
    if (in_group(t)) pc.tris.push_back(t);
  if (pc.tris.empty()) return pc;
  auto local = [&](int t) { return static_cast<int>(std::lower_bound(pc.tris.begin(), pc.tris.end(), t) - pc.tris.begin()); };
  NodeGraph boundary;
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
  around_.assign(qs_.size(), {});
  cell_edges_of_p_.clear();
  for (int k = d_.star_off[p]; k < d_.star_off[p + 1]; ++k) {
    const int c = d_.star[k];
    const auto& cv = d_.cells[c];
    for (int iq = 0; iq < 4; ++iq) {
      if (cv[iq] == p) continue;
      cell_edges_of_p_.push_back(d_.edge_of(c, iq));
      for (int i = 0; i < 4; ++i)
        if (cv[i] != p && i != iq) around_[qindex(cv[iq])].push_back(d_.edge_of(c, i));
    }
  }
  for (auto& a : around_) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  std::sort(cell_edges_of_p_.begin(), cell_edges_of_p_.end());
  cell_edges_of_p_.erase(std::unique(cell_edges_of_p_.begin(), cell_edges_of_p_.end()), cell_edges_of_p_.end());
  fvol_.assign(qs_.size() * static_cast<size_t>(nvol_), FacetVol{});
}

// (2,2): the segments on each patch form one path.
void CellJudge::judge_facet_patches(int p, int q, std::vector<Elem>& met) {
  const auto key = edge_key(p, q);
  const auto [slo, shi] = segs_of_edge(p, q);
  std::map<int, std::vector<const Seg*>> by_patch;
  for (auto s = slo; s != shi; ++s) by_patch[in_.tri_patch[s->t]].push_back(&*s);
  for (const auto& [pa, ss] : by_patch) {
    met.push_back({2, pa});
    bool ok = true;
    NodeGraph gr;
    for (const Seg* s : ss)
      if (!s->ok) ok = false;
      else gr.add(s->n0, s->n1);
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
bool CellJudge::facet_meets_only_volume(int p, size_t qi, std::vector<Elem>& met) {
  const int q = qs_[qi];
  const auto [slo, shi] = segs_of_edge(p, q);
  bool meets_input = slo != shi;
  for (int f : around_[qi]) meets_input = meets_input || !x_.edges[f].hits.empty();
  if (meets_input) return false;
  int label = -2;
  bool bounded = true, uniform = true;
  for (int f : around_[qi])
    for (int cell : {d_.edges[f].c0, d_.edges[f].c1}) {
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
void CellJudge::judge_facet_volumes(int p, size_t qi, bool report, std::vector<Elem>& met) {
  const auto key = edge_key(p, qs_[qi]);
  const auto [slo, shi] = segs_of_edge(p, qs_[qi]);
  for (int v = 0; v < nvol_; ++v) {
    NodeGraph gr;
    bool ok = true;
    for (int f : around_[qi])
      if (const auto* ev = edge_in_volume(f, v)) {
        ok = ok && ev->ok;
        for (const auto& a : ev->arcs) gr.add(a[0], a[1]);
      }
    for (auto s = slo; s != shi; ++s)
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
  for (int f : around_[qindex(q)]) {
    for (int cell : {d_.edges[f].c0, d_.edges[f].c1})
      if (x_.cell_volume[cell] >= 0) vols.insert(x_.cell_volume[cell]);
    for (const auto& [pa, cnt] : rs_.edge_patch_hits[f]) met.push_back({2, pa});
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
  if (report) judge_facet_patches(p, q, met);
  if (facet_meets_only_volume(p, qi, met)) return;
  judge_facet_volumes(p, qi, report, met);
  if (report) judge_facet_p2(p, q, std::move(met));
}

// (3,2): Vp n sigma is a disk.
void CellJudge::judge_cell_patches(int p) {
  std::vector<int> patches_met;
  for (int t : cell_tris_[p]) patches_met.push_back(in_.tri_patch[t]);
  patches_met.erase(std::unique(patches_met.begin(), patches_met.end()), patches_met.end());  // tris sorted by patch
  for (int pa : patches_met) {
    cell_met[p].push_back({2, pa});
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
void CellJudge::judge_cell_volume(int p, int v) {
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
  cell_met[p].push_back({3, v});
  if (!decided) {
    ++j_.undecided_33;
    return;
  }
  int ne = 0;
  const int nt = static_cast<int>(a.tris.size());
  UnionFind uf(nt + static_cast<int>(qs_.size()));
  for (const auto& u : a.unions) uf.unite(u[0], u[1]);
  for (int f : cell_edges_of_p_) {
    const auto* ev = edge_in_volume(f, v);
    if (!ev || ev->arcs.empty()) continue;
    ne += static_cast<int>(ev->arcs.size());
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

void CellJudge::judge_cell(int p) {
  star(p);
  for (size_t qi = 0; qi < qs_.size(); ++qi) judge_facet(p, qi);
  judge_cell_patches(p);
  for (int v = 0; v < nvol_; ++v) judge_cell_volume(p, v);
}

// P2 of the cells: corners, curves, patches and volumes they meet.
void judge_cells_p2(Judge& j, const PowerDiagram& d, const Crossings& x, const Restricted& rs,
                    std::map<int, std::vector<Elem>>& cell_met) {
  for (const auto& [v, cs] : rs.cell_curves)
    for (int c : cs) cell_met[v].push_back({1, c});
  for (size_t f = 0; f < d.edges.size(); ++f)
    for (int v : d.edges[f].key)
      for (const auto& [p, cnt] : rs.edge_patch_hits[f]) cell_met[v].push_back({2, p});
  for (int c = 0; c < d.cell_count(); ++c) {
    const int vol = x.cell_volume[c];
    if (d.finite(c) && vol >= 0)
      for (int y : d.cells[c]) cell_met[y].push_back({3, vol});
  }
  for (auto& [v, met] : cell_met) {
    for (size_t a = 0, n = met.size(); a < n; ++a)
      if (met[a].first == 1)
        for (int p : j.ctx.inc.curve_patches[met[a].second]) met.push_back({2, p});
    for (size_t a = 0, n = met.size(); a < n; ++a)
      if (met[a].first == 2)
        for (int vol : j.ctx.psc.patches[met[a].second].volumes)
          if (vol >= 0) met.push_back({3, vol});
    j.p2(3, std::move(met), {v}, "the Voronoi cell of vertex " + std::to_string(v));
  }
}

}  // namespace

FaceCounts judge_facets_and_cells(Judge& j, const PowerDiagram& d, const InputComplex& in, const Walks& w,
                                  const Crossings& x, const std::vector<Seg>& segs, const Restricted& rs) {
  CellJudge cj(j, d, in, w, x, segs, rs);
  const auto& psc = j.ctx.psc;
  for (size_t k = 0; k < psc.corners.size(); ++k) cj.cell_met[w.corner_cells[k]].push_back({0, static_cast<int>(k)});
  for (int p = 0; p < static_cast<int>(d.sites.size()); ++p)
    if (d.present[p]) cj.judge_cell(p);
  judge_cells_p2(j, d, x, rs, cj.cell_met);
  return {cj.facets_checked};
}

}  // namespace delpsc::tbp
