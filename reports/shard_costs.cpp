#include "reports/shard_costs.h"

#include <algorithm>
#include <numeric>

#include <nlohmann/json.hpp>

#include "psc/errors.h"
#include "reports/case_runner.h"
#include "reports/history.h"
#include "reports/run_files.h"

namespace delpsc {
namespace {

using nlohmann::json;

RunCosts costs_of_night(const json& night) {
  RunCosts out;
  const json runs = night.value("cases", json::object());  // items() must not outlive it
  for (const auto& [id, run] : runs.items())
    if (run.is_object() && run.contains("seconds") && run["seconds"].is_number()) out[id] = run["seconds"];
  return out;
}

double median_cost(const RunCosts& costs) {
  if (costs.empty()) return 1.0;
  std::vector<double> v;
  for (const auto& [id, s] : costs) v.push_back(s);
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

RunCosts read_run_costs(const std::string& path) {
  const json j = read_json_file(path);
  const std::string format = j.is_object() ? j.value("format", "") : "";
  if (format == "delpsc-history" && j.contains("nights") && j["nights"].is_array() && !j["nights"].empty())
    return costs_of_night(j["nights"].back());
  // A night's row of the history holds each run's seconds as the history counts them.
  if (format == "delpsc-report" && j.contains("cases") && j["cases"].is_array()) return costs_of_night(history_row(j, ""));
  throw InputError("shard-costs", path,
                   "--shard-costs " + path + ": not a readable history.json with a night or a report's results.json [shard-costs]");
}

std::vector<CorpusCase> balanced_slice(const std::vector<CorpusCase>& cases, std::array<int, 2> shard,
                                       const RunCosts& costs) {
  const double unknown = median_cost(costs);
  std::vector<double> cost(cases.size(), 0.0);
  for (size_t k = 0; k < cases.size(); ++k)
    for (const ParamSet& p : cases[k].params) {
      const auto it = costs.find(case_id(cases[k], p));
      cost[k] += it != costs.end() ? it->second : unknown;
    }
  std::vector<size_t> order(cases.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cost[a] > cost[b]; });
  std::vector<double> load(static_cast<size_t>(shard[1]), 0.0);
  std::vector<bool> mine(cases.size(), false);
  for (size_t k : order) {
    const size_t s = static_cast<size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[s] += cost[k];
    mine[k] = static_cast<int>(s) + 1 == shard[0];
  }
  std::vector<CorpusCase> slice;
  for (size_t k = 0; k < cases.size(); ++k)
    if (mine[k]) slice.push_back(cases[k]);
  return slice;
}

}  // namespace delpsc
