// The JSON run report of `delpsc mesh` (no CGAL).
#include <fstream>
#include <map>
#include <string>

#include "mesher/delpsc_mesher.h"

namespace delpsc {

std::string status_name(MeshStatus status) {
  return status == MeshStatus::Ok ? "ok" : "budget_exhausted";
}

namespace {
// Peak resident set of this process (VmHWM), in MiB; -1 when unknown.
double peak_memory_mib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return -1;
}
}  // namespace

nlohmann::json mesh_report_json(const Psc& psc, const MeshParameters& params, const MeshResult& result) {
  using nlohmann::json;
  const StratifiedMesh& m = result.mesh;
  const MeshStats& s = result.stats;
  std::map<int, long> per_curve, per_patch, per_volume;
  for (const auto& e : m.edges) ++per_curve[e.curve];
  for (const auto& t : m.triangles) ++per_patch[t.patch];
  for (const auto& t : m.tets) ++per_volume[t.volume];
  auto named = [](Stratum st, const std::map<int, long>& counts) {
    json j = json::object();
    for (const auto& [id, n] : counts) j[element_name(st, id)] = n;
    return j;
  };
  long weighted = 0;
  for (double w : m.weights) weighted += w > 0;
  return json{
      {"format", "delpsc-mesh-report"},
      {"version", 1},
      {"input", psc.name},
      {"parameters",
       {{"lambda", s.lambda},
        {"lambda_rel", params.criteria.lambda > 0 ? json(nullptr) : json(params.criteria.lambda_rel)},
        {"rho", params.criteria.rho},
        {"surface_only", params.surface_only},
        {"relocate", params.relocate},
        {"exude", params.exude},
        {"steiner", params.steiner},
        {"sliver_bound_deg", params.criteria.sliver_bound},
        {"facet_angle_deg", params.criteria.facet_angle},
        {"exude_time_share", params.budgets.exude_time_share},
        {"ball_cap_factor", params.protection.cap_factor},
        {"ball_floor_rel", params.protection.floor_rel},
        {"max_vertices", params.budgets.max_vertices},
        {"time_limit_s", params.budgets.time_limit_s}}},
      {"status", status_name(result.status)},
      {"message", result.message},
      {"counts",
       {{"points", m.points.size()},
        {"weighted_points", weighted},
        {"corners", m.corners.size()},
        {"edges", m.edges.size()},
        {"triangles", m.triangles.size()},
        {"tetrahedra", m.tets.size()},
        {"edges_per_curve", named(Stratum::Curve, per_curve)},
        {"triangles_per_patch", named(Stratum::Patch, per_patch)},
        {"tetrahedra_per_volume", named(Stratum::Volume, per_volume)}}},
      {"inserted",
       {{"disk", s.inserted_disk},
        {"size", s.inserted_size},
        {"tet", s.inserted_tet},
        {"skipped_tet", s.skipped_tet},
        {"encroached", s.inserted_encroached},
        {"ball_refinements", s.ball_refinements},
        {"rebuilds", s.rebuilds},
        {"dropped_points", s.dropped_points},
        {"exact_orthocenters", s.exact_orthocenters},
        {"protecting_balls", s.protecting_balls}}},
      {"relocation",
       {{"slivers", s.relocate_slivers},
        {"moves", s.relocate_moves},
        {"in_place", s.relocate_in_place},
        {"rejected", s.relocate_rejected},
        {"worse", s.relocate_worse},
        {"guessed_worse", s.relocate_guessed_worse},
        {"surface_changes", s.relocate_surface_changes}}},
      {"steiner",
       {{"slivers", s.steiner_slivers},
        {"points", s.steiner_points},
        {"rejected", s.steiner_rejected},
        {"worse", s.steiner_worse},
        {"surface_changes", s.steiner_surface_changes}}},
      {"exudation",
       {{"slivers", s.exude_slivers},
        {"remaining", s.exude_remaining},
        {"pumps", s.exude_pumps},
        {"rejected", s.exude_rejected},
        {"surface_changes", s.exude_surface_changes},
        {"timed_out", s.exude_timed_out != 0},
        {"surface_points", s.surface_sliver_points},
        {"surface_rounds", s.surface_sliver_rounds}}},
      {"seconds",
       {{"setup", s.seconds_setup},
        {"protection", s.seconds_protection},
        {"surface", s.seconds_surface},
        {"volume", s.seconds_volume},
        {"surface_slivers", s.seconds_surface_slivers},
        {"relocate", s.seconds_relocate},
        {"steiner", s.seconds_steiner},
        {"exude", s.seconds_exude},
        {"output", s.seconds_output},
        {"total", s.seconds_setup + s.seconds_protection + s.seconds_surface + s.seconds_volume + s.seconds_surface_slivers +
                       s.seconds_relocate + s.seconds_steiner + s.seconds_exude + s.seconds_output}}},
      {"peak_memory_mib", peak_memory_mib()}};
}

}  // namespace delpsc
