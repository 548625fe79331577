// The report a person reads: index.html (a grid of cases by checks,
// coloured, with what changed since the previous report) and one page per
// case (pictures, histograms, failing simplices).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace delpsc {

// Cases whose verdict went from pass to anything else ("newly_failing") and
// back ("newly_fixed"), by case id; `previous` may be null.
nlohmann::json compare_results(const nlohmann::json& current, const nlohmann::json& previous);

// Writes dir/index.html and dir/cases/<id>.html (atomically, each file).
// `results` is the object written to results.json; `comparison` is
// compare_results()'s output (or null).
void write_html_report(const nlohmann::json& results, const nlohmann::json& comparison, const std::string& dir);

}  // namespace delpsc
