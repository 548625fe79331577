// The registry of every finding kind verify can emit: a stable id, the check
// that emits it and what it means. add_finding rejects an id that is not here,
// and a test (tests/unit/verify/test_finding_kinds.cpp) fails when a kind has
// no mutation or fixture that provokes it. A new kind is one line in
// finding_kinds.cpp and one provoker in that test.
#pragma once

#include <string_view>
#include <vector>

namespace delpsc {

struct FindingKind {
  const char* id;       // "inverted-tet"
  const char* check;    // "manifold"
  const char* meaning;  // one sentence
};

// Every kind, grouped by check in the order of all_check_names().
const std::vector<FindingKind>& finding_kinds();

// The registry entry of id, or nullptr when verify cannot emit it.
const FindingKind* find_finding_kind(std::string_view id);

}  // namespace delpsc
