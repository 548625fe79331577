// history.html: the nights of a report folder as a trend (pass count and
// total time over nights, the slowest cases' times), the cases of the latest
// night with the newly failing first, each with a thumbnail and its verdicts
// night by night.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace delpsc {

// `history` is history.json's object ({"nights": [row, ...]}, rows in night
// order); writes dir/history.html atomically.
void write_history_page(const nlohmann::json& history, const std::string& dir);

}  // namespace delpsc
