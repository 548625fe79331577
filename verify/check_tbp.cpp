// Check `tbp`: the topological ball property (P1, P2 of the seed's section 6)
// of the weighted Voronoi diagram of the mesh's own vertices against the
// piecewise-linear input, and "the mesh is the restricted Delaunay complex of
// its vertices". The diagram is CGAL's Regular_triangulation_3 (Epick
// predicates, robust orthocenters); crossings with the input come from the
// AABB tree of InputGeometry (filtered predicates, double intersection points).
//
// What is decided, per Voronoi face F of dimension k and element of dimension j:
//  (1,2) a Voronoi edge meets a patch at most once;
//  (1,3) a Voronoi edge meets a volume in at most one segment;
//  (2,1) a Voronoi facet meets a curve at most once;
//  (2,2) a Voronoi facet meets a patch in at most one arc (counted by its
//        endpoints on the facet's edges and on the patch's boundary curves);
//  (3,1) a Voronoi cell meets a curve in at most one arc;
//  (3,2) a Voronoi cell meets a patch in a region bounded by one loop;
//  P2    every face meets a unique lowest-dimensional element and otherwise
//        only elements having it on their boundary.
// Not decided (noted in the report): closed loops that meet no Voronoi edge
// and no curve, a handle inside one cell (one loop, yet not a disk), and
// (2,3), (3,3) beyond what their boundaries show.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Robust_weighted_circumcenter_filtered_traits_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "verify/context.h"
#include "verify/simplices.h"

namespace delpsc {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Gt = CGAL::Robust_weighted_circumcenter_filtered_traits_3<K>;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, Gt, CGAL::Regular_triangulation_vertex_base_3<Gt>>;
using Cb = CGAL::Regular_triangulation_cell_base_3<Gt>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Rt = CGAL::Regular_triangulation_3<Gt, Tds>;
using WP = Rt::Weighted_point;
using BP = Rt::Bare_point;
using VH = Rt::Vertex_handle;

Point3 pl(const BP& p) { return {p.x(), p.y(), p.z()}; }

// Element of the PSC: (dimension, id).
using Elem = std::pair<int, int>;

std::string elem_name(const Elem& e) { return element_name(static_cast<Stratum>(e.first), e.second); }

// Closure incidences: does `low` lie on the boundary (closure) of `high`?
struct Closure {
  const Psc& psc;
  const Incidences& inc;
  std::vector<std::set<int>> volume_corners, volume_curves;
  Closure(const Psc& p, const Incidences& i) : psc(p), inc(i) {
    volume_corners.resize(p.volumes.size());
    volume_curves.resize(p.volumes.size());
    for (size_t v = 0; v < p.volumes.size(); ++v)
      for (int pa : i.volume_patches[v]) {
        volume_corners[v].insert(i.patch_corners[pa].begin(), i.patch_corners[pa].end());
        volume_curves[v].insert(i.patch_touching_curves[pa].begin(), i.patch_touching_curves[pa].end());
      }
  }
  static bool has(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }
  bool contains(const Elem& high, const Elem& low) const {
    if (high == low) return true;
    if (low.first >= high.first) return false;
    if (low.first == 0) {
      if (high.first == 1) return inc.curve_corners[high.second][0] == low.second || inc.curve_corners[high.second][1] == low.second;
      if (high.first == 2) return has(inc.patch_corners[high.second], low.second);
      return volume_corners[high.second].count(low.second) > 0;
    }
    if (low.first == 1) {
      if (high.first == 2) return has(inc.patch_touching_curves[high.second], low.second);
      return volume_curves[high.second].count(low.second) > 0;
    }
    return has(inc.volume_patches[high.second], low.second);
  }
};

struct Tally {
  std::map<std::string, int> by_kj;  // "k1_j2" -> violations
  void add(int k, int j) { by_kj["violations_k" + std::to_string(k) + "_j" + std::to_string(j)]++; }
};

}  // namespace

CheckResult check_tbp(const VerifyContext& ctx) { return run_tbp(ctx, nullptr); }

CheckResult run_tbp(const VerifyContext& ctx, RestrictedSets* out) {
  CheckResult r;
  const auto& m = ctx.mesh;
  const auto& psc = ctx.psc;
  const auto& g = ctx.geometry;
  if (!m.has_weights) {
    r.status = CheckStatus::NotApplicable;
    r.notes.push_back("not applicable: the mesh carries no weights (a Medit file), so its weighted Voronoi diagram "
                      "cannot be rebuilt");
    return r;
  }
  const Closure closure(psc, ctx.inc);
  Tally tally;

  // The weighted Delaunay triangulation of every mesh point.
  Rt rt;
  {
    std::vector<std::pair<WP, int>> pts;
    for (size_t i = 0; i < m.points.size(); ++i) {
      const double w = m.weights[i];
      pts.push_back({WP(BP(m.points[i][0], m.points[i][1], m.points[i][2]), w * w), static_cast<int>(i)});
    }
    rt.insert(pts.begin(), pts.end());
  }
  if (rt.dimension() < 3) {
    add_finding(r, ctx, "degenerate-vertex-set", "mesh", {},
                "the mesh's points span dimension " + std::to_string(rt.dimension()) + ": no Voronoi diagram to judge");
    return r;
  }
  std::vector<char> present(m.points.size(), 0);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) present[v->info()] = 1;
  {
    std::vector<char> used(m.points.size(), 0);
    for (const auto& e : m.edges) for (int v : e.v) used[v] = 1;
    for (const auto& t : m.triangles) for (int v : t.v) used[v] = 1;
    for (const auto& t : m.tets) for (int v : t.v) used[v] = 1;
    for (size_t v = 0; v < used.size(); ++v)
      if (used[v] && !present[v])
        add_finding(r, ctx, "hidden-vertex", "mesh", {static_cast<int>(v)},
                    "vertex " + std::to_string(v) + " has an empty Voronoi cell (hidden by the weights of others)");
  }

  // Voronoi vertices: the volume holding each finite cell's orthocenter.
  std::map<Rt::Cell_handle, int> cell_volume;
  std::map<std::array<int, 4>, int> restricted_tets;  // sorted tet -> volume
  for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c) {
    const int vol = psc.volumes.empty() ? -1 : g.volume_containing(pl(rt.dual(c)));
    cell_volume[c] = vol;
    if (vol >= 0)
      restricted_tets[sorted_key(std::array<int, 4>{c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(),
                                                     c->vertex(3)->info()})] = vol;
  }
  auto volume_of_cell = [&](Rt::Cell_handle c) {
    if (rt.is_infinite(c)) return -1;
    return cell_volume.at(c);
  };

  // Boundary graph of each Vp ∩ sigma, for (3,2): nodes are the crossings
  // of Voronoi edges with patches, of curves with Voronoi facets, corners and
  // closed curves' starting points; arcs join them along facets and curves.
  int next_node = static_cast<int>(psc.corners.size());  // corner k is node k
  std::vector<Point3> node_pos;                           // where each node lies
  for (int k : psc.corners) node_pos.push_back(psc.vertices[k]);
  std::map<std::array<int, 3>, std::vector<std::pair<int, int>>> facet_hit_nodes;  // -> (patch, node)
  std::map<std::pair<std::array<int, 2>, int>, std::vector<int>> crossing_nodes;  // ((u,v), curve) -> nodes
  struct Run { int curve, owner, from, to; };
  std::vector<Run> curve_runs;

  // Voronoi edges: crossings with patches, per Delaunay triangle.
  std::map<std::array<int, 3>, std::vector<std::pair<int, int>>> facet_patch_hits;  // -> (patch, count)
  std::vector<std::set<std::array<int, 3>>> restricted_tris(psc.patches.size());
  long edges_checked = 0;
  for (auto f = rt.finite_facets_begin(); f != rt.finite_facets_end(); ++f) {
    const auto c = f->first;
    const int i = f->second;
    std::array<int, 3> key{};
    for (int j = 0, k = 0; j < 4; ++j)
      if (j != i) key[k++] = c->vertex(j)->info();
    key = sorted_key(key);
    const CGAL::Object d = rt.dual(*f);
    std::vector<PatchHit> hits;
    if (const K::Segment_3* s = CGAL::object_cast<K::Segment_3>(&d)) {
      hits = g.segment_hits(pl(s->source()), pl(s->target()));
    } else if (const K::Ray_3* ray = CGAL::object_cast<K::Ray_3>(&d)) {
      const auto dir = ray->to_vector();
      hits = g.ray_hits(pl(ray->source()), {dir.x(), dir.y(), dir.z()});
    }
    ++edges_checked;
    std::map<int, int> per_patch;
    for (const auto& h : hits) {
      per_patch[h.patch]++;
      facet_hit_nodes[key].push_back({h.patch, next_node++});
      node_pos.push_back(h.x);
    }
    std::vector<Elem> met;
    for (const auto& [p, n] : per_patch) {
      restricted_tris[p].insert(key);
      met.push_back({2, p});
      if (n > 1) {
        tally.add(1, 2);
        add_finding(r, ctx, "edge-meets-patch-more-than-once", patch_name(p), {key.begin(), key.end()},
                    "the Voronoi edge dual to triangle " + simplex_text(key) + " meets " + patch_name(p) + " " +
                        std::to_string(n) + " times");
      }
    }
    if (!per_patch.empty()) facet_patch_hits[key] = {per_patch.begin(), per_patch.end()};
    // (1,3): pieces of the edge inside each volume, from its ends and its boundary crossings.
    const Rt::Cell_handle nb = c->neighbor(i);
    const int end_a = volume_of_cell(c), end_b = volume_of_cell(nb);
    for (size_t v = 0; v < psc.volumes.size(); ++v) {
      std::vector<double> ts;
      for (const auto& h : hits) {
        const auto& sides = psc.patches[h.patch].volumes;
        if ((sides[0] == static_cast<int>(v)) != (sides[1] == static_cast<int>(v))) ts.push_back(h.t);
      }
      std::sort(ts.begin(), ts.end());
      ts.erase(std::unique(ts.begin(), ts.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }), ts.end());
      const int ends = (end_a == static_cast<int>(v)) + (end_b == static_cast<int>(v));
      const int pieces = (ends + static_cast<int>(ts.size()) + 1) / 2;
      if (pieces > 0) met.push_back({3, static_cast<int>(v)});
      if (pieces > 1) {
        tally.add(1, 3);
        add_finding(r, ctx, "edge-meets-volume-in-several-pieces", volume_name(static_cast<int>(v)), {key.begin(), key.end()},
                    "the Voronoi edge dual to triangle " + simplex_text(key) + " meets " + volume_name(static_cast<int>(v)) +
                        " in " + std::to_string(pieces) + " pieces");
      }
    }
    // P2 for the edge: at most one patch, and volumes only next to it.
    std::sort(met.begin(), met.end());
    if (!met.empty()) {
      const int low = met.front().first;
      bool ok = met.size() < 2 || met[1].first > low;
      for (size_t a = 1; a < met.size() && ok; ++a) ok = closure.contains(met[a], met.front());
      if (!ok) {
        tally.add(1, -1);
        std::string names;
        for (const auto& e : met) names += (names.empty() ? "" : ", ") + elem_name(e);
        add_finding(r, ctx, "face-meets-non-incident-elements", elem_name(met.front()), {key.begin(), key.end()},
                    "the Voronoi edge dual to triangle " + simplex_text(key) + " meets " + names +
                        ": no unique lowest element incident to the others (P2)");
      }
    }
  }

  // Curves: walk each polyline through the power diagram, cell to cell.
  std::map<std::pair<std::array<int, 2>, int>, int> facet_curve_crossings;  // ((u,v), curve) -> count
  std::vector<std::set<std::array<int, 2>>> restricted_edges(psc.curves.size());
  std::map<int, std::set<int>> cell_curves;  // vertex -> curves its cell meets
  auto power = [](VH v, const Point3& x) {
    const auto& p = v->point().point();
    const double dx = x[0] - p.x(), dy = x[1] - p.y(), dz = x[2] - p.z();
    return dx * dx + dy * dy + dz * dz - v->point().weight();
  };
  int walk_stalls = 0;
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    const Curve& curve = psc.curves[c];
    const int n = static_cast<int>(curve.vertices.size());
    if (n == 0) continue;
    const Point3& start = psc.vertices[curve.vertices[0]];
    VH cur = rt.nearest_power_vertex(BP(start[0], start[1], start[2]));
    std::vector<int> seq{cur->info()};
    const auto ends = ctx.inc.curve_corners[c];
    const bool open = !curve.closed && ends[0] >= 0;
    const int start_node = open ? ends[0] : next_node++;
    if (!open) node_pos.push_back(start);
    const int end_node = open ? ends[1] : start_node;
    int run_from = start_node;
    for (int s = 0; s < curve.edge_count(); ++s) {
      const Point3& a = psc.vertices[curve.vertices[s]];
      const Point3& b = psc.vertices[curve.vertices[(s + 1) % n]];
      double t = 0;
      for (int guard = 0;; ++guard) {
        if (guard > 100000) {
          ++walk_stalls;
          break;
        }
        std::vector<VH> adj;
        rt.finite_adjacent_vertices(cur, std::back_inserter(adj));
        VH next;
        double best = 1.0;
        for (VH u : adj) {
          // The power difference is affine along the segment: A + B t.
          const double A = power(u, a) - power(cur, a);
          const double B = (power(u, b) - power(cur, b)) - A;
          if (B >= 0) continue;
          const double ts = -A / B;
          if (ts > t && ts < best) best = ts, next = u;
        }
        if (next == VH()) break;
        const auto key = edge_key(cur->info(), next->info());
        facet_curve_crossings[{key, static_cast<int>(c)}]++;
        const int node = next_node++;
        node_pos.push_back({a[0] + best * (b[0] - a[0]), a[1] + best * (b[1] - a[1]), a[2] + best * (b[2] - a[2])});
        crossing_nodes[{key, static_cast<int>(c)}].push_back(node);
        curve_runs.push_back({static_cast<int>(c), cur->info(), run_from, node});
        run_from = node;
        restricted_edges[c].insert(key);
        cur = next;
        t = best;
        seq.push_back(cur->info());
      }
    }
    curve_runs.push_back({static_cast<int>(c), cur->info(), run_from, end_node});
    // Runs of each owner along the curve: the arcs of its cell on the curve.
    std::vector<int> runs;
    for (size_t i = 0; i < seq.size(); ++i)
      if (i == 0 || seq[i] != seq[i - 1]) runs.push_back(seq[i]);
    if (curve.closed && runs.size() > 1 && runs.front() == runs.back()) runs.pop_back();
    std::map<int, int> arcs;
    for (int v : runs) arcs[v]++;
    for (const auto& [v, k] : arcs) {
      cell_curves[v].insert(static_cast<int>(c));
      if (k > 1) {
        tally.add(3, 1);
        add_finding(r, ctx, "cell-meets-curve-in-several-arcs", curve_name(static_cast<int>(c)), {v},
                    "the Voronoi cell of vertex " + std::to_string(v) + " meets " + curve_name(static_cast<int>(c)) + " in " +
                        std::to_string(k) + " arcs");
      }
    }
  }
  for (const auto& [kc, k] : facet_curve_crossings)
    if (k > 1) {
      tally.add(2, 1);
      add_finding(r, ctx, "facet-meets-curve-more-than-once", curve_name(kc.second), {kc.first[0], kc.first[1]},
                  "the Voronoi facet dual to edge " + simplex_text(kc.first) + " meets " + curve_name(kc.second) + " " +
                      std::to_string(k) + " times");
    }

  // Voronoi facets: arcs on patches (by endpoints) and P2.
  struct LoopGraph {
    std::vector<int> nodes;
    std::vector<std::array<int, 2>> arcs;
  };
  std::map<std::pair<int, int>, LoopGraph> loop_graphs;  // (vertex, patch)
  std::map<std::array<int, 2>, std::vector<int>> edge_curves;
  for (const auto& [kc, k] : facet_curve_crossings) edge_curves[kc.first].push_back(kc.second);
  long facets_checked = 0;
  for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
    const auto key = edge_key(e->first->vertex(e->second)->info(), e->first->vertex(e->third)->info());
    std::map<int, int> endpoints;  // patch -> arc endpoints on this facet
    std::map<int, std::vector<int>> endpoint_nodes;  // patch -> those endpoints' nodes
    std::set<int> vols;
    auto fc = rt.incident_facets(*e), done = fc;
    do {
      if (!rt.is_infinite(*fc)) {
        std::array<int, 3> fk{};
        for (int j = 0, k = 0; j < 4; ++j)
          if (j != fc->second) fk[k++] = fc->first->vertex(j)->info();
        const auto it = facet_patch_hits.find(sorted_key(fk));
        if (it != facet_patch_hits.end())
          for (const auto& [p, cnt] : it->second) endpoints[p] += cnt;
        const auto hn = facet_hit_nodes.find(sorted_key(fk));
        if (hn != facet_hit_nodes.end())
          for (const auto& [p, node] : hn->second) endpoint_nodes[p].push_back(node);
      }
      const int cv = volume_of_cell(fc->first);
      if (cv >= 0) vols.insert(cv);
      ++fc;
    } while (fc != done);
    std::vector<Elem> met;
    const auto ec = edge_curves.find(key);
    if (ec != edge_curves.end())
      for (int c : ec->second) {
        met.push_back({1, c});
        for (int p : ctx.inc.curve_patches[c])
          if (Closure::has(ctx.inc.patch_curves[p], c)) {
            endpoints[p] += facet_curve_crossings[{key, c}];
            for (int node : crossing_nodes[{key, c}]) endpoint_nodes[p].push_back(node);
          }
      }
    ++facets_checked;
    // The facet's arcs on each patch bound the cells of both its vertices.
    for (const auto& [p, nodes] : endpoint_nodes)
      for (int owner : key) {
        auto& gr = loop_graphs[{owner, p}];
        gr.nodes.insert(gr.nodes.end(), nodes.begin(), nodes.end());
        // Two endpoints make one arc; more (a (2,2) violation) are paired
        // nearest first, as arcs of one sheet of the patch end close together.
        std::vector<int> left = nodes;
        while (left.size() >= 2) {
          size_t bi = 0, bj = 1;
          double bd = std::numeric_limits<double>::infinity();
          for (size_t i = 0; i < left.size(); ++i)
            for (size_t j = i + 1; j < left.size(); ++j) {
              const Point3& x = node_pos[left[i]];
              const Point3& y = node_pos[left[j]];
              const double d = std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]);
              if (d < bd) bd = d, bi = i, bj = j;
            }
          gr.arcs.push_back({left[bi], left[bj]});
          left.erase(left.begin() + static_cast<long>(bj));
          left.erase(left.begin() + static_cast<long>(bi));
        }
      }
    for (const auto& [p, k] : endpoints) {
      if (k == 0) continue;
      met.push_back({2, p});
      for (int v : psc.patches[p].volumes)
        if (v >= 0) vols.insert(v);
      if (k > 2) {
        tally.add(2, 2);
        add_finding(r, ctx, "facet-meets-patch-in-several-arcs", patch_name(p), {key[0], key[1]},
                    "the Voronoi facet dual to edge " + simplex_text(key) + " meets " + patch_name(p) + " in " +
                        std::to_string((k + 1) / 2) + " arcs");
      }
    }
    for (int v : vols) met.push_back({3, v});
    std::sort(met.begin(), met.end());
    met.erase(std::unique(met.begin(), met.end()), met.end());
    if (met.size() > 1) {
      bool ok = met[1].first > met[0].first;
      for (size_t a = 1; a < met.size() && ok; ++a) ok = closure.contains(met[a], met[0]);
      if (!ok) {
        tally.add(2, -1);
        std::string names;
        for (const auto& x : met) names += (names.empty() ? "" : ", ") + elem_name(x);
        add_finding(r, ctx, "face-meets-non-incident-elements", elem_name(met[0]), {key[0], key[1]},
                    "the Voronoi facet dual to edge " + simplex_text(key) + " meets " + names +
                        ": no unique lowest element incident to the others (P2)");
      }
    }
  }

  // (3,2): Vp ∩ sigma is a disk only if its boundary is one loop. Curve arcs
  // inside Vp join the graph of every patch the curve bounds.
  for (const auto& run : curve_runs)
    for (int p : ctx.inc.curve_patches[run.curve])
      if (Closure::has(ctx.inc.patch_curves[p], run.curve)) {
        auto& gr = loop_graphs[{run.owner, p}];
        gr.nodes.push_back(run.from);
        gr.nodes.push_back(run.to);
        gr.arcs.push_back({run.from, run.to});
      }
  for (auto& [vp, gr] : loop_graphs) {
    std::sort(gr.nodes.begin(), gr.nodes.end());
    gr.nodes.erase(std::unique(gr.nodes.begin(), gr.nodes.end()), gr.nodes.end());
    auto idx = [&](int n) { return static_cast<int>(std::lower_bound(gr.nodes.begin(), gr.nodes.end(), n) - gr.nodes.begin()); };
    UnionFind uf(static_cast<int>(gr.nodes.size()));
    for (const auto& a : gr.arcs) uf.unite(idx(a[0]), idx(a[1]));
    int loops = 0;
    for (size_t i = 0; i < gr.nodes.size(); ++i) loops += uf.find(static_cast<int>(i)) == static_cast<int>(i);
    if (loops > 1) {
      tally.add(3, 2);
      add_finding(r, ctx, "cell-meets-patch-not-in-a-disk", patch_name(vp.second), {vp.first},
                  "the Voronoi cell of vertex " + std::to_string(vp.first) + " meets " + patch_name(vp.second) +
                      " in a region bounded by " + std::to_string(loops) + " loops, not a disk");
    }
  }

  // Voronoi cells: P2 from the corners, curves, patches and volumes they meet.
  std::map<int, std::vector<Elem>> cell_met;
  for (size_t k = 0; k < psc.corners.size(); ++k) {
    const Point3& q = psc.vertices[psc.corners[k]];
    cell_met[rt.nearest_power_vertex(BP(q[0], q[1], q[2]))->info()].push_back({0, static_cast<int>(k)});
  }
  for (const auto& [v, cs] : cell_curves)
    for (int c : cs) cell_met[v].push_back({1, c});
  for (const auto& [fk, hits] : facet_patch_hits)
    for (int v : fk)
      for (const auto& [p, cnt] : hits) cell_met[v].push_back({2, p});
  for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c) {
    const int vol = cell_volume.at(c);
    if (vol >= 0)
      for (int j = 0; j < 4; ++j) cell_met[c->vertex(j)->info()].push_back({3, vol});
  }
  for (auto& [v, met] : cell_met) {
    for (size_t a = 0, n = met.size(); a < n; ++a) {
      if (met[a].first == 1)
        for (int p : ctx.inc.curve_patches[met[a].second]) met.push_back({2, p});
    }
    for (size_t a = 0, n = met.size(); a < n; ++a)
      if (met[a].first == 2)
        for (int vol : psc.patches[met[a].second].volumes)
          if (vol >= 0) met.push_back({3, vol});
    std::sort(met.begin(), met.end());
    met.erase(std::unique(met.begin(), met.end()), met.end());
    if (met.size() < 2) continue;
    bool ok = met[1].first > met[0].first;
    for (size_t a = 1; a < met.size() && ok; ++a) ok = closure.contains(met[a], met[0]);
    if (!ok) {
      tally.add(3, -1);
      std::string names;
      for (const auto& x : met) names += (names.empty() ? "" : ", ") + elem_name(x);
      add_finding(r, ctx, "face-meets-non-incident-elements", elem_name(met[0]), {v},
                  "the Voronoi cell of vertex " + std::to_string(v) + " meets " + names +
                      ": no unique lowest element incident to the others (P2)");
    }
  }

  if (out) {
    out->curve_edges = restricted_edges;
    out->patch_triangles = restricted_tris;
    out->volume_tets.assign(psc.volumes.size(), {});
    for (const auto& [k, vol] : restricted_tets) out->volume_tets[vol].insert(k);
  }

  // The mesh against the restricted Delaunay complex of its own vertices.
  int rdc_mismatches = 0;
  auto compare = [&](const std::string& element, const char* what, const auto& mesh_set, const auto& restricted) {
    for (const auto& s : mesh_set)
      if (!restricted.count(s)) {
        ++rdc_mismatches;
        add_finding(r, ctx, std::string(what) + "-not-restricted", element, {s.begin(), s.end()},
                    std::string(what) + " " + simplex_text(s) + " of the mesh of " + element +
                        " is not in the restricted Delaunay complex of the mesh's vertices");
      }
    for (const auto& s : restricted)
      if (!mesh_set.count(s)) {
        ++rdc_mismatches;
        add_finding(r, ctx, std::string("restricted-") + what + "-missing", element, {s.begin(), s.end()},
                    "restricted " + std::string(what) + " " + simplex_text(s) + " of " + element + " is missing from the mesh");
      }
  };
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    std::set<std::array<int, 2>> mine;
    for (int e : ctx.curve_edges[c]) mine.insert(edge_key(m.edges[e].v[0], m.edges[e].v[1]));
    compare(curve_name(static_cast<int>(c)), "edge", mine, restricted_edges[c]);
  }
  for (size_t p = 0; p < psc.patches.size(); ++p) {
    std::set<std::array<int, 3>> mine;
    for (int t : ctx.patch_triangles[p]) mine.insert(sorted_key(m.triangles[t].v));
    compare(patch_name(static_cast<int>(p)), "triangle", mine, restricted_tris[p]);
  }
  for (size_t v = 0; v < psc.volumes.size(); ++v) {
    std::set<std::array<int, 4>> mine, theirs;
    for (int t : ctx.volume_tets[v]) mine.insert(sorted_key(m.tets[t].v));
    for (const auto& [k, vol] : restricted_tets)
      if (vol == static_cast<int>(v)) theirs.insert(k);
    compare(volume_name(static_cast<int>(v)), "tet", mine, theirs);
  }

  r.figures = {{"voronoi_edges", static_cast<double>(edges_checked)},
               {"voronoi_facets", static_cast<double>(facets_checked)},
               {"voronoi_cells", static_cast<double>(rt.number_of_vertices())},
               {"restricted_delaunay_mismatches", static_cast<double>(rdc_mismatches)}};
  for (const auto& [k, v] : tally.by_kj) {
    std::string name = k;
    const auto pos = name.find("_j-1");
    if (pos != std::string::npos) name = name.substr(0, pos) + "_p2";
    r.figures.push_back({name, static_cast<double>(v)});
  }
  if (walk_stalls > 0) r.notes.push_back(std::to_string(walk_stalls) + " curve walks stopped at their step budget");
  r.notes.push_back("decided: (1,2) (1,3) (2,1) (2,2) (3,1) (3,2) and P2; (2,2) counts arc endpoints and (3,2) counts "
                    "boundary loops, so closed loops that meet no Voronoi edge and no curve, and handles inside one "
                    "cell, are not seen; (2,3) (3,3) are judged only through their boundaries");
  return r;
}

}  // namespace delpsc
