// Small file and process helpers shared by the report, the case runner and
// the benchmark.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace delpsc {

// The parsed file, or null when it is missing or not JSON (a child that
// crashed before writing it).
nlohmann::json read_json_file(const std::string& path);

// mkdir -p.
void make_dirs(const std::string& path);

// The path of the running executable (children run the same delpsc).
std::string self_executable();

// A double as the shortest text that reads back the same ("0.05", "2").
std::string number_text(double x);

}  // namespace delpsc
