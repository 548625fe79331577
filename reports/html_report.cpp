#include "reports/html_report.h"
#include "reports/html_escape.h"

#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "psc/atomic_file.h"
#include "reports/svg_plot.h"

namespace delpsc {
namespace {

using nlohmann::json;


std::string str(const json& j, const char* key, const std::string& fallback = "") {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : fallback;
}

// One colour per outcome, shared by the grid and the case pages.
std::string css_class(const std::string& status) {
  if (status == "pass" || status == "ok") return "pass";
  if (status == "fail" || status == "failed") return "fail";
  if (status == "crash" || status == "timeout" || status == "error") return "broken";
  if (status == "budget_exhausted") return "warn";
  if (status == "undecided") return "undecided";
  if (status == "xfail") return "xfail";
  return "na";
}

const char* const kStyle = R"(<style>
body{font-family:sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse;font-size:13px}
th,td{border:1px solid #bbb;padding:3px 7px;text-align:left}
th{background:#eee}
td.pass{background:#c8ecc8} td.fail{background:#f4b6b6} td.broken{background:#d9a0ff} td.undecided{background:#ffe08a} td.xfail{background:#dde8dd}
td.warn{background:#ffe08a} td.na{background:#f2f2f2;color:#888}
.figures{font-size:12px;color:#444} img{border:1px solid #ccc;margin:4px}
code{background:#f4f4f4;padding:1px 3px}
</style>)";

std::vector<std::string> check_columns(const json& cases) {
  // The checks in the order the checker lists them, then any others.
  const std::vector<std::string> order = {"vertices", "manifold", "boundary", "topology", "tbp", "quality"};
  std::set<std::string> seen;
  for (const json& c : cases)
    if (c.contains("checks"))
      for (const auto& [name, _] : c["checks"].items()) seen.insert(name);
  std::vector<std::string> cols;
  for (const std::string& n : order)
    if (seen.count(n)) cols.push_back(n);
  for (const std::string& n : seen)
    if (std::find(order.begin(), order.end(), n) == order.end()) cols.push_back(n);
  return cols;
}

// The quality figures a meshing person looks at first, as table cells:
// min and median dihedral, percent of tets whose smallest dihedral is below
// 5 and 10 degrees, max radius-edge, min triangle angle.
std::string quality_cells(const json& c) {
  const json f = c.contains("checks") && c["checks"].contains("quality")
                     ? c["checks"]["quality"].value("figures", json::object())
                     : json::object();
  std::ostringstream cells;
  auto cell = [&](const char* name, double scale, int digits) {
    cells << "<td>";
    if (f.contains(name) && f[name].is_number()) cells << std::fixed << std::setprecision(digits) << scale * f[name].get<double>();
    cells << "</td>";
  };
  cell("min_dihedral_deg", 1, 2);
  cell("median_dihedral_deg", 1, 1);
  cell("share_tets_below_5deg", 100, 2);
  cell("share_tets_below_10deg", 100, 2);
  cell("max_radius_edge", 1, 2);
  cell("min_triangle_angle_deg", 1, 1);
  return cells.str();
}

std::string case_page(const json& c) {
  std::ostringstream h;
  const std::string id = str(c, "id");
  h << "<!doctype html><html><head><meta charset=\"utf-8\"><title>" << html_escape(id) << "</title>" << kStyle
    << "</head><body>\n<p><a href=\"../index.html\">&larr; report</a></p>\n<h1>" << html_escape(id) << "</h1>\n"
    << "<p>verdict: <b>" << html_escape(str(c, "verdict")) << "</b>" << (c.contains("why") ? " &mdash; " + html_escape(str(c, "why")) : "")
    << "</p>\n<table><tr><th>source</th><td>" << html_escape(str(c, "source")) << "</td></tr>\n<tr><th>parameters</th><td><code>"
    << html_escape(c.value("params", json::object()).dump()) << "</code></td></tr>\n";
  if (c.contains("counts")) h << "<tr><th>counts</th><td><code>" << html_escape(c["counts"].dump()) << "</code></td></tr>\n";
  for (const char* step : {"mesh", "verify"})
    if (c.contains(step))
      h << "<tr><th>" << step << "</th><td>" << html_escape(str(c[step], "describe")) << ", " << c[step].value("seconds", 0.0)
        << " s, peak " << c[step].value("peak_rss_kb", 0L) / 1024 << " MiB<br><code>" << html_escape(str(c[step], "command"))
        << "</code>" << (c[step].contains("stderr") ? "<pre>" + html_escape(str(c[step], "stderr")) + "</pre>" : "")
        << "</td></tr>\n";
  h << "</table>\n";
  if (c.contains("mesh") && c["mesh"].contains("report"))
    h << "<details><summary>mesher run report</summary><pre>" << html_escape(c["mesh"]["report"].dump(2)) << "</pre></details>\n";

  if (c.contains("expectations")) {
    h << "<h2>Expectations</h2><table><tr><th>what</th><th>found</th></tr>\n";
    for (const json& e : c["expectations"])
      h << "<tr><td class=\"" << (e.value("met", false) ? "pass" : "fail") << "\">" << html_escape(str(e, "what")) << "</td><td>"
        << html_escape(e["found"].is_string() ? e["found"].get<std::string>() : e["found"].dump()) << "</td></tr>\n";
    h << "</table>\n";
  }
  if (c.contains("pictures") && !c["pictures"].empty()) {
    h << "<h2>Pictures</h2>\n";
    for (const json& p : c["pictures"]) h << "<img src=\"" << html_escape(id + "/" + p.get<std::string>()) << "\" width=\"480\">\n";
  }
  if (c.contains("checks")) {
    h << "<h2>Checks</h2>\n";
    for (const auto& [name, check] : c["checks"].items()) {
      const std::string status = str(check, "status");
      h << "<h3>" << html_escape(name) << ": <span class=\"" << css_class(status) << "\">" << html_escape(status) << "</span> ("
        << check.value("total_findings", 0) << " findings)</h3>\n";
      if (check.contains("figures")) h << "<p class=\"figures\">" << html_escape(check["figures"].dump()) << "</p>\n";
      if (check.contains("findings") && !check["findings"].empty()) {
        h << "<table><tr><th>kind</th><th>element</th><th>simplex</th><th>message</th></tr>\n";
        for (const json& f : check["findings"])
          h << "<tr><td>" << html_escape(str(f, "kind")) << "</td><td>" << html_escape(str(f, "element")) << "</td><td>"
            << html_escape(f.value("simplex", json::array()).dump()) << "</td><td>" << html_escape(str(f, "message")) << "</td></tr>\n";
        h << "</table>\n";
      }
      if (check.contains("details") && check["details"].contains("elements")) {
        h << "<table><tr><th>element</th><th>expected (input)</th><th>found (mesh)</th></tr>\n";
        for (const json& row : check["details"]["elements"]) {
          h << "<tr><td>" << html_escape(str(row, "element")) << "</td><td><code>" << html_escape(row.value("input_betti", json()).dump())
            << "</code></td><td><code>" << html_escape(row.value("mesh_betti", json()).dump()) << "</code></td></tr>\n";
        }
        h << "</table>\n";
      }
      if (check.contains("details")) {
        for (const auto& [what, label] : std::map<std::string, std::string>{
                 {"dihedral_deg", "dihedral angle (deg)"}, {"radius_edge", "radius-edge ratio"},
                 {"triangle_angle_deg", "triangle angle (deg)"}}) {
          const json& d = check["details"].value(what, json::object());
          if (!d.contains("histogram")) continue;
          const json& hist = d["histogram"];
          h << svg_histogram(label + ": min " + std::to_string(d.value("min", 0.0)).substr(0, 6) + ", median " +
                                 std::to_string(d.value("median", 0.0)).substr(0, 6),
                             label, hist.value("from", 0.0), hist.value("to", 1.0),
                             hist.value("counts", std::vector<long>{}));
        }
      }
    }
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace

json compare_results(const json& current, const json& previous) {
  json out = {{"newly_failing", json::array()}, {"newly_fixed", json::array()}};
  if (previous.is_null() || !previous.contains("cases")) return out;
  out["previous"] = previous.value("created", "");
  std::map<std::string, std::string> before;
  for (const json& c : previous["cases"]) before[str(c, "id")] = str(c, "verdict");
  for (const json& c : current.value("cases", json::array())) {
    const auto it = before.find(str(c, "id"));
    if (it == before.end()) continue;
    const std::string now = str(c, "verdict");
    // pass and xfail are green; undecided is not.
    const auto green = [](const std::string& v) { return v == "pass" || v == "xfail"; };
    if (green(it->second) && !green(now)) out["newly_failing"].push_back(str(c, "id"));
    if (!green(it->second) && green(now)) out["newly_fixed"].push_back(str(c, "id"));
  }
  return out;
}

void write_html_report(const json& results, const json& comparison, const std::string& dir) {
  const json cases = results.value("cases", json::array());
  const std::vector<std::string> cols = check_columns(cases);
  std::map<std::string, int> verdicts;
  for (const json& c : cases) ++verdicts[str(c, "verdict")];

  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset=\"utf-8\"><title>delpsc report</title>" << kStyle
    << "</head><body>\n<h1>delpsc correctness report</h1>\n<p>" << html_escape(str(results, "created")) << " &middot; "
    << cases.size() << " runs:";
  for (const auto& [v, n] : verdicts) h << " <span>" << n << " " << html_escape(v) << "</span>";
  h << "</p>\n<p class=\"figures\">versions: " << html_escape(results.value("versions", json::object()).dump())
    << " &middot; selection: " << html_escape(results.value("selection", json::object()).dump()) << "</p>\n";
  if (!comparison.is_null() && comparison.contains("previous")) {
    h << "<p>Since the previous report (" << html_escape(str(comparison, "previous")) << "): newly failing: ";
    for (const json& id : comparison["newly_failing"]) h << "<a href=\"cases/" << html_escape(id) << ".html\">" << html_escape(id) << "</a> ";
    if (comparison["newly_failing"].empty()) h << "none";
    h << "; newly fixed: ";
    for (const json& id : comparison["newly_fixed"]) h << "<a href=\"cases/" << html_escape(id) << ".html\">" << html_escape(id) << "</a> ";
    if (comparison["newly_fixed"].empty()) h << "none";
    h << ".</p>\n";
  }
  if (results.contains("fuzz"))
    h << "<h2>Fuzzing</h2><p>" << html_escape(str(results["fuzz"], "outcome")) << "</p><pre>"
      << html_escape(str(results["fuzz"], "summary")) << "</pre>\n";
  h << "<table id=\"grid\"><tr><th>case</th><th>params</th><th>verdict</th><th>mesh</th>";
  for (const std::string& col : cols) h << "<th>" << html_escape(col) << "</th>";
  h << "<th>points</th><th>tets</th><th>mesh s</th><th>min dih</th><th>med dih</th><th>&lt;5&deg;</th><th>&lt;10&deg;</th>"
       "<th>max RE</th><th>min tri</th></tr>\n";
  for (const json& c : cases) {
    const std::string id = str(c, "id");
    const std::string mesh_outcome = c.contains("mesh") ? str(c["mesh"], "outcome") : "n/a";
    h << "<tr><td><a href=\"cases/" << html_escape(id) << ".html\">" << html_escape(str(c, "case")) << "</a></td><td>"
      << html_escape(c.contains("params") ? str(c["params"], "name") : "") << "</td><td class=\"" << css_class(str(c, "verdict"))
      << "\">" << html_escape(str(c, "verdict")) << "</td><td class=\"" << css_class(mesh_outcome) << "\">" << html_escape(mesh_outcome)
      << "</td>";
    for (const std::string& col : cols) {
      const std::string status =
          c.contains("checks") && c["checks"].contains(col) ? str(c["checks"][col], "status") : "not run";
      h << "<td class=\"" << css_class(status) << "\">" << html_escape(status) << "</td>";
    }
    const json counts = c.value("counts", json::object());
    h << "<td>" << counts.value("points", 0L) << "</td><td>" << counts.value("tetrahedra", 0L) << "</td><td>"
      << (c.contains("mesh") ? std::to_string(c["mesh"].value("seconds", 0.0)).substr(0, 6) : "") << "</td>"
      << quality_cells(c) << "</tr>\n";
  }
  h << "</table>\n</body></html>\n";
  write_text_atomically(dir + "/index.html", h.str());
  for (const json& c : cases) write_text_atomically(dir + "/cases/" + str(c, "id") + ".html", case_page(c));
}

}  // namespace delpsc
