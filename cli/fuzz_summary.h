// A fuzz campaign's figures, so that the shards of a campaign run as a job
// array (`delpsc fuzz --shard i/n --summary FILE`) join into one summary
// (`delpsc fuzz --merge FILE...`).
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace delpsc::cli {

struct FuzzSummary {
  long tried = 0, failed = 0, undecided = 0;
  double minutes = 0;  // wall time; merged shards ran side by side: the longest
  int jobs = 0;        // summed over merged shards
  std::map<std::string, int> by_property, undecided_by_property, by_family;
  std::vector<std::string> paths;  // counterexamples, sorted, no repeats
};

nlohmann::json to_json(const FuzzSummary& s);
FuzzSummary fuzz_summary_of(const nlohmann::json& j);
// Adds `part`'s counts into `total`.
void merge_into(FuzzSummary& total, const FuzzSummary& part);
// The campaign's lines (cases, cases/min, families, failures and undecided by property).
void print_figures(const FuzzSummary& s, std::ostream& out);

}  // namespace delpsc::cli
