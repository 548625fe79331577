// Independent checkers of a stratified mesh against its PSC (issue 4).
// Everything is recomputed from the two inputs; nothing the mesher said is
// trusted. Plain types only: CGAL and PHAT stay inside the .cpp files.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "psc/psc.h"
#include "psc/stratified_mesh.h"

namespace delpsc {

// A check is a proof checker: Pass only when every decision it took was
// decided. Fail when it found a violation (a finding), Undecided when it found
// none but could not decide something (a reason), NotApplicable when it does
// not apply to this mesh. Fail wins over Undecided.
enum class CheckStatus { Pass, Fail, NotApplicable, Undecided };
const char* check_status_name(CheckStatus status);  // "pass", "fail", "n/a", "undecided"

// One offending element or simplex. `kind` is a stable id that tests and
// scripts match on (e.g. "edge-in-three-triangles"); `element` the input
// element ("patch:3") or "mesh"; `simplex` the mesh vertex indices involved.
struct Finding {
  std::string kind;
  std::string element;
  std::vector<int> simplex;
  std::string message;
};

struct CheckResult {
  std::string name;  // "vertices", "manifold", "boundary", "topology", "tbp", "quality"
  CheckStatus status = CheckStatus::Pass;
  std::vector<Finding> findings;  // the first VerifyOptions::max_findings of them
  int total_findings = 0;         // all of them; a failing check has at least one
  // Named figures in a fixed order (counts, extremes, distances).
  std::vector<std::pair<std::string, double>> figures;
  std::vector<std::string> notes;  // what was not applicable or approximated, and why
  // What the check could not decide (every reason makes a finding-free check Undecided).
  std::vector<std::string> undecided_reasons;
  nlohmann::json details = nlohmann::json::object();  // per-element tables, histograms
  double seconds = 0;  // wall time of this check

  // Number of findings of this kind (optionally on this element) among the listed ones.
  int count(const std::string& kind, const std::string& element = "") const;
  // The figure's value, or NaN when absent.
  double figure(const std::string& name) const;
};

struct QualityThresholds {
  // 0 disables a threshold; quality then only reports figures and passes.
  double max_radius_edge = 0;         // tetrahedra
  double min_dihedral_deg = 0;        // tetrahedra
  double min_triangle_angle_deg = 0;  // patch triangles
  double max_hausdorff_rel = 0;       // relative to the PSC's bounding-box diagonal
};

struct VerifyOptions {
  // Checks to run, by name; empty means all of them in the order of all_check_names().
  std::vector<std::string> checks;
  // A vertex lies on an element when within this fraction of the PSC's
  // bounding-box diagonal of its input geometry.
  double tolerance_rel = 1e-6;
  int max_findings = 50;  // per check; the rest are counted only
  QualityThresholds quality;
};

struct VerifyReport {
  std::vector<CheckResult> checks;
  // Whole-run remarks, e.g. that labels were assigned by geometry.
  std::vector<std::string> notes;
  bool labels_assigned_by_geometry = false;
  // Wall time of the preparation (input geometry, incidences, label assignment).
  double setup_seconds = 0;
  // Fail when a check failed, else Undecided when one is undecided, else Pass
  // (n/a checks count as passed).
  CheckStatus verdict() const;
  bool passed() const { return verdict() == CheckStatus::Pass; }
  const CheckResult* find(const std::string& name) const;  // nullptr when not run
};

// "vertices", "manifold", "boundary", "topology", "tbp", "quality".
const std::vector<std::string>& all_check_names();

// Runs the requested checks. Preconditions: psc passed validate(). Throws
// InputError when options name an unknown check, when a mesh cell uses a
// vertex index out of range, or when a trusted label names an element the
// PSC does not have. A mesh with labels_trusted = false (a foreign Medit
// file) has its cells assigned to elements by geometry first, and the report
// says so; without weights `tbp` is reported as not applicable. Never stops
// at the first failure.
VerifyReport verify_mesh(const Psc& psc, const StratifiedMesh& mesh,
                         const VerifyOptions& options = {});

// The restricted Delaunay complex Del S|D of the weighted points (weights are
// ball radii) with respect to the PSC, as a stratified mesh: the edges whose
// Voronoi facet meets each curve, the triangles whose Voronoi edge meets each
// patch, the tetrahedra whose Voronoi vertex lies in each volume, and a corner
// cell at every point within tolerance of a corner. A reference for tests and
// for judging samples; it is not the mesher. Throws InputError when
// points and weights differ in length.
StratifiedMesh restricted_delaunay_complex(const Psc& psc, const std::vector<Point3>& points,
                                           const std::vector<double>& weights, const VerifyOptions& options = {});

// The full report as JSON (every finding listed, figures, notes, details).
nlohmann::json report_to_json(const VerifyReport& report);

// A human-readable table: one line per check, then the first findings.
std::string report_to_table(const VerifyReport& report, int findings_per_check = 10);

}  // namespace delpsc
