// The restricted facets an operation takes from the table (OldFacets), by
// key: sorted once, then looked up by bisection. Internal header.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "mesher/detail/triangulation.h"

namespace delpsc::mesher {

inline bool key_less(const std::pair<Key, Hits>& a, const std::pair<Key, Hits>& b) { return a.first < b.first; }

// The entry of `facets` (sorted by key) with key k and hits left, or null.
inline std::pair<Key, Hits>* find_key(std::vector<std::pair<Key, Hits>>& facets, const Key& k) {
  auto it = std::lower_bound(facets.begin(), facets.end(), k, [](const auto& e, const Key& x) { return e.first < x; });
  return it != facets.end() && it->first == k && !it->second.empty() ? &*it : nullptr;
}

}  // namespace delpsc::mesher
