// delpsc mesh --certify: the refinement loop, the certificate, its re-check,
// and the command line around them.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "certify/certificate.h"
#include "certify/certify.h"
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
  o.verify.quality.min_dihedral_deg = 89;
  const CertifyResult r = certify_mesh(testing::unit_cube_psc(), temp_path("cube3.vtu"), o);
  EXPECT_FALSE(r.certified);
  ASSERT_EQ(r.attempts.size(), 2u) << "one refinement: lambda halved once";
  EXPECT_DOUBLE_EQ(r.attempts[1].lambda, r.attempts[0].lambda / 2);
  EXPECT_GT(r.attempts[1].vertices, r.attempts[0].vertices);
  EXPECT_NE(r.message.find("not certified after 2 attempt(s)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("quality: dihedral-below-threshold on volume:0"), std::string::npos) << r.message;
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

}  // namespace
}  // namespace delpsc
