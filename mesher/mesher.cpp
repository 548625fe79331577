// DelPSC's pipeline: protection, Mesh2Complex, Mesh3Complex (repairing the
// surface when an orthocenter changed it), output; the budgets and progress.
#include <algorithm>
#include <cmath>

#include "mesher/detail/mesher.h"
#include "psc/errors.h"

namespace delpsc {
namespace mesher {

// Rounds of surface points for slivers flat on the surface: each round's
// points may leave a few new ones; two rounds take nearly all.
constexpr int kSurfaceSliverRounds = 3;
constexpr int kVolumeRounds = 8;
constexpr int kSliverRounds = 2;

Mesher::Mesher(const Psc& psc, const MeshParameters& params)
    : psc_(psc),
      params_(params),
      start_(Clock::now()),
      inc_(derive_incidences(psc)),
      domain_(psc, inc_),
      ball_topology_(psc) {
  box_ = bounding_box(psc.vertices);
  diag_ = box_.diagonal();
  const MeshCriteria& c = params.criteria;
  lambda_ = c.lambda > 0 ? c.lambda : c.lambda_rel * diag_;
  result_.stats.lambda = lambda_;
  // 1e-10: the intervals of well-shaped cells are far narrower; on
  // fandisk about one orthocenter in three then goes exact.
  ortho_tolerance_ = 1e-10;
  mid_ = {0.5 * (box_.min[0] + box_.max[0]), 0.5 * (box_.min[1] + box_.max[1]), 0.5 * (box_.min[2] + box_.max[2])};
  // Voronoi edges near the surface are about lambda long.
  domain_.build_grid(lambda_);
  apexes_ = find_apexes(psc, inc_);
  build_vertex_traits();
}

// The Disk Condition's traits of the points on each element.
void Mesher::build_vertex_traits() {
  corner_traits_.resize(psc_.corners.size());
  for (size_t k = 0; k < psc_.corners.size(); ++k) {
    VertexTraits& t = corner_traits_[k];
    t.on_d1 = true;
    t.patches = inc_.corner_patches[k];
    for (int s : t.patches)
      for (int cv : inc_.patch_curves[s])
        if (inc_.curve_corners[cv][0] == static_cast<int>(k) || inc_.curve_corners[cv][1] == static_cast<int>(k)) {
          t.boundary_patches.push_back(s);
          break;
        }
  }
  curve_traits_.resize(psc_.curves.size());
  for (size_t c = 0; c < psc_.curves.size(); ++c) {
    VertexTraits& t = curve_traits_[c];
    t.on_d1 = true;
    t.patches = inc_.curve_patches[c];
    for (int s : t.patches)
      if (std::binary_search(inc_.patch_curves[s].begin(), inc_.patch_curves[s].end(), static_cast<int>(c)))
        t.boundary_patches.push_back(s);
  }
  patch_traits_.resize(psc_.patches.size());
  for (size_t p = 0; p < psc_.patches.size(); ++p) patch_traits_[p].patches = {static_cast<int>(p)};
}

bool Mesher::out_of_budget() {
  if (!budget_message_.empty()) return true;
  const MeshBudgets& b = params_.budgets;
  if (static_cast<long>(records_.size()) >= b.max_vertices) {
    budget_message_ = "vertex budget of " + std::to_string(b.max_vertices) + " reached";
    return true;
  }
  if ((++ticks_ & 63) == 0) {
    const double t = seconds();
    if (t > b.time_limit_s) {
      budget_message_ = "time budget of " + std::to_string(b.time_limit_s) + " s reached";
      return true;
    }
    if (params_.progress && t - last_progress_ > 0.25) {
      last_progress_ = t;
      params_.progress(MeshProgress{phase_, static_cast<long>(records_.size()), t});
    }
  }
  return false;
}

// Mesh3Complex, and Mesh2Complex again where an orthocenter changed the
// surface after all (then relabelled).
template <class Lap>
bool Mesher::volume(Lap& lap) {
  MeshStats& stats = result_.stats;
  bool ok = true;
  if (!labels_kept_) label_cells();
  // Rounds: encroached facets are refined during Mesh3Complex, so the
  // surface changes and is repaired between rounds until it stays.
  for (int round = 0; ok && round < kVolumeRounds; ++round) {
    bool changed = false;
    ok = mesh3(&changed);
    stats.seconds_volume += lap();
    if (!ok || !changed) break;
    ok = mesh2();
    stats.seconds_surface += lap();
    if (ok && !labels_kept_) label_cells();
  }
  return ok;
}

MeshResult Mesher::run() {
  auto t0 = Clock::now();
  MeshStats& stats = result_.stats;
  stats.seconds_setup = std::chrono::duration<double>(t0 - start_).count();
  auto lap = [&t0] {
    const auto t = Clock::now();
    const double s = std::chrono::duration<double>(t - t0).count();
    t0 = t;
    return s;
  };
  ProtectionOptions popt;
  popt.cap = params_.protection.cap_factor * lambda_;
  popt.floor = params_.protection.floor_rel * diag_;
  if (params_.protection.topology_at_placement) popt.topology = &ball_topology_;
  popt.normal_bound = params_.protection.normal_bound_deg * M_PI / 180;
  if (!params_.criteria.zones.empty())
    popt.cap_at = [this](const Point3& p) {
      return params_.protection.cap_factor * zone_lambda(params_.criteria.zones, p, lambda_);
    };
  protection_ = std::make_unique<Protection>(psc_, inc_, domain_, popt);
  bool ok = protection_->build();
  if (!ok) budget_message_ = protection_->message();
  rebuild({});
  stats.rebuilds = 0;
  stats.seconds_protection = lap();
  if (ok) {
    ok = mesh2();
    for (int round = 0; ok && round < 1000 && seed_empty_patches() > 0; ++round) ok = mesh2();
    stats.seconds_surface += lap();
    if (!params_.surface_only) ok = ok && volume(lap);
    // Slivers flat on the surface get surface points, then the surface and
    // the volume are refined again. Refinement, not exudation: --no-exude
    // keeps it (so a run without exudation has the same points and
    // surface), --sliver-bound 0 turns it off.
    const double bound = params_.criteria.sliver_bound;
    for (int round = 0; ok && !params_.surface_only && bound > 0 && round < kSurfaceSliverRounds; ++round) {
      const int n = refine_surface_slivers(bound);
      stats.seconds_surface_slivers += lap();
      if (n == 0) break;
      ++stats.surface_sliver_rounds;
      ok = mesh2();
      stats.seconds_surface += lap();
      ok = ok && volume(lap);
    }
  }
  // Exudation, then relocation of the points it did not pump and exudation
  // again. Each accepted pump or move raises the smallest angle of the
  // cells it replaces, so the smallest angle of the mesh never drops: this
  // order is never worse than exudation alone (relocation first can leave a
  // sliver exudation cannot undo, where exudation alone did better).
  const bool slivers = ok && !params_.surface_only;
  restricted_.stop_listing();  // no umbrella is asked from here on
  if (slivers && params_.exude) exude_slivers();
  const bool relocate = params_.relocate && params_.criteria.sliver_bound > 0;
  for (int round = 0; slivers && relocate && ok && round < kSliverRounds; ++round) {
    const long moves = stats.relocate_moves;
    relocate_slivers();
    ok = budget_message_.empty();
    if (stats.relocate_moves == moves) break;  // nothing moved: exudation would find what it left
    if (ok && params_.exude) exude_slivers();
  }
  // Steiner points where nothing could move; exudation then pumps them.
  if (slivers && ok && params_.steiner && params_.criteria.sliver_bound > 0) {
    const long points = stats.steiner_points;
    insert_steiner_points();
    ok = budget_message_.empty();
    if (ok && params_.exude && stats.steiner_points > points) exude_slivers();
  }
  // The labels from scratch once more: each change above labelled only the
  // cells it made (label_star()).
  if (slivers) label_cells();
  lap();
  phase_ = "output";
  if (!params_.surface_only && !ok) label_cells();
  output();
  stats.seconds_output = lap();
  stats.protecting_balls = static_cast<long>(protection_->balls().size());
  stats.exact_orthocenters = exact_orthocenters_;
  stats.ball_refinements = std::max(stats.ball_refinements, protection_->refinements());
  if (!budget_message_.empty()) {
    result_.status = MeshStatus::BudgetExhausted;
    result_.message = budget_message_;
  }
  return std::move(result_);
}

}  // namespace mesher

MeshResult mesh_psc(const Psc& psc, const MeshParameters& params) {
  const MeshCriteria& c = params.criteria;
  if (!(c.rho > 1) || !std::isfinite(c.rho))
    throw InputError("mesh-parameter", "rho", "rho must be a number greater than 1");
  if (!std::isfinite(c.lambda) || !std::isfinite(c.lambda_rel) || (c.lambda <= 0 && !(c.lambda_rel > 0)))
    throw InputError("mesh-parameter", "lambda", "lambda must be a positive finite number");
  for (size_t i = 0; i < c.zones.size(); ++i) {
    const SizeZone& z = c.zones[i];
    const bool finite = std::isfinite(z.centre[0]) && std::isfinite(z.centre[1]) && std::isfinite(z.centre[2]);
    if (!finite || !(z.radius > 0) || !std::isfinite(z.radius) || !(z.lambda > 0) || !std::isfinite(z.lambda))
      throw InputError("mesh-parameter", "zone " + std::to_string(i),
                       "a size zone needs a finite centre and a positive finite radius and lambda");
  }
  const double normals = params.protection.normal_bound_deg;
  if (!(normals >= 0 && normals <= 180))
    throw InputError("mesh-parameter", "ball_normal_deg", "the bound on normals in a ball must be 0 to 180 degrees");
  if (psc.vertices.empty())
    throw InputError("mesh-parameter", "file", "the PSC has no vertices");
  mesher::Mesher m(psc, params);
  return m.run();
}

}  // namespace delpsc
