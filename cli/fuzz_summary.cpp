#include "cli/fuzz_summary.h"

#include <algorithm>
#include <iomanip>

namespace delpsc::cli {

using nlohmann::json;

json to_json(const FuzzSummary& s) {
  return {{"format", "delpsc-fuzz-summary"}, {"tried", s.tried}, {"failed", s.failed}, {"undecided", s.undecided},
          {"minutes", s.minutes}, {"jobs", s.jobs}, {"by_property", s.by_property},
          {"undecided_by_property", s.undecided_by_property}, {"by_family", s.by_family}, {"paths", s.paths}};
}

FuzzSummary fuzz_summary_of(const json& j) {
  FuzzSummary s;
  s.tried = j.at("tried").get<long>();
  s.failed = j.at("failed").get<long>();
  s.undecided = j.at("undecided").get<long>();
  s.minutes = j.at("minutes").get<double>();
  s.jobs = j.at("jobs").get<int>();
  s.by_property = j.at("by_property").get<std::map<std::string, int>>();
  s.undecided_by_property = j.at("undecided_by_property").get<std::map<std::string, int>>();
  s.by_family = j.at("by_family").get<std::map<std::string, int>>();
  s.paths = j.at("paths").get<std::vector<std::string>>();
  return s;
}

void merge_into(FuzzSummary& total, const FuzzSummary& part) {
  total.tried += part.tried, total.failed += part.failed, total.undecided += part.undecided;
  total.minutes = std::max(total.minutes, part.minutes);
  total.jobs += part.jobs;
  for (const auto& [k, n] : part.by_property) total.by_property[k] += n;
  for (const auto& [k, n] : part.undecided_by_property) total.undecided_by_property[k] += n;
  for (const auto& [k, n] : part.by_family) total.by_family[k] += n;
  total.paths.insert(total.paths.end(), part.paths.begin(), part.paths.end());
  std::sort(total.paths.begin(), total.paths.end());
  total.paths.erase(std::unique(total.paths.begin(), total.paths.end()), total.paths.end());
}

void print_figures(const FuzzSummary& s, std::ostream& out) {
  out << "delpsc fuzz: " << s.tried << " cases in " << std::fixed << std::setprecision(1) << s.minutes << " min with "
      << s.jobs << " jobs (" << (s.minutes > 0 ? s.tried / s.minutes : 0) << " cases/min), " << s.failed
      << " failing, " << s.undecided << " undecided\n";
  out << "  cases by family:";
  for (const auto& [f, n] : s.by_family) out << " " << f << "=" << n;
  out << "\n  failures by property:";
  if (s.by_property.empty()) out << " none";
  for (const auto& [p, n] : s.by_property) out << " " << p << "=" << n;
  out << "\n  undecided by property:";
  if (s.undecided_by_property.empty()) out << " none";
  for (const auto& [p, n] : s.undecided_by_property) out << " " << p << "=" << n;
  out << "\n";
}

}  // namespace delpsc::cli
