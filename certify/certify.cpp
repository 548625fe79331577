#include "certify/certify.h"

#include <chrono>
#include <cmath>

#include "certify/local_refinement.h"
#include "psc/mesh_io.h"

namespace delpsc {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string finding_line(const CheckResult& check, const Finding& f) {
  std::string line = check.name + ": " + f.kind + " on " + f.element;
  if (!f.simplex.empty()) {
    line += " (vertices";
    for (int v : f.simplex) line += " " + std::to_string(v);
    line += ")";
  }
  return line;
}

// One round: mesh at lambda with the zones, write, read back (into
// `judged`), judge.
CertifyAttempt attempt(const Psc& psc, const std::string& output, const CertifyOptions& options, double lambda,
                       const std::vector<SizeZone>& zones, CertifyResult& result, StratifiedMesh& judged) {
  CertifyAttempt a;
  a.lambda = lambda;
  a.zones = static_cast<int>(zones.size());
  MeshParameters params = options.params;
  params.criteria.lambda = lambda;
  params.criteria.zones = zones;
  auto start = std::chrono::steady_clock::now();
  result.mesh = mesh_psc(psc, params);
  a.mesh_seconds = seconds_since(start);
  a.vertices = static_cast<long>(result.mesh.mesh.points.size());
  a.mesh_status = status_name(result.mesh.status);
  write_mesh(result.mesh.mesh, output);
  if (result.mesh.status != MeshStatus::Ok) {
    a.verdict = "not judged";
    a.failing.push_back("mesh: " + result.mesh.message);
    result.report = {};
    return a;
  }
  start = std::chrono::steady_clock::now();
  judged = read_mesh(output);
  result.report = verify_mesh(psc, judged, options.verify);
  a.verify_seconds = seconds_since(start);
  a.verdict = check_status_name(result.report.verdict());
  a.failing = failing_lines(result.report);
  return a;
}

}  // namespace

std::vector<std::string> failing_lines(const VerifyReport& report, int per_check) {
  std::vector<std::string> lines;
  for (const CheckResult& c : report.checks) {
    if (c.status == CheckStatus::Pass || c.status == CheckStatus::NotApplicable) continue;
    int shown = 0;
    for (const Finding& f : c.findings)
      if (shown++ < per_check) lines.push_back(finding_line(c, f));
    for (const std::string& why : c.undecided_reasons)
      if (shown++ < per_check) lines.push_back(c.name + ": undecided: " + why);
    if (c.total_findings > per_check) lines.push_back(c.name + ": ... " + std::to_string(c.total_findings) + " findings in all");
  }
  return lines;
}

const char* refinement_name(Refinement r) { return r == Refinement::Local ? "local" : "halve"; }

CertifyResult certify_mesh(const Psc& psc, const std::string& output, const CertifyOptions& options) {
  CertifyResult result;
  const MeshCriteria& c = options.params.criteria;
  double lambda = c.lambda > 0 ? c.lambda : c.lambda_rel * bounding_box(psc.vertices).diagonal();
  std::vector<SizeZone> zones = c.zones;
  for (int round = 0; round <= options.max_refinements; ++round) {
    StratifiedMesh judged;
    result.attempts.push_back(attempt(psc, output, options, lambda, zones, result, judged));
    result.zones = zones;
    const CertifyAttempt& a = result.attempts.back();
    if (options.on_attempt) options.on_attempt(a);
    if (a.verdict == "pass") {
      result.certified = true;
      return result;
    }
    // A budget that ran out at this lambda runs out sooner at half of it.
    if (a.mesh_status != "ok") break;
    std::vector<SizeZone> more;
    if (options.refinement == Refinement::Local) more = zones_around_failures(psc, result.report, judged, lambda, zones);
    if (more.empty()) lambda /= 2;
    zones.insert(zones.end(), more.begin(), more.end());
  }
  const CertifyAttempt& last = result.attempts.back();
  result.message = "not certified after " + std::to_string(result.attempts.size()) + " attempt(s), the last at lambda " +
                   std::to_string(last.lambda) + " (" + last.verdict + ")";
  for (const std::string& line : last.failing) result.message += "\n  " + line;
  return result;
}

}  // namespace delpsc
