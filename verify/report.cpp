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

namespace {

constexpr int kTableWidth = 100;  // columns of a table line
constexpr int kFiguresColumn = 39;  // where the figures start (after check, status, findings, seconds)

// The figures "name=value, ..." wrapped so no line passes kTableWidth; every
// continuation line is indented to the figures column.
std::string wrapped_figures(const CheckResult& c) {
  std::ostringstream out;
  int column = kFiguresColumn;
  bool first = true;
  for (const auto& [k, v] : c.figures) {
    std::ostringstream item;
    item << k << "=" << std::setprecision(4) << v;
    const std::string text = item.str() + ",";
    if (!first && column + 1 + static_cast<int>(text.size()) > kTableWidth) {
      out << "\n" << std::string(kFiguresColumn, ' ');
      column = kFiguresColumn;
    } else if (!first) {
      out << " ";
      ++column;
    }
    out << text;
    column += static_cast<int>(text.size());
    first = false;
  }
  std::string s = out.str();
  if (!s.empty()) s.pop_back();  // the last comma
  return s;
}

// text after `lead` spaces, broken at spaces into lines of at most
// kTableWidth columns, each continuation indented by `indent` spaces (a word
// longer than a line stays whole).
std::string wrapped(const std::string& text, int lead = 2, int indent = 4) {
  std::istringstream words(text);
  std::ostringstream out;
  out << std::string(lead, ' ');
  std::string word;
  int column = lead;
  while (words >> word) {
    const int len = static_cast<int>(word.size());
    if (column > indent && column + 1 + len > kTableWidth) {
      out << "\n" << std::string(indent, ' ');
      column = indent;
    } else if (column > lead) {
      out << " ";
      ++column;
    }
    out << word;
    column += len;
  }
  return out.str() + "\n";
}

}  // namespace

std::string report_to_table(const VerifyReport& report, int findings_per_check) {
  std::ostringstream s;
  for (const auto& n : report.notes) s << wrapped("note: " + n, 0);
  s << std::left << std::setw(10) << "check" << std::setw(10) << "status" << std::setw(10) << "findings" << std::setw(9)
    << "seconds" << "figures\n";
  for (const auto& c : report.checks) {
    s << std::left << std::setw(10) << c.name << std::setw(10) << check_status_name(c.status) << std::setw(10)
      << c.total_findings << std::setw(9) << std::setprecision(3) << c.seconds << wrapped_figures(c) << "\n";
  }
  for (const auto& c : report.checks) {
    for (const auto& n : c.notes) s << wrapped(c.name + " note: " + n);
    for (const auto& n : c.undecided_reasons) s << wrapped(c.name + " undecided: " + n);
    int shown = 0;
    for (const auto& f : c.findings) {
      if (shown++ >= findings_per_check) break;
      s << wrapped(c.name + ": [" + f.kind + "] " + f.element + ": " + f.message);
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
