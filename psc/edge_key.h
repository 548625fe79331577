// An undirected edge of vertex indices as one sortable 64-bit key; used by
// every module that maps mesh or PSC edges (deterministic, ordered maps).
#pragma once

#include <cstdint>
#include <utility>

namespace delpsc {

inline std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}
inline int edge_key_first(std::uint64_t key) { return static_cast<int>(key >> 32); }
inline int edge_key_second(std::uint64_t key) { return static_cast<int>(key & 0xffffffffu); }

}  // namespace delpsc
