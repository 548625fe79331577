// Small combinatorial helpers shared by the checks: sorted simplex keys and
// deterministic grouping (sorting, never iterating unordered containers).
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace delpsc {

template <size_t N>
std::array<int, N> sorted_key(std::array<int, N> a) {
  std::sort(a.begin(), a.end());
  return a;
}

inline std::array<int, 2> edge_key(int a, int b) { return a < b ? std::array<int, 2>{a, b} : std::array<int, 2>{b, a}; }

// A read-only view of one group's owners.
struct OwnerSpan {
  const int* b;
  const int* e;
  size_t size() const { return static_cast<size_t>(e - b); }
  int operator[](size_t i) const { return b[i]; }
  const int* begin() const { return b; }
  const int* end() const { return e; }
};

// The owners of every group, stored flat (one allocation, not one per key).
struct OwnerLists {
  std::vector<int> off{0}, flat;
  size_t size() const { return off.size() - 1; }
  OwnerSpan operator[](size_t i) const { return {flat.data() + off[i], flat.data() + off[i + 1]}; }
  struct iterator {
    const OwnerLists* lists;
    size_t i;
    OwnerSpan operator*() const { return (*lists)[i]; }
    iterator& operator++() {
      ++i;
      return *this;
    }
    bool operator!=(const iterator& o) const { return i != o.i; }
  };
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, size()}; }
};

// (key, owner) pairs grouped by key: the owners of each distinct key in order.
template <size_t N>
struct KeyGroups {
  std::vector<std::array<int, N>> keys;
  OwnerLists owners;
};

template <size_t N>
KeyGroups<N> group_keys(std::vector<std::pair<std::array<int, N>, int>> items) {
  std::sort(items.begin(), items.end());
  KeyGroups<N> g;
  g.owners.flat.reserve(items.size());
  for (size_t i = 0; i < items.size(); ++i) {
    if (i == 0 || items[i].first != items[i - 1].first) {
      if (i > 0) g.owners.off.push_back(static_cast<int>(i));
      g.keys.push_back(items[i].first);
    }
    g.owners.flat.push_back(items[i].second);
  }
  if (!items.empty()) g.owners.off.push_back(static_cast<int>(items.size()));
  return g;
}

// "(3, 7, 9)" for messages.
template <typename C>
std::string simplex_text(const C& c) {
  std::string s = "(";
  bool first = true;
  for (int v : c) {
    if (!first) s += ", ";
    s += std::to_string(v);
    first = false;
  }
  return s + ")";
}

// Union-find over 0..n-1, for connected components.
class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(n) {
    for (int i = 0; i < n; ++i) parent_[i] = i;
  }
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(int a, int b) { parent_[find(a)] = find(b); }
  // How many sets the elements 0..n-1 fall into.
  int components(int n) {
    int k = 0;
    for (int i = 0; i < n; ++i) k += find(i) == i;
    return k;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace delpsc
