// Check `tbp`: the topological ball property (P1, P2 of the seed's section 6)
// of the weighted Voronoi diagram of the mesh's own vertices against the
// piecewise-linear input, and "the mesh is the restricted Delaunay complex of
// its vertices". The stages live in verify/tbp/ (see tbp.h); this file runs
// them and turns their counts into figures and verdicts.
#include <algorithm>

#include "verify/tbp/tbp.h"

namespace delpsc {
namespace {

using namespace tbp;

// The hidden vertices: used by the mesh, without a Voronoi cell.
void hidden_vertices(CheckResult& r, const VerifyContext& ctx, const PowerDiagram& d) {
  const auto& m = ctx.mesh;
  std::vector<char> used(m.points.size(), 0);
  for (const auto& e : m.edges) for (int v : e.v) used[v] = 1;
  for (const auto& t : m.triangles) for (int v : t.v) used[v] = 1;
  for (const auto& t : m.tets) for (int v : t.v) used[v] = 1;
  for (size_t v = 0; v < used.size(); ++v)
    if (used[v] && !d.present[v])
      add_finding(r, ctx, "hidden-vertex", "mesh", {static_cast<int>(v)},
                  "vertex " + std::to_string(v) + " has an empty Voronoi cell (hidden by the weights of others)");
}

// What the perturbation could not decide, or a walk could not finish; none
// of these happens on a valid input (see verify/README.md).
void undecided_reasons(CheckResult& r, const Walks& w, const Crossings& x, int undecided) {
  if (w.stalls > 0) mark_undecided(r, std::to_string(w.stalls) + " input-edge walks stopped at their step budget");
  if (w.ties > 0)
    mark_undecided(r, std::to_string(w.ties) + " walk steps met two bisectors that coincide (sites with parallel, "
                          "equal bisectors), which the perturbation does not separate");
  if (x.boundary_crossings > 0)
    mark_undecided(r, std::to_string(x.boundary_crossings) + " Voronoi edge/input triangle tests stayed zero under the "
                          "perturbation");
  if (x.label_conflicts > 0)
    mark_undecided(r, std::to_string(x.label_conflicts) + " Voronoi vertices were reached with two volume labels");
  if (x.unlabelled > 0)
    mark_undecided(r, std::to_string(x.unlabelled) + " Voronoi vertices were not reached from the rays");
  if (undecided > 0)
    mark_undecided(r, std::to_string(undecided) + " (face, element) pairs left undecided (figures undecided_kK_jJ): a "
                          "Voronoi facet's piece on an input triangle whose ends do not pair up, or a Voronoi edge whose "
                          "ends' volumes disagree with its crossings");
}

}  // namespace

CheckResult check_tbp(const VerifyContext& ctx) { return run_tbp(ctx, nullptr); }

CheckResult run_tbp(const VerifyContext& ctx, RestrictedSets* out) {
  CheckResult r;
  const auto& psc = ctx.psc;
  if (!ctx.mesh.has_weights) {
    r.status = CheckStatus::NotApplicable;
    r.notes.push_back("not applicable: the mesh carries no weights (a Medit file), so its weighted Voronoi diagram "
                      "cannot be rebuilt");
    return r;
  }
  const PowerDiagram d = build_power_diagram(ctx.mesh, psc.vertices);
  if (d.dimension < 3) {
    add_finding(r, ctx, "degenerate-vertex-set", "mesh", {},
                "the mesh's points span dimension " + std::to_string(d.dimension) + ": no Voronoi diagram to judge");
    return r;
  }
  hidden_vertices(r, ctx, d);
  const InputComplex in = build_input_complex(psc);
  const Walks w = walk_input_edges(psc, d, in);
  Crossings x = cross_voronoi_edges(ctx, d, in, w.cnode_base());
  label_voronoi_vertices(ctx, d, in, x);
  const std::vector<Seg> segs = facet_triangle_segments(d, in, w, x);

  const Closure closure(psc, ctx.inc);
  Judge j{r, ctx, closure, {}};
  Restricted rs;
  judge_voronoi_edges(j, d, in, x, rs);
  judge_curves(j, in, w, rs);
  const FaceCounts counts = judge_facets_and_cells(j, d, in, w, x, segs, rs);
  if (out) {
    out->curve_edges = rs.curve_edges;
    out->patch_triangles = rs.patch_triangles;
    out->volume_tets.assign(psc.volumes.size(), {});
    for (const auto& [k, vol] : rs.tets) out->volume_tets[vol].insert(k);
  }
  const int rdc_mismatches = compare_with_mesh(j, rs);

  r.figures = {{"voronoi_edges", static_cast<double>(d.edges.size())},
               {"voronoi_facets", static_cast<double>(counts.facets)},
               {"voronoi_cells", static_cast<double>(std::count(d.present.begin(), d.present.end(), 1))},
               {"restricted_delaunay_mismatches", static_cast<double>(rdc_mismatches)},
               {"input_edge_walks", static_cast<double>(in.edge_count())},
               {"facet_triangle_segments", static_cast<double>(segs.size())},
               {"perturbed_decisions", static_cast<double>(w.perturbed + x.perturbed)},
               {"walk_ties", static_cast<double>(w.ties)},
               {"boundary_crossings", static_cast<double>(x.boundary_crossings)},
               {"volume_label_conflicts", static_cast<double>(x.label_conflicts)},
               {"undecided_k2_j2", static_cast<double>(j.undecided_22)},
               {"undecided_k2_j3", static_cast<double>(j.undecided_23)},
               {"undecided_k3_j2", static_cast<double>(j.undecided_32)},
               {"undecided_k3_j3", static_cast<double>(j.undecided_33)}};
  for (const auto& [k, v] : j.violations) {
    std::string name = k;
    const auto pos = name.find("_j-1");
    if (pos != std::string::npos) name = name.substr(0, pos) + "_p2";
    r.figures.push_back({name, static_cast<double>(v)});
  }
  undecided_reasons(r, w, x, j.undecided_22 + j.undecided_23 + j.undecided_32 + j.undecided_33);
  r.notes.push_back("decided: (1,2) (1,3) (2,1) (2,2) (2,3) (3,1) (3,2) (3,3) and P2, on complexes built from exact "
                    "walks of every input edge through the power diagram and exact crossings of Voronoi edges with input "
                    "triangles; each Voronoi vertex's volume is walked in from the rays through those crossings. Degenerate "
                    "positions are decided for the input moved by (e, e^2, e^3), e -> 0+ (figure perturbed_decisions), "
                    "where the pairs with k + j < 3 are empty");
  return r;
}

}  // namespace delpsc
