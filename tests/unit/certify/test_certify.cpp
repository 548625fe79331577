// delpsc mesh --certify: the refinement loop, the certificate, its re-check,
// and the command line around them.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "certify/certificate.h"
#include "certify/certify.h"
#include "certify/local_refinement.h"
#include "mesher/polyline.h"
#include "certify/sha256.h"
#include "psc/errors.h"
#include "psc/mesh_io.h"
#include "psc/psc_json.h"
#include "support/cube_fixture.h"
#include "support/run_command.h"

namespace delpsc {
namespace {

using testing::run_command;

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "certify-" + std::to_string(::getpid()) + "-" + name;
}

// FIPS 180-2's test vectors.
TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_bytes("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_bytes(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const std::string path = temp_path("abc.txt");
  std::ofstream(path) << "abc";
  EXPECT_EQ(sha256_file(path), sha256_bytes("abc"));
  EXPECT_THROW(sha256_file(path + ".missing"), std::exception);
}

CertifyOptions cube_options(double lambda_rel, int refinements) {
  CertifyOptions o;
  o.params.criteria.lambda_rel = lambda_rel;
  o.max_refinements = refinements;
  return o;
}

// The cube certifies; the certificate records both files' hashes and every
// check, and agrees with a fresh judgement of the same files.
TEST(Certify, CubeIsCertifiedAndTheCertificateAgrees) {
  const Psc cube = testing::unit_cube_psc();
  const std::string in = temp_path("cube.psc.json"), out = temp_path("cube.vtu");
  write_psc_json(cube, in);
  const CertifyResult r = certify_mesh(cube, out, cube_options(0.3, 2));
  ASSERT_TRUE(r.certified) << r.message;
  EXPECT_TRUE(r.message.empty());
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_EQ(r.attempts.back().verdict, "pass");
  const nlohmann::json cert = make_certificate(in, out, {{"lambda_rel", 0.3}}, r);
  EXPECT_EQ(cert["format"], kCertificateFormat);
  EXPECT_TRUE(cert["certified"].get<bool>());
  EXPECT_EQ(cert["input"]["sha256"], sha256_file(in));
  EXPECT_EQ(cert["mesh"]["sha256"], sha256_file(out));
  EXPECT_EQ(cert["checks"].size(), all_check_names().size());
  EXPECT_EQ(certificate_checks(cert), all_check_names());
  const VerifyReport fresh = verify_mesh(cube, read_mesh(out));
  EXPECT_TRUE(certificate_differences(cert, in, out, fresh).empty());
}

// Any difference is named: a changed mesh file (hash, and the figures of the
// checks that see it), a changed verdict, a certificate of other checks.
TEST(Certify, EveryDifferenceIsNamed) {
  const Psc cube = testing::unit_cube_psc();
  const std::string in = temp_path("cube2.psc.json"), out = temp_path("cube2.vtu");
  write_psc_json(cube, in);
  const CertifyResult r = certify_mesh(cube, out, cube_options(0.3, 0));
  ASSERT_TRUE(r.certified) << r.message;
  nlohmann::json cert = make_certificate(in, out, {}, r);

  StratifiedMesh changed = read_mesh(out);
  changed.tets.pop_back();
  write_mesh(changed, out);
  const auto diffs = certificate_differences(cert, in, out, verify_mesh(cube, changed));
  ASSERT_FALSE(diffs.empty());
  EXPECT_NE(diffs[0].find("mesh " + out + ": sha256"), std::string::npos) << diffs[0];
  bool named_a_check = false;
  for (const std::string& d : diffs) named_a_check |= d.rfind("quality", 0) == 0 || d.rfind("manifold", 0) == 0;
  EXPECT_TRUE(named_a_check) << "a removed tetrahedron changes what the checks see";

  nlohmann::json lying = cert;
  lying["checks"][0]["status"] = "fail";
  const auto verdict = certificate_differences(lying, in, out, verify_mesh(cube, read_mesh(out)));
  bool named = false;
  for (const std::string& d : verdict) named |= d.find("the certificate says fail") != std::string::npos;
  EXPECT_TRUE(named);
  EXPECT_THROW(certificate_checks(nlohmann::json{{"format", "other"}}), InputError);
}

// Not certified within the budget: the message names the failing check, its
// finding kind and the element. A threshold no mesh of the cube meets makes
// the quality check fail at every lambda.
TEST(Certify, NotCertifiedNamesTheFailures) {
  CertifyOptions o = cube_options(0.15, 1);
  o.refinement = Refinement::Halve;
  o.verify.quality.min_dihedral_deg = 89;
  const CertifyResult r = certify_mesh(testing::unit_cube_psc(), temp_path("cube3.vtu"), o);
  EXPECT_FALSE(r.certified);
  ASSERT_EQ(r.attempts.size(), 2u) << "one refinement: lambda halved once";
  EXPECT_DOUBLE_EQ(r.attempts[1].lambda, r.attempts[0].lambda / 2);
  EXPECT_GT(r.attempts[1].vertices, r.attempts[0].vertices);
  EXPECT_NE(r.message.find("not certified after 2 attempt(s)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("quality: dihedral-below-threshold on volume:0"), std::string::npos) << r.message;
}

bool in_zone(const SizeZone& z, const Point3& p) { return mesher::distance(z.centre, p) <= z.radius; }

VerifyReport failing(const std::string& check, const Finding& f) {
  VerifyReport r;
  CheckResult c;
  c.name = check;
  c.status = CheckStatus::Fail;
  c.findings = {f};
  c.total_findings = 1;
  r.checks = {c};
  return r;
}

// Where the zones go: around a finding's simplex (kZoneReach local lambdas
// beyond it, at half the local lambda), over the input element a finding
// without simplex names, over a volume only when nothing else fails, and
// nowhere for an undecided check (it names nothing to place).
TEST(LocalRefinement, ZonesGoWhereTheFindingsAre) {
  const Psc cube = testing::unit_cube_psc();
  StratifiedMesh mesh;
  mesh.points = {{0, 0, 0}, {0.1, 0, 0}, {0.9, 0.9, 0.9}};
  const std::vector<SizeZone> none;
  auto z = zones_around_failures(cube, failing("tbp", {"facet-meets-patch-in-a-loop", "patch:0", {0, 1}, ""}), mesh, 0.2, none);
  ASSERT_EQ(z.size(), 1u);
  EXPECT_DOUBLE_EQ(z[0].lambda, 0.1);
  EXPECT_NEAR(z[0].radius, 0.05 + kZoneReach * 0.2, 1e-12);
  EXPECT_TRUE(in_zone(z[0], mesh.points[0]) && in_zone(z[0], mesh.points[1]));
  EXPECT_FALSE(in_zone(z[0], mesh.points[2]));

  // Inside an earlier zone the local lambda is that zone's.
  const auto deeper = zones_around_failures(cube, failing("tbp", {"x", "patch:0", {0}, ""}), mesh, 0.2, z);
  ASSERT_EQ(deeper.size(), 1u);
  EXPECT_DOUBLE_EQ(deeper[0].lambda, 0.05);

  const auto patch = zones_around_failures(cube, failing("topology", {"betti-mismatch", "patch:0", {}, ""}), mesh, 0.2, none);
  ASSERT_EQ(patch.size(), 1u);
  for (const auto& t : cube.patches[0].triangles)
    for (int v : t) EXPECT_TRUE(in_zone(patch[0], cube.vertices[v])) << "the whole input patch";

  VerifyReport both = failing("topology", {"betti-mismatch", "volume:0", {}, ""});
  both.checks[0].findings.push_back({"betti-mismatch", "patch:0", {}, ""});
  EXPECT_EQ(zones_around_failures(cube, both, mesh, 0.2, none).size(), 1u) << "the patch only";
  const auto volume = zones_around_failures(cube, failing("topology", {"betti-mismatch", "volume:0", {}, ""}), mesh, 0.2, none);
  ASSERT_EQ(volume.size(), 1u);
  for (const Point3& p : cube.vertices) EXPECT_TRUE(in_zone(volume[0], p));

  VerifyReport unsure;
  CheckResult c;
  c.name = "tbp";
  c.status = CheckStatus::Undecided;
  c.undecided_reasons = {"degenerate"};
  unsure.checks = {c};
  EXPECT_TRUE(zones_around_failures(cube, unsure, mesh, 0.2, none).empty());
}

// A kept fuzz torus is not homeomorphic at lambda_rel 0.2; local refinement
// keeps lambda, adds zones, and certifies, and the certificate records the
// zones that reproduce the mesh.
TEST(Certify, LocalRefinementKeepsLambdaAndRecordsItsZones) {
  const std::string in =
      std::string(DELPSC_FIXTURES) + "/../../corpus/regression/fuzz-homeomorphic-torus-s1-961b5f.psc.json";
  const Psc torus = read_psc_json(in);
  const std::string out = temp_path("torus.vtu");
  CertifyOptions o;
  o.params.criteria.lambda_rel = 0.2;
  o.max_refinements = 3;
  const CertifyResult r = certify_mesh(torus, out, o);
  ASSERT_TRUE(r.certified) << r.message;
  ASSERT_GE(r.attempts.size(), 2u) << "the first attempt must fail for this test to mean anything";
  EXPECT_EQ(r.attempts.back().lambda, r.attempts.front().lambda);
  EXPECT_GT(r.attempts.back().zones, 0);
  EXPECT_EQ(r.zones.size(), static_cast<size_t>(r.attempts.back().zones));
  const nlohmann::json cert = make_certificate(in, out, {}, r);
  ASSERT_EQ(cert["zones"].size(), r.zones.size());
  EXPECT_EQ(cert["zones"][0]["lambda"].get<double>(), r.zones[0].lambda);

  MeshParameters again = o.params;
  again.criteria.lambda = r.attempts.back().lambda;
  again.criteria.zones = r.zones;
  EXPECT_EQ(mesh_psc(torus, again).mesh.points, read_mesh(out).points) << "lambda and zones reproduce the mesh";
}

// The command: exit 0 with OUT and OUT.certificate.json; verify
// --certificate passes on the delivered files and fails (exit 1) on a changed one.
TEST(CertifyCli, DeliversAndRechecks) {
  const std::string in = temp_path("cli-cube.psc.json"), out = temp_path("cli-cube.vtu");
  write_psc_json(testing::unit_cube_psc(), in);
  const std::string bin = DELPSC_BINARY;
  const auto made = run_command(bin + " mesh " + in + " -o " + out + " --lambda-rel 0.3 --certify");
  ASSERT_EQ(made.exit_code, 0) << made.out << made.err;
  EXPECT_NE(made.out.find("certified at lambda"), std::string::npos) << made.out;
  const auto ok = run_command(bin + " verify " + in + " " + out + " --certificate " + out + ".certificate.json");
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("matches"), std::string::npos) << ok.out;
  std::ofstream(in, std::ios::app) << "\n";  // the same PSC, another file: its hash differs
  const auto changed = run_command(bin + " verify " + in + " " + out + " --certificate " + out + ".certificate.json");
  EXPECT_EQ(changed.exit_code, 1) << changed.out << changed.err;
  EXPECT_NE(changed.out.find("certificate: differs: input"), std::string::npos) << changed.out;
  const auto bad = run_command(bin + " verify " + in + " " + out + " --certificate " + in);
  EXPECT_EQ(bad.exit_code, 2) << "a PSC file is not a certificate\n" << bad.err;
  EXPECT_NE(bad.err.find("not a delpsc certificate"), std::string::npos) << bad.err;
}

// The bench's delpsc-certify: `mesh --certify` timed whole, beside the
// plain mesh of the same case and size; the cube certifies at once, so both
// deliver the same mesh and the certificate lies next to it.
TEST(CertifyCli, BenchTimesTheCertificate) {
  const std::string dir = temp_path("bench");
  const std::string manifest = std::string(DELPSC_FIXTURES) + "/../../corpus/manifest.json";
  const auto r = run_command(std::string(DELPSC_BINARY) + " bench -o " + dir + " --manifest " + manifest + " --cad-dir " +
                             DELPSC_CGAL_DATA + " --cases cube --tools delpsc,delpsc-certify --lambda-rel 0.3 --repeats 1 --no-verify");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream in(dir + "/bench.json");
  const nlohmann::json bench = nlohmann::json::parse(in);
  ASSERT_EQ(bench["rows"].size(), 2u);
  const nlohmann::json &plain = bench["rows"][0], &certified = bench["rows"][1];
  EXPECT_EQ(certified["tool"], "delpsc-certify");
  EXPECT_EQ(certified["status"], "ok");
  EXPECT_EQ(certified["vertices"], plain["vertices"]);
  EXPECT_NE(certified["command"].get<std::string>().find("--certify"), std::string::npos);
  EXPECT_TRUE(std::ifstream(dir + "/cube/delpsc-certify-0.3.vtu.certificate.json").good());
}

}  // namespace
}  // namespace delpsc
