// DelPSC (Cheng, Dey, Levine): Delaunay refinement of a piecewise smooth
// complex into the stratified mesh Skl_i S|sigma of every element (seed paper,
// section 4). Plain types only; CGAL stays inside mesher/*.cpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "psc/psc.h"
#include "psc/stratified_mesh.h"

namespace delpsc {

// What the mesher reports while it runs (about four times a second).
struct MeshProgress {
  std::string phase;  // "protection", "surface", "volume"
  long vertices = 0;
  double seconds = 0;  // since the start of the run
};

// A ball in which the size bound is at most `lambda` (local refinement).
struct SizeZone {
  Point3 centre{0, 0, 0};
  double radius = 0;
  double lambda = 0;
};

// The quality criteria of DelPSC(D, lambda, rho0). Lengths are in the
// input's units.
struct MeshCriteria {
  // Size bound lambda: triangles with size(t, sigma) > lambda are refined.
  // When lambda <= 0 it is lambda_rel times the input's bounding-box diagonal.
  double lambda = 0;
  double lambda_rel = 0.015;
  // Radius-edge bound rho0 (> 1) for tetrahedra (Mesh3Complex).
  double rho = 2.0;
  // Sliver exudation works on the tetrahedra whose smallest dihedral angle
  // is below this (degrees), the worst first.
  double sliver_bound = 15;
  // Surface triangle quality on request (0 = off): a restricted triangle
  // with an angle below this (degrees) is refined like one above lambda,
  // unless a vertex is weighted (at D1 the balls' spacing and the input's
  // angles rule). Bounds up to about 30 degrees end (Chew).
  double facet_angle = 0;
  // Local refinement: inside each zone the size bound (and the protecting
  // balls' cap with it) is at most the zone's lambda.
  std::vector<SizeZone> zones;
};

// How the protecting balls are sized (relative to lambda and the diagonal).
struct ProtectionSizing {
  // Protecting balls have radius at most cap_factor * lambda.
  double cap_factor = 0.6;
  // Ball refinement never shrinks a ball below floor_rel * diagonal;
  // needing to is reported as budget_exhausted.
  double floor_rel = 1e-5;
  // Protection property 3(b) when the balls are placed (not only through
  // ball refinement during Mesh2Complex).
  bool topology_at_placement = true;
  // Protection property 3(a) when the balls are placed (degrees, 0 = off):
  // the normals of each incident patch vary by at most this inside B(c, 2r)
  // (ball_normals.h). The paper's 2 omega, omega <= 0.076.
  double normal_bound_deg = 8.7;
};

// Budgets: running out is status budget_exhausted, never a hang.
struct MeshBudgets {
  long max_vertices = 2000000;
  double time_limit_s = 600;
  // Sliver exudation stops after this share of the time spent before it (a
  // safety net: its work is bounded anyway, and stopping on time makes the
  // output depend on the machine's speed; the report says when it happened).
  double exude_time_share = 10.0;
};

struct MeshParameters {
  MeshCriteria criteria;
  ProtectionSizing protection;
  MeshBudgets budgets;
  // Stop after Mesh2Complex: no tetrahedra in the output.
  bool surface_only = false;
  // Relocation of volume points of slivers (moves that keep the restricted
  // facets), before exudation.
  bool relocate = true;
  // Sliver exudation (weight pumping that keeps the restricted facets).
  bool exude = true;
  // Steiner volume points in the slivers relocation and exudation leave
  // (insertions that keep the restricted facets), then exudation again.
  bool steiner = true;
  // Optional progress callback (called from the meshing thread).
  std::function<void(const MeshProgress&)> progress;
};

enum class MeshStatus { Ok, BudgetExhausted };

struct MeshStats {
  double lambda = 0;           // the absolute size bound used
  long protecting_balls = 0;   // weighted points at the end
  long ball_refinements = 0;   // times balls were shrunk and re-covered
  long rebuilds = 0;           // triangulation rebuilds after ball refinement
  long inserted_disk = 0;      // points inserted for the Disk Condition
  long inserted_size = 0;      // points inserted for size(t, sigma) > lambda
  long inserted_tet = 0;       // tet orthocenters inserted (Mesh3Complex)
  long skipped_tet = 0;        // orthocenters skipped (near a ball, encroaching near a ball)
  long inserted_encroached = 0;  // surface points of facets a skinny tet's orthocenter encroached
  long dropped_points = 0;     // refinement points removed by ball refinement
  long exact_orthocenters = 0; // orthocenters computed exactly (intervals wider than a relative 1e-5)
  long relocate_slivers = 0;   // tets below the sliver bound when relocation began
  long relocate_moves = 0;     // volume points moved (moves kept)
  long relocate_in_place = 0;  // moves judged without moving (v's star stays), kept or refused
  long relocate_rejected = 0;  // moves undone or refused: a restricted facet would change
  long relocate_worse = 0;     // moves undone: the local minimum would not rise
  long relocate_guessed_worse = 0;  // moves not tried: the local triangulation said it would not rise
  long relocate_surface_changes = 0;  // in-place moves that changed a restricted facet after all (a bug if not 0)
  long steiner_slivers = 0;    // tets below the sliver bound when Steiner points began
  long steiner_points = 0;     // volume points inserted in slivers
  long steiner_rejected = 0;   // candidates refused: a restricted facet would change
  long steiner_worse = 0;      // candidates refused: the local minimum would not rise
  long steiner_surface_changes = 0;  // insertions that changed a restricted facet after all (a bug if not 0)
  long exude_slivers = 0;      // tets below the sliver bound when exudation began
  long exude_remaining = 0;    // and when it ended
  long exude_pumps = 0;        // weights pumped (moves made)
  long exude_rejected = 0;     // best moves refused: a restricted facet would change
  long exude_surface_changes = 0;  // moves that changed a restricted facet after all (a bug if not 0)
  long exude_timed_out = 0;    // 1: stopped by its time share (output then machine-dependent)
  long surface_sliver_points = 0;  // surface points inserted to unfold slivers flat on the surface
  long surface_sliver_rounds = 0;  // rounds of that (each followed by Mesh2Complex and Mesh3Complex)
  // seconds_setup: incidences and the AABB trees of the input.
  double seconds_setup = 0, seconds_protection = 0, seconds_surface = 0, seconds_volume = 0,
         seconds_surface_slivers = 0, seconds_relocate = 0, seconds_steiner = 0, seconds_exude = 0,
         seconds_output = 0;
};

struct MeshResult {
  StratifiedMesh mesh;
  MeshStatus status = MeshStatus::Ok;
  std::string message;  // which budget ran out, when status != Ok
  MeshStats stats;
};

// Runs DelPSC on a validated PSC (load_psc / require_valid passed).
// Deterministic: the same psc and parameters give the same mesh, bit for bit.
// Throws InputError when parameters are out of range (rho <= 1, lambda not
// finite); budgets are reported in the result, never thrown.
MeshResult mesh_psc(const Psc& psc, const MeshParameters& params);

// The JSON run report: parameters, status, counts per stratum, points
// inserted per rule, time per phase, peak memory (VmHWM of the process).
nlohmann::json mesh_report_json(const Psc& psc, const MeshParameters& params,
                                const MeshResult& result);

// "ok" or "budget_exhausted".
std::string status_name(MeshStatus status);

}  // namespace delpsc
