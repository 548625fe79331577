// The report as JSON (everything) and as a table (the gist, for stdout).
#include <cmath>
#include <iomanip>
#include <sstream>

#include "verify/verify.h"

namespace delpsc {

nlohmann::json report_to_json(const VerifyReport& report) {
  nlohmann::json j;
  j["passed"] = report.passed();
  j["status"] = check_status_name(report.verdict());
  j["labels_assigned_by_geometry"] = report.labels_assigned_by_geometry;
  j["notes"] = report.notes;
  j["setup_seconds"] = report.setup_seconds;
  j["checks"] = nlohmann::json::array();
  for (const auto& c : report.checks) {
    nlohmann::json cj;
    cj["name"] = c.name;
    cj["status"] = check_status_name(c.status);
    cj["total_findings"] = c.total_findings;
    cj["seconds"] = c.seconds;
    cj["findings"] = nlohmann::json::array();
    for (const auto& f : c.findings)
      cj["findings"].push_back({{"kind", f.kind}, {"element", f.element}, {"simplex", f.simplex}, {"message", f.message}});
    cj["figures"] = nlohmann::json::object();
    for (const auto& [k, v] : c.figures) {
      if (std::isfinite(v)) cj["figures"][k] = v;
      else cj["figures"][k] = nullptr;  // JSON has no NaN or infinity
    }
    cj["notes"] = c.notes;
    cj["undecided_reasons"] = c.undecided_reasons;
    cj["details"] = c.details;
    j["checks"].push_back(cj);
  }
  return j;
}

std::string report_to_table(const VerifyReport& report, int findings_per_check) {
  std::ostringstream s;
  for (const auto& n : report.notes) s << "note: " << n << "\n";
  s << std::left << std::setw(10) << "check" << std::setw(10) << "status" << std::setw(10) << "findings" << std::setw(9)
    << "seconds" << "figures\n";
  for (const auto& c : report.checks) {
    s << std::left << std::setw(10) << c.name << std::setw(10) << check_status_name(c.status) << std::setw(10)
      << c.total_findings << std::setw(9) << std::setprecision(3) << c.seconds;
    bool first = true;
    for (const auto& [k, v] : c.figures) {
      s << (first ? "" : ", ") << k << "=" << std::setprecision(4) << v;
      first = false;
    }
    s << "\n";
  }
  for (const auto& c : report.checks) {
    for (const auto& n : c.notes) s << "  " << c.name << " note: " << n << "\n";
    for (const auto& n : c.undecided_reasons) s << "  " << c.name << " undecided: " << n << "\n";
    int shown = 0;
    for (const auto& f : c.findings) {
      if (shown++ >= findings_per_check) break;
      s << "  " << c.name << ": [" << f.kind << "] " << f.element << ": " << f.message << "\n";
    }
    if (c.total_findings > shown) s << "  " << c.name << ": ... " << (c.total_findings - shown) << " more\n";
  }
  s << "setup (geometry, incidences, labels): " << std::setprecision(3) << report.setup_seconds << " s\n";
  switch (report.verdict()) {
    case CheckStatus::Pass: s << "verify: all requested checks passed\n"; break;
    case CheckStatus::Undecided: s << "verify: UNDECIDED (no finding, but not every decision could be taken)\n"; break;
    default: s << "verify: FAILED\n";
  }
  return s.str();
}

}  // namespace delpsc
