#include "reports/history_page.h"
#include "reports/html_escape.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "psc/atomic_file.h"
#include "reports/svg_plot.h"

namespace delpsc {
namespace {

using nlohmann::json;

constexpr size_t kSlowest = 5;   // cases drawn in the time plot
constexpr size_t kColumns = 14;  // nights shown per case


bool green(const std::string& verdict) { return verdict == "pass" || verdict == "xfail"; }

std::string verdict_of(const json& night, const std::string& id) {
  const json& cases = night["cases"];
  return cases.contains(id) ? cases[id].value("verdict", "?") : "";
}

std::string css(const std::string& v) {
  if (v == "pass" || v == "fail" || v == "undecided" || v == "xfail") return v;
  return v.empty() ? "na" : "broken";
}

// Plots over nights, x = night number (1 = oldest shown).
std::string trend_plots(const std::vector<json>& nights) {
  Series pass{"pass", {}, {}}, fail{"not green", {}, {}}, total{"case time", {}, {}}, wall{"wall time", {}, {}};
  for (size_t i = 0; i < nights.size(); ++i) {
    const json& counts = nights[i]["counts"];
    int not_green = 0;
    for (const auto& [v, n] : counts.items())
      if (!green(v)) not_green += n.get<int>();
    const double x = static_cast<double>(i + 1);
    pass.x.push_back(x), pass.y.push_back(counts.value("pass", 0));
    fail.x.push_back(x), fail.y.push_back(not_green);
    total.x.push_back(x), total.y.push_back(nights[i].value("case_seconds", 0.0));
    if (nights[i].contains("wall_seconds")) wall.x.push_back(x), wall.y.push_back(nights[i]["wall_seconds"].get<double>());
  }
  // The slowest cases of the latest night, their times over every night.
  std::vector<std::pair<double, std::string>> by_time;
  for (const auto& [id, c] : nights.back()["cases"].items()) by_time.push_back({c.value("seconds", 0.0), id});
  std::sort(by_time.rbegin(), by_time.rend());
  std::vector<Series> slow;
  for (size_t k = 0; k < by_time.size() && k < kSlowest; ++k) {
    Series s{by_time[k].second, {}, {}};
    for (size_t i = 0; i < nights.size(); ++i)
      if (nights[i]["cases"].contains(s.name))
        s.x.push_back(static_cast<double>(i + 1)), s.y.push_back(nights[i]["cases"][s.name].value("seconds", 0.0));
    slow.push_back(s);
  }
  std::vector<Series> times = {total};
  if (!wall.x.empty()) times.push_back(wall);
  return "<div class=\"plots\">\n" + svg_lines("runs per night", "night", "runs", {pass, fail}, false, false) +
         svg_lines("total time per night", "night", "seconds", times, false, false) +
         svg_lines("slowest cases", "night", "seconds", slow, false, false) + "</div>\n";
}

// Newly failing (green the night before, not now) first, then the other
// not-green cases, then the rest, by id within each group.
std::vector<std::string> case_order(const std::vector<json>& nights) {
  const json& last = nights.back();
  std::vector<std::pair<int, std::string>> keyed;
  for (const auto& [id, c] : last["cases"].items()) {
    const std::string now = c.value("verdict", "?");
    const std::string before = nights.size() > 1 ? verdict_of(nights[nights.size() - 2], id) : "";
    const int group = green(now) ? 2 : (green(before) ? 0 : 1);
    keyed.push_back({group, id});
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::string> ids;
  for (const auto& [_, id] : keyed) ids.push_back(id);
  return ids;
}

// The first night of the latest run of equal verdicts.
std::string since(const std::vector<json>& nights, const std::string& id) {
  const std::string now = verdict_of(nights.back(), id);
  size_t i = nights.size() - 1;
  while (i > 0 && verdict_of(nights[i - 1], id) == now) --i;
  return nights[i].value("night", "");
}

std::string case_table(const std::vector<json>& nights) {
  const json& last = nights.back();
  const std::string night = last.value("night", "");
  const size_t first = nights.size() > kColumns ? nights.size() - kColumns : 0;
  std::ostringstream h;
  h << "<table id=\"cases\"><tr><th>picture</th><th>case</th><th>verdict</th><th>since</th><th>seconds</th>"
       "<th>vertices</th>";
  for (size_t i = first; i < nights.size(); ++i) h << "<th>" << html_escape(nights[i].value("night", "")) << "</th>";
  h << "</tr>\n";
  const std::string previous = nights.size() > 1 ? nights[nights.size() - 2].value("night", "") : "";
  for (const std::string& id : case_order(nights)) {
    const json& c = last["cases"][id];
    const std::string v = c.value("verdict", "?");
    const bool newly = !green(v) && nights.size() > 1 && green(verdict_of(nights[nights.size() - 2], id));
    const std::string page = html_escape(night + "/cases/" + id + ".html");
    h << "<tr" << (newly ? " class=\"newly-failing\"" : "") << "><td>";
    if (c.contains("picture"))
      h << "<a href=\"" << page << "\"><img class=\"thumb\" src=\"" << html_escape(night + "/" + c["picture"].get<std::string>())
        << "\" width=\"120\" alt=\"" << html_escape(id) << "\"></a>";
    h << "</td><td><a href=\"" << page << "\">" << html_escape(id) << "</a>" << (newly ? " <b>newly failing</b>" : "")
      << "</td><td class=\"" << css(v) << "\">" << html_escape(v) << "</td><td>" << html_escape(since(nights, id)) << "</td><td>"
      << std::to_string(c.value("seconds", 0.0)).substr(0, 6) << "</td><td>" << c.value("vertices", 0L) << "</td>";
    for (size_t i = first; i < nights.size(); ++i) {
      const std::string old = verdict_of(nights[i], id);
      h << "<td class=\"" << css(old) << "\" title=\"" << html_escape(nights[i].value("night", "") + ": " + old) << "\"></td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

const char* const kStyle = R"(<style>
body{font-family:sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse;font-size:13px}
th,td{border:1px solid #bbb;padding:3px 7px;text-align:left}
th{background:#eee}
td.pass{background:#c8ecc8} td.fail{background:#f4b6b6} td.broken{background:#d9a0ff} td.undecided{background:#ffe08a}
td.xfail{background:#dde8dd} td.na{background:#f2f2f2}
tr.newly-failing td:nth-child(2){background:#fbd5d5}
.plots svg{margin-right:12px;border:1px solid #ddd}
</style>)";

}  // namespace

void write_history_page(const json& history, const std::string& dir) {
  const std::vector<json> nights = history.value("nights", json::array()).get<std::vector<json>>();
  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset=\"utf-8\"><title>delpsc nightly history</title>" << kStyle
    << "</head><body>\n<h1>delpsc nightly history</h1>\n";
  if (nights.empty()) {
    h << "<p>No nights yet.</p>\n</body></html>\n";
    write_text_atomically(dir + "/history.html", h.str());
    return;
  }
  const json& last = nights.back();
  const std::string night = last.value("night", "");
  h << "<p>" << nights.size() << " nights, " << html_escape(nights.front().value("night", "")) << " (night 1) to "
    << "<a href=\"" << html_escape(night) << "/index.html\">" << html_escape(night) << "</a> (night " << nights.size() << "):";
  for (const auto& [v, n] : last["counts"].items()) h << " " << n.get<int>() << " " << html_escape(v);
  h << "</p>\n" << trend_plots(nights) << "<h2>Cases of " << html_escape(night) << "</h2>\n" << case_table(nights)
    << "</body></html>\n";
  write_text_atomically(dir + "/history.html", h.str());
}

}  // namespace delpsc
