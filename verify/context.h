// What every check reads: the PSC, its incidences and geometry, and the mesh
// (relabelled by geometry when its labels are foreign), grouped by element.
#pragma once

#include <array>
#include <set>
#include <string>
#include <vector>

#include "psc/incidence.h"
#include "verify/input_geometry.h"
#include "verify/verify.h"

namespace delpsc {

struct VerifyContext {
  const Psc& psc;
  const StratifiedMesh& mesh;  // labels are this project's (or were assigned)
  const VerifyOptions& options;
  const Incidences& inc;
  const InputGeometry& geometry;
  double tol = 0;  // absolute: options.tolerance_rel * diagonal

  // Mesh cells (indices into mesh.edges / triangles / tets) per element.
  std::vector<std::vector<int>> curve_edges, patch_triangles, volume_tets;
  // Mesh vertex of each PSC corner (from the corner cells), -1 when absent.
  std::vector<int> corner_vertex;
  // Cells whose label is -1 (a foreign cell no element could claim).
  std::vector<int> unassigned_edges, unassigned_triangles, unassigned_tets;
  // The file's labels were foreign and assigned by geometry: another mesher's
  // triangles carry its own orientation, which the output contract does not bind.
  bool labels_foreign = false;
};

// Adds a finding to r (listing it while under the cap) and marks r failed.
// Throws std::logic_error when kind is not in the registry (finding_kinds.h).
void add_finding(CheckResult& r, const VerifyContext& ctx, std::string kind, std::string element,
                 std::vector<int> simplex, std::string message);

// Records that r could not decide something (reason names the pair, walk or
// tie); a check without findings then ends Undecided, never Pass.
void mark_undecided(CheckResult& r, std::string reason);

// The checks, one per file (check_*.cpp).
CheckResult check_vertices(const VerifyContext& ctx);
CheckResult check_manifold(const VerifyContext& ctx);
CheckResult check_boundary(const VerifyContext& ctx);
CheckResult check_topology(const VerifyContext& ctx);
CheckResult check_tbp(const VerifyContext& ctx);
CheckResult check_quality(const VerifyContext& ctx);

// The restricted Delaunay complex Del S|D found while judging tbp.
struct RestrictedSets {
  std::vector<std::set<std::array<int, 2>>> curve_edges;
  std::vector<std::set<std::array<int, 3>>> patch_triangles;
  std::vector<std::set<std::array<int, 4>>> volume_tets;
};
// check_tbp, also filling *out (when not null) with Del S|D.
CheckResult run_tbp(const VerifyContext& ctx, RestrictedSets* out);

// Assigns the cells of a foreign mesh to elements by geometry (assign_labels.cpp);
// appends to notes what it did.
StratifiedMesh assign_labels_by_geometry(const Psc& psc, const StratifiedMesh& mesh, const InputGeometry& geometry,
                                         double tol, std::vector<std::string>& notes);

inline std::string curve_name(int c) { return element_name(Stratum::Curve, c); }
inline std::string patch_name(int p) { return element_name(Stratum::Patch, p); }
inline std::string volume_name(int v) { return element_name(Stratum::Volume, v); }
inline std::string corner_name(int k) { return element_name(Stratum::Corner, k); }

}  // namespace delpsc
