// What the mesher's test files share: running DelPSC on a validated PSC with
// test budgets, and asserting T1/T2 through mesh_checks.h.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mesh_checks.h"
#include "mesher/delpsc_mesher.h"
#include "mesher/tet_quality.h"
#include "psc/validate.h"

namespace delpsc::testing {

// The smallest dihedral angle of the mesh's tetrahedra, in degrees (180 without any).
inline double min_dihedral(const StratifiedMesh& m) {
  double best = 180;
  for (const auto& t : m.tets)
    best = std::min(best, mesher::min_dihedral_deg(m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]],
                                                   m.points[t.v[3]]));
  return best;
}

// The protecting balls on curves of a mesh: vertex, curve and radius (the
// mesh's `weights` hold the radius).
struct CurveBall {
  size_t v;
  int curve;
  double radius;
};
inline std::vector<CurveBall> curve_balls(const StratifiedMesh& m) {
  std::vector<int> curve_of(m.points.size(), -1);
  for (const auto& e : m.edges)
    for (int v : e.v) curve_of[v] = e.curve;
  std::vector<CurveBall> out;
  for (size_t v = 0; v < m.points.size(); ++v)
    if (m.point_dimension[v] == 1 && m.weights[v] > 0 && curve_of[v] >= 0) out.push_back({v, curve_of[v], m.weights[v]});
  return out;
}

// The first ten failures, one a line, and how many there were.
inline std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size() && i < 10; ++i) s += v[i] + "\n";
  if (v.size() > 10) s += "... " + std::to_string(v.size()) + " in all\n";
  return s;
}

inline MeshResult run(const Psc& psc, double lambda_rel, bool surface_only) {
  const ValidationResult vr = validate(psc);
  EXPECT_TRUE(vr.ok()) << psc.name << ": " << (vr.violations.empty() ? "" : vr.violations[0].message);
  MeshParameters p;
  p.criteria.lambda_rel = lambda_rel;
  p.surface_only = surface_only;
  p.budgets.max_vertices = 400000;
  p.budgets.time_limit_s = 120;
  return mesh_psc(psc, p);
}

inline void expect_t1_t2(const Psc& psc, const MeshResult& r) {
  EXPECT_EQ(r.status, MeshStatus::Ok) << r.message;
  EXPECT_EQ(join(check_curves(psc, r.mesh)), "") << psc.name;
  EXPECT_EQ(join(check_patches(psc, r.mesh)), "") << psc.name;
  if (!r.mesh.tets.empty()) {
    EXPECT_EQ(join(check_volumes(psc, r.mesh)), "") << psc.name;
  }
}

}  // namespace delpsc::testing
