// The restricted facets by vertex ids, and, while Mesh2Complex may still
// ask, the facets through each vertex: a vertex's umbrella is then read
// from its list instead of walked round it in the triangulation (the walk
// took a quarter of Mesh2Complex). Internal header.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "mesher/detail/triangulation.h"

namespace delpsc::mesher {

// noexcept: the table then keeps no hash code in its nodes.
struct KeyHash {
  size_t operator()(const Key& k) const noexcept {
    uint64_t h = 1469598103934665603ull;
    for (int x : k) h = (h ^ static_cast<uint32_t>(x)) * 1099511628211ull;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

// Hashed: nothing iterates it in an order that reaches the output (the
// umbrella and the output sort what they collect). The lists hold pointers
// to the table's nodes, which a rehash does not move.
template <class Entry>
class RestrictedTable {
  using Map = std::unordered_map<Key, Entry, KeyHash>;

 public:
  using value_type = typename Map::value_type;
  using iterator = typename Map::iterator;
  using const_iterator = typename Map::const_iterator;
  // A vertex's facets, in no particular order.
  using Through = boost::container::small_vector<const value_type*, 6>;

  iterator begin() { return map_.begin(); }
  iterator end() { return map_.end(); }
  const_iterator begin() const { return map_.begin(); }
  const_iterator end() const { return map_.end(); }
  iterator find(const Key& k) { return map_.find(k); }
  const_iterator find(const Key& k) const { return map_.find(k); }
  size_t count(const Key& k) const { return map_.count(k); }

  // The entry of k, made (and listed at its vertices) when new.
  Entry& at_or_new(const Key& k) {
    auto [it, made] = map_.try_emplace(k);
    if (made && indexed_)
      for (int u : k) {
        if (static_cast<size_t>(u) >= through_.size()) through_.resize(u + 1);
        through_[u].push_back(&*it);
      }
    return it->second;
  }
  void erase(iterator it) {
    if (indexed_)
      for (int u : it->first) {
        Through& t = through_[u];
        *std::find(t.begin(), t.end(), &*it) = t.back();
        t.pop_back();
      }
    map_.erase(it);
  }
  void erase(const Key& k) {
    auto it = map_.find(k);
    if (it != map_.end()) erase(it);
  }
  // Empty, and listing each vertex's facets from now on.
  void clear() {
    map_.clear();
    std::vector<Through>().swap(through_);
    indexed_ = true;
  }
  // No more lists (their memory freed): through() is not asked again.
  void stop_listing() {
    std::vector<Through>().swap(through_);
    indexed_ = false;
  }
  bool listing() const { return indexed_; }
  const Through& through(int v) const {
    static const Through none;
    return static_cast<size_t>(v) < through_.size() ? through_[v] : none;
  }
  // Frees everything.
  void release() {
    Map().swap(map_);
    stop_listing();
  }

 private:
  Map map_;
  std::vector<Through> through_;  // per vertex id
  bool indexed_ = true;
};

}  // namespace delpsc::mesher
