// A point's place along a Z-order (Morton) curve over a box: refinement
// takes the points queued together in this order, so that one insertion
// touches cells next to the previous one's (memory the cache still holds)
// rather than the worst element anywhere. A pure function of the point.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

namespace delpsc::mesher {

// Bits 0..20 of v spread to every third bit.
inline uint64_t spread_bits(uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

// x in the cube of centre mid and side diag (clamped to it), 21 bits a
// coordinate, interleaved.
inline uint64_t z_order(const std::array<double, 3>& x, const std::array<double, 3>& mid, double diag) {
  uint64_t key = 0;
  for (int d = 0; d < 3; ++d) {
    const double t = std::clamp((x[d] - mid[d]) / diag + 0.5, 0.0, 1.0);
    key |= spread_bits(static_cast<uint64_t>(t * 2097151.0)) << d;
  }
  return key;
}

}  // namespace delpsc::mesher
