#include "reports/history.h"

#include <dirent.h>

#include <algorithm>
#include <cstdio>

#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "reports/history_page.h"
#include "reports/run_files.h"

namespace delpsc {
namespace {

using nlohmann::json;

bool is_shard(const json& results) {
  const json sel = results.value("selection", json::object());
  return sel.contains("shard") && sel["shard"] != "1/1";
}

double step_seconds(const json& c, const char* step) {
  return c.contains(step) && c[step].is_object() ? c[step].value("seconds", 0.0) : 0.0;
}

// Whether a history row has what the page reads: a night, its verdict
// counts (numbers) and its cases (objects).
bool well_formed(const json& r) {
  if (!r.is_object() || !r.contains("night") || !r["night"].is_string()) return false;
  if (!r.contains("counts") || !r["counts"].is_object() || !r.contains("cases") || !r["cases"].is_object())
    return false;
  for (const auto& [verdict, n] : r["counts"].items())
    if (!n.is_number_integer()) return false;
  for (const auto& [id, c] : r["cases"].items())
    if (!c.is_object()) return false;
  return (!r.contains("case_seconds") || r["case_seconds"].is_number()) &&
         (!r.contains("wall_seconds") || r["wall_seconds"].is_number());
}

// The rows of the history beside the reports; a malformed row (hand-edited,
// or not written by delpsc) is left out with a warning naming it.
json read_rows(const std::string& parent) {
  const std::string path = parent + "/history.json";
  const json h = read_json_file(path);
  json rows = json::array();
  if (!h.is_object() || !h.contains("nights") || !h["nights"].is_array()) return rows;
  for (const json& r : h["nights"]) {
    if (well_formed(r)) {
      rows.push_back(r);
      continue;
    }
    const std::string night = r.is_object() && r.contains("night") && r["night"].is_string() ? r["night"] : "?";
    std::fprintf(stderr, "delpsc: warning: %s: night '%s' left out (a row needs a night, counts and cases)\n",
                 path.c_str(), night.c_str());
  }
  return rows;
}

json write_history(const std::string& parent, json rows) {
  std::vector<json> sorted = rows.get<std::vector<json>>();
  std::sort(sorted.begin(), sorted.end(),
            [](const json& a, const json& b) { return a.value("night", "") < b.value("night", ""); });
  const json history = {{"format", "delpsc-history"}, {"version", 1}, {"nights", sorted}};
  write_text_atomically(parent + "/history.json", history.dump(1) + "\n");
  write_history_page(history, parent);
  return history;
}

}  // namespace

NightPlace night_place(const std::string& report_dir) {
  std::string clean = report_dir;
  while (clean.size() > 1 && clean.back() == '/') clean.pop_back();
  const auto slash = clean.find_last_of('/');
  if (slash == std::string::npos) return {".", clean};
  return {slash == 0 ? "/" : clean.substr(0, slash), clean.substr(slash + 1)};
}

json history_row(const json& results, const std::string& night) {
  json counts = {{"pass", 0}, {"fail", 0}, {"undecided", 0}, {"xfail", 0}};
  json cases = json::object();
  double total = 0;
  for (const json& c : results.value("cases", json::array())) {
    const std::string verdict = c.value("verdict", "?");
    counts[verdict] = counts.value(verdict, 0) + 1;
    const double seconds = step_seconds(c, "mesh") + step_seconds(c, "verify") + step_seconds(c, "render");
    total += seconds;
    json row = {{"verdict", verdict},
                {"seconds", seconds},
                {"vertices", c.value("counts", json::object()).value("points", 0L)}};
    if (c.contains("pictures") && !c["pictures"].empty())
      row["picture"] = "cases/" + c.value("id", "") + "/" + c["pictures"][0].get<std::string>();
    cases[c.value("id", "?")] = row;
  }
  json out = {{"night", night}, {"created", results.value("created", "")}, {"counts", counts},
              {"case_seconds", total}, {"cases", cases}};
  if (results.contains("wall_seconds")) out["wall_seconds"] = results["wall_seconds"];
  return out;
}

json update_history(const std::string& parent, const std::string& night, const json& results) {
  json rows = json::array();
  for (const json& r : read_rows(parent))
    if (r.value("night", "") != night) rows.push_back(r);
  rows.push_back(history_row(results, night));
  return write_history(parent, rows);
}

json rebuild_history(const std::string& parent) {
  DIR* d = ::opendir(parent.c_str());
  if (!d) throw InputError("history-dir", parent, "cannot read the folder " + parent);
  std::vector<std::string> nights;
  while (dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != "..") nights.push_back(n);
  }
  ::closedir(d);
  json rows = json::array();
  for (const std::string& n : nights) {
    const json results = read_json_file(parent + "/" + n + "/results.json");
    // A shard's slice is not a night: only whole reports (1/1 or merged) count.
    if (results.is_object() && results.value("format", "") == "delpsc-report" && !is_shard(results))
      rows.push_back(history_row(results, n));
  }
  return write_history(parent, rows);
}

}  // namespace delpsc
