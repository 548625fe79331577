// The nightly history: one row a night in the parent folder of the nights
// (history.json), read as a trend on history.html (history_page.h).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace delpsc {

// A night's row, from its results.json: the verdict counts (pass, fail,
// undecided, xfail, and any other), the total of the case times (mesh +
// verify + pictures), the report's wall time when known, and per case its
// time, vertices, verdict and first picture.
nlohmann::json history_row(const nlohmann::json& results, const std::string& night);

// Puts `night`'s row into parent/history.json (replacing an older row of that
// night), keeps the rows in night order and rewrites history.html.
nlohmann::json update_history(const std::string& parent, const std::string& night, const nlohmann::json& results);

// Builds parent/history.json and history.html again from every
// parent/NIGHT/results.json; returns the history. Throws InputError when
// `parent` is not a readable folder.
nlohmann::json rebuild_history(const std::string& parent);

// Where a report folder's history lives: its parent and its own name.
struct NightPlace {
  std::string parent, night;
};
NightPlace night_place(const std::string& report_dir);

}  // namespace delpsc
