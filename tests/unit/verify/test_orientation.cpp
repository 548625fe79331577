// The orientation rule of the output contract (README; issue 11, item 5):
// every triangle of an orientable patch is oriented like its input
// triangles, and each volume's boundary is its patches' triangles with the
// side each patch names. A DelPSC .mesh with one triangle flipped, or with
// every triangle of one patch flipped, fails; two cubes sharing a face pass.
#include <gtest/gtest.h>

#include <cstdio>

#include "delpsc_cases.h"
#include "fixtures.h"
#include "generators/generators.h"
#include "mesher/delpsc_mesher.h"
#include "psc/mesh_io.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

using testing::describe;

VerifyReport judge(const testing::Case& c) {
  VerifyOptions o;
  o.checks = {"vertices", "manifold", "boundary", "topology"};
  o.max_findings = 100000;
  return verify_mesh(c.psc, c.mesh, o);
}

// Through a Medit file, as a user would hand it in.
testing::Case through_medit(testing::Case c, const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name + ".mesh";
  write_mesh(c.mesh, path);
  c.mesh = read_mesh(path);
  std::remove(path.c_str());
  return c;
}

std::vector<int> triangles_of(const StratifiedMesh& m, int p) {
  std::vector<int> out;
  for (size_t i = 0; i < m.triangles.size(); ++i)
    if (m.triangles[i].patch == p) out.push_back(static_cast<int>(i));
  return out;
}

TEST(Orientation, DelpscBoxPasses) {
  const auto c = through_medit(testing::delpsc_case("box", 0.1), "box");
  const auto r = judge(c);
  for (const auto& chk : r.checks) EXPECT_EQ(chk.status, CheckStatus::Pass) << chk.name << "\n" << describe(chk);
}

TEST(Orientation, OneFlippedTriangleFails) {
  auto c = testing::delpsc_case("box", 0.1);
  const int t = triangles_of(c.mesh, 2)[3];
  std::swap(c.mesh.triangles[t].v[1], c.mesh.triangles[t].v[2]);
  const auto r = judge(through_medit(c, "one-flipped"));
  const CheckResult& man = *r.find("manifold");
  const CheckResult& bd = *r.find("boundary");
  EXPECT_EQ(man.count("triangle-orientation-mismatch", "patch:2"), 1) << describe(man);
  EXPECT_EQ(man.total_findings, 1) << describe(man);
  EXPECT_EQ(bd.count("boundary-side-mismatch", "volume:0"), 1) << describe(bd);
  EXPECT_EQ(bd.total_findings, 1) << describe(bd);
  EXPECT_EQ(r.find("topology")->status, CheckStatus::Pass) << describe(*r.find("topology"));
}

TEST(Orientation, EveryTriangleOfOnePatchFlippedFails) {
  auto c = testing::delpsc_case("box", 0.1);
  const auto tris = triangles_of(c.mesh, 4);
  for (int t : tris) std::swap(c.mesh.triangles[t].v[0], c.mesh.triangles[t].v[1]);
  const auto r = judge(through_medit(c, "patch-flipped"));
  const CheckResult& man = *r.find("manifold");
  const CheckResult& bd = *r.find("boundary");
  EXPECT_EQ(man.count("triangle-orientation-mismatch", "patch:4"), static_cast<int>(tris.size())) << describe(man);
  EXPECT_EQ(bd.count("boundary-side-mismatch", "volume:0"), static_cast<int>(tris.size())) << describe(bd);
}

TEST(Orientation, TwoCubesSharingAFacePass) {
  testing::Case c;
  c.psc = generate_psc("multi-volume", 1, {{"volumes", 2}});
  int shared = 0;
  for (const auto& p : c.psc.patches) shared += p.volumes[0] >= 0 && p.volumes[1] >= 0;
  ASSERT_EQ(shared, 1);
  MeshParameters params;
  params.criteria.lambda_rel = 0.1;
  c.mesh = mesh_psc(c.psc, params).mesh;
  const auto r = judge(through_medit(c, "two-cubes"));
  for (const auto& chk : r.checks) EXPECT_EQ(chk.status, CheckStatus::Pass) << chk.name << "\n" << describe(chk);
  // And the shared face's triangles flipped fail from both sides.
  for (size_t p = 0; p < c.psc.patches.size(); ++p)
    if (c.psc.patches[p].volumes[0] >= 0 && c.psc.patches[p].volumes[1] >= 0)
      for (int t : triangles_of(c.mesh, static_cast<int>(p))) std::swap(c.mesh.triangles[t].v[1], c.mesh.triangles[t].v[2]);
  const auto flipped = judge(c);
  EXPECT_GT(flipped.find("boundary")->count("boundary-side-mismatch", "volume:0"), 0);
  EXPECT_GT(flipped.find("boundary")->count("boundary-side-mismatch", "volume:1"), 0);
}

}  // namespace
}  // namespace delpsc
