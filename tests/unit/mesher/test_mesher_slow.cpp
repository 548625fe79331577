// The slow sweep (label slow): wedges of shrinking angle over a range of lambda.
#include <gtest/gtest.h>

#include <fstream>

#include "fixtures.h"
#include "mesh_checks.h"
#include "mesher/delpsc_mesher.h"
#include "psc/import_surface.h"
#include "psc/validate.h"

using namespace delpsc;
using namespace delpsc::testing;

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size() && i < 10; ++i) s += v[i] + "\n";
  if (v.size() > 10) s += "... " + std::to_string(v.size()) + " in all\n";
  return s;
}

MeshResult run(const Psc& psc, double lambda_rel, bool surface_only) {
  const ValidationResult vr = validate(psc);
  EXPECT_TRUE(vr.ok()) << psc.name << ": " << (vr.violations.empty() ? "" : vr.violations[0].message);
  MeshParameters p;
  p.lambda_rel = lambda_rel;
  p.surface_only = surface_only;
  p.max_vertices = 400000;
  p.time_limit_s = 120;
  return mesh_psc(psc, p);
}

void expect_t1_t2(const Psc& psc, const MeshResult& r) {
  EXPECT_EQ(r.status, MeshStatus::Ok) << r.message;
  EXPECT_EQ(join(check_curves(psc, r.mesh)), "") << psc.name;
  EXPECT_EQ(join(check_patches(psc, r.mesh)), "") << psc.name;
  if (!r.mesh.tets.empty()) {
    EXPECT_EQ(join(check_volumes(psc, r.mesh)), "") << psc.name;
  }
}

}  // namespace

// Termination and T1/T2 as the wedge angle shrinks and lambda varies.
TEST(MesherInputsSlow, WedgeSweep) {
  for (double deg : {30.0, 10.0, 5.0})
    for (double lr : {0.1, 0.05}) {
      const Psc psc = wedge(deg);
      const MeshResult r = run(psc, lr, true);
      SCOPED_TRACE(psc.name + " lambda_rel " + std::to_string(lr));
      expect_t1_t2(psc, r);
    }
}
