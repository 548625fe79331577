// tbp's restricted Delaunay complex against the independent oracle
// (verify/oracle) on the DelPSC mesh of every corpus case whose mesh has at
// most kMaxVertices vertices (issue 11, item 4). A
// disagreement names the simplex; pairs the oracle leaves undecided (a
// degenerate position) are counted, not compared. Each test prints one
// `oracle-corpus` line with its figures (verify/README.md sums them).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <ostream>

#include "generators/generators.h"
#include "mesher/delpsc_mesher.h"
#include "psc/import_surface.h"
#include "reports/manifest.h"
#include "verify/oracle/restricted_delaunay_oracle.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

constexpr long kMaxVertices = 5000;
const std::string kManifest = std::string(DELPSC_SOURCE_DIR) + "/corpus/manifest.json";

// One test per case and parameter set (ctest runs the coarsest of each case).
struct CaseRun {
  CorpusCase c;
  ParamSet p;
};

void PrintTo(const CaseRun& r, std::ostream* os) { *os << r.c.name << "/" << r.p.name; }

std::vector<CaseRun> runs() {
  std::vector<CaseRun> out;
  for (const auto& c : read_manifest(kManifest).cases)
    if (c.mesh_command.empty())  // another mesher's harness test, not DelPSC
      for (const auto& p : c.params) out.push_back({c, p});
  return out;
}

Psc load_case(const CorpusCase& c) {
  switch (c.source.kind) {
    case CaseSource::Kind::Generator: return generate_psc(c.source.family, c.source.seed, c.source.params);
    case CaseSource::Kind::Cad: return load_psc(std::string(DELPSC_CGAL_DATA) + "/" + c.source.path);
    case CaseSource::Kind::File: break;
  }
  const std::string dir = kManifest.substr(0, kManifest.rfind('/'));
  return load_psc(c.source.path[0] == '/' ? c.source.path : dir + "/" + c.source.path);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class OracleCorpus : public ::testing::TestWithParam<CaseRun> {};

TEST_P(OracleCorpus, TbpAgreesWithTheOracle) {
  const CaseRun& run = GetParam();
  const Psc psc = load_case(run.c);
  MeshParameters mp;
  mp.criteria.lambda_rel = run.p.lambda_rel;
  mp.criteria.rho = run.p.rho;
  mp.surface_only = run.p.surface_only;
  mp.budgets.max_vertices = kMaxVertices;
  mp.budgets.time_limit_s = 60;
  const MeshResult meshed = mesh_psc(psc, mp);
  const StratifiedMesh& mesh = meshed.mesh;
  if (meshed.status != MeshStatus::Ok || static_cast<long>(mesh.points.size()) > kMaxVertices)
    GTEST_SKIP() << "more than " << kMaxVertices << " vertices (" << meshed.message << ")";

  auto t0 = std::chrono::steady_clock::now();
  const OracleComplex oracle = restricted_delaunay_oracle(psc, mesh.points, mesh.weights);
  const double oracle_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const StratifiedMesh tbp = restricted_delaunay_complex(psc, mesh.points, mesh.weights);
  const double tbp_s = seconds_since(t0);
  const OracleComparison cmp = compare_with_oracle(oracle, tbp);
  // Also the mesh itself, for the record: DelPSC promises it is Del S|D.
  const OracleComparison with_mesh = compare_with_oracle(oracle, mesh);

  std::printf("oracle-corpus case=%s/%s vertices=%zu delaunay_simplices=%ld exact_tests=%ld compared=%ld agreed=%ld "
              "disagreed=%zu undecided=%zu skipped=%ld mesh_disagreed=%zu oracle_s=%.2f tbp_s=%.2f\n",
              run.c.name.c_str(), run.p.name.c_str(), mesh.points.size(),
              oracle.delaunay_edges + oracle.delaunay_triangles + oracle.delaunay_tets, oracle.exact_tests,
              cmp.compared, cmp.agreed, cmp.disagreements.size(), oracle.undecided.size(), cmp.skipped_undecided,
              with_mesh.disagreements.size(), oracle_s, tbp_s);
  std::string first;
  for (size_t i = 0; i < cmp.disagreements.size() && i < 20; ++i) first += cmp.disagreements[i].describe() + "\n";
  EXPECT_TRUE(cmp.agree()) << cmp.disagreements.size() << " disagreements of tbp with the oracle, first:\n" << first;
  EXPECT_GT(cmp.compared, 0);
}

std::string run_name(const ::testing::TestParamInfo<CaseRun>& info) {
  std::string s = info.param.c.name + "_" + info.param.p.name;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Corpus, OracleCorpus, ::testing::ValuesIn(runs()), run_name);

}  // namespace
}  // namespace delpsc
