#include "certify/certificate.h"

#include "certify/sha256.h"
#include "psc/errors.h"
#include "psc/version.h"

namespace delpsc {
namespace {

using nlohmann::json;

// A check's record without its times: what must come out the same again.
json judged(const json& check) {
  json j = {{"name", check.value("name", "")},
            {"status", check.value("status", "")},
            {"total_findings", check.value("total_findings", 0)},
            {"figures", check.value("figures", json::object())}};
  for (auto it = j["figures"].begin(); it != j["figures"].end();)
    it = it.key().find("seconds") != std::string::npos ? j["figures"].erase(it) : std::next(it);
  return j;
}

json attempt_json(const CertifyAttempt& a) {
  return {{"lambda", a.lambda},
          {"zones", a.zones},
          {"vertices", a.vertices},
          {"mesh_status", a.mesh_status},
          {"verdict", a.verdict},
          {"mesh_seconds", a.mesh_seconds},
          {"verify_seconds", a.verify_seconds},
          {"failing", a.failing}};
}

void require_format(const json& certificate) {
  if (!certificate.is_object() || certificate.value("format", "") != kCertificateFormat || !certificate.contains("checks") ||
      !certificate["checks"].is_array())
    throw InputError("certificate-format", "certificate",
                     std::string("not a delpsc certificate (\"format\": \"") + kCertificateFormat +
                         "\" with a \"checks\" array)");
}

}  // namespace

json make_certificate(const std::string& input_path, const std::string& mesh_path, const json& parameters,
                      const CertifyResult& result) {
  json checks = json::array();
  const json report = report_to_json(result.report);
  for (const json& c : report.value("checks", json::array())) {
    json j = judged(c);
    j["seconds"] = c.value("seconds", 0.0);
    if (c.contains("undecided_reasons")) j["undecided_reasons"] = c["undecided_reasons"];
    checks.push_back(j);
  }
  json attempts = json::array();
  for (const CertifyAttempt& a : result.attempts) attempts.push_back(attempt_json(a));
  json zones = json::array();
  for (const SizeZone& z : result.zones) zones.push_back({{"centre", z.centre}, {"radius", z.radius}, {"lambda", z.lambda}});
  return {{"format", kCertificateFormat},
          {"version", 1},
          {"delpsc", delpsc_version()},
          {"certified", result.certified},
          {"verdict", result.attempts.empty() ? "none" : result.attempts.back().verdict},
          {"input", {{"path", input_path}, {"sha256", sha256_file(input_path)}}},
          {"mesh", {{"path", mesh_path}, {"sha256", sha256_file(mesh_path)}}},
          {"parameters", parameters},
          {"lambda", result.attempts.empty() ? 0.0 : result.attempts.back().lambda},
          {"refinements", result.attempts.empty() ? 0 : static_cast<int>(result.attempts.size()) - 1},
          {"zones", zones},
          {"attempts", attempts},
          {"checks", checks},
          {"message", result.message}};
}

std::vector<std::string> certificate_checks(const json& certificate) {
  require_format(certificate);
  std::vector<std::string> names;
  for (const json& c : certificate["checks"]) names.push_back(c.value("name", ""));
  return names;
}

std::vector<std::string> certificate_differences(const json& certificate, const std::string& input_path,
                                                 const std::string& mesh_path, const VerifyReport& fresh) {
  require_format(certificate);
  std::vector<std::string> diffs;
  for (const auto& [what, path] : {std::pair<std::string, std::string>{"input", input_path}, {"mesh", mesh_path}}) {
    const std::string recorded = certificate.value(what, json::object()).value("sha256", "");
    const std::string now = sha256_file(path);
    if (recorded != now) diffs.push_back(what + " " + path + ": sha256 " + now + ", the certificate says " + recorded);
  }
  const json now = report_to_json(fresh).value("checks", json::array());
  const json& then = certificate["checks"];
  if (now.size() != then.size()) diffs.push_back("the certificate judged " + std::to_string(then.size()) + " checks, now " +
                                                 std::to_string(now.size()));
  for (size_t i = 0; i < now.size() && i < then.size(); ++i) {
    const json a = judged(then[i]), b = judged(now[i]);
    const std::string name = a["name"].get<std::string>();
    if (a["name"] != b["name"]) diffs.push_back("check " + std::to_string(i) + " is " + b["name"].get<std::string>() + ", the certificate's " + name);
    else if (a["status"] != b["status"]) diffs.push_back(name + ": " + b["status"].get<std::string>() + ", the certificate says " + a["status"].get<std::string>());
    else if (a["total_findings"] != b["total_findings"]) diffs.push_back(name + ": " + b["total_findings"].dump() + " findings, the certificate says " + a["total_findings"].dump());
    else if (a["figures"].size() != b["figures"].size())
      diffs.push_back(name + ": " + std::to_string(b["figures"].size()) + " figures, the certificate has " +
                      std::to_string(a["figures"].size()));
    else
      for (const auto& [figure, value] : a["figures"].items())
        if (!b["figures"].contains(figure) || b["figures"][figure] != value)
          diffs.push_back(name + ": figure " + figure + " = " + b["figures"].value(figure, json()).dump() +
                          ", the certificate says " + value.dump());
  }
  return diffs;
}

}  // namespace delpsc
