// A uniform grid over the input triangles, for the many short segments the
// mesher tests against the input (the Voronoi edges dual to the facets of a
// new star, about lambda long): the candidates are the triangles listed in
// the cells the segment's box meets, a few bounding-box comparisons instead
// of a walk down the AABB tree. The caller then tests the candidates exactly,
// so the answers are the AABB tree's, bit for bit. Internal header (CGAL
// types): included by domain.h only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace delpsc::mesher {

class TriangleGrid {
 public:
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;

  TriangleGrid() = default;

  // Cells of side `cell` (grown until there are at most max_cells of them)
  // over the triangles' bounding box. A triangle is listed in every cell
  // whose box, widened by a hundredth of a side, it meets (exact test), so
  // that rounding in the cell index of a query point cannot lose it.
  void build(const std::vector<K::Triangle_3>& tris, double cell, long max_cells = 1L << 20) {
    boxes_.clear();
    occupied_.clear();
    rank_.clear();
    start_.clear();
    list_.clear();
    stamp_.assign(tris.size(), 0);
    round_ = 0;
    if (tris.empty() || !(cell > 0)) return;
    CGAL::Bbox_3 all = tris.front().bbox();
    for (const auto& t : tris) {
      boxes_.push_back(t.bbox());
      all += boxes_.back();
    }
    double lo[3] = {all.xmin(), all.ymin(), all.zmin()}, hi[3] = {all.xmax(), all.ymax(), all.zmax()};
    h_ = cell;
    for (;;) {
      long total = 1;
      for (int d = 0; d < 3; ++d) {
        n_[d] = std::max(1L, static_cast<long>(std::ceil((hi[d] - lo[d]) / h_)) + 1);
        total *= n_[d];
        if (total > max_cells) break;
      }
      if (total <= max_cells) break;
      h_ *= 1.25;
    }
    for (int d = 0; d < 3; ++d) o_[d] = lo[d] - 0.5 * h_;
    // The (cell, triangle) pairs, sorted: by cell, ascending triangle ids.
    const long cells = n_[0] * n_[1] * n_[2];
    std::vector<std::pair<long, int>> pairs;
    for (size_t i = 0; i < tris.size(); ++i) {
      long a[3], b[3];
      range(boxes_[i], a, b);
      for (long x = a[0]; x <= b[0]; ++x)
        for (long y = a[1]; y <= b[1]; ++y)
          for (long z = a[2]; z <= b[2]; ++z) {
            const double m = 0.01 * h_;
            const CGAL::Bbox_3 cb(o_[0] + x * h_ - m, o_[1] + y * h_ - m, o_[2] + z * h_ - m,
                                  o_[0] + (x + 1) * h_ + m, o_[1] + (y + 1) * h_ + m, o_[2] + (z + 1) * h_ + m);
            const bool small = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
            if (small || CGAL::do_intersect(tris[i], cb)) pairs.push_back({index(x, y, z), static_cast<int>(i)});
          }
    }
    std::sort(pairs.begin(), pairs.end());
    // Most cells are empty (the surface is two-dimensional): a bit per cell
    // and, per 64 cells, the number of non-empty cells before them; the
    // non-empty ones alone get an offset into list_.
    occupied_.assign((cells + 63) / 64, 0);
    for (const auto& [c, t] : pairs) occupied_[c >> 6] |= uint64_t(1) << (c & 63);
    rank_.resize(occupied_.size());
    uint32_t before = 0;
    for (size_t w = 0; w < occupied_.size(); ++w) {
      rank_[w] = before;
      before += popcount(occupied_[w]);
    }
    start_.reserve(before + 1);
    list_.reserve(pairs.size());
    for (size_t k = 0; k < pairs.size(); ++k) {
      if (k == 0 || pairs[k].first != pairs[k - 1].first) start_.push_back(static_cast<uint32_t>(k));
      list_.push_back(pairs[k].second);
    }
    start_.push_back(static_cast<uint32_t>(pairs.size()));
  }

  bool empty() const { return start_.empty(); }

  // The triangles (ascending ids) whose box meets `box`, in `out`; false
  // (and nothing in `out`) when `box` spans more than max_cells cells, for
  // which the AABB tree is the better tool.
  bool candidates(const CGAL::Bbox_3& box, std::vector<int>& out, long max_cells = 64) const {
    return collect(box, nullptr, out, max_cells);
  }

  // The same for a segment, from the cells of its box whose box (widened by
  // a hundredth of a side, as in build()) the segment meets: a long
  // diagonal segment's box holds many cells of surface far from it.
  bool candidates(const K::Segment_3& s, std::vector<int>& out, long max_cells = 64) const {
    return collect(s.bbox(), &s, out, max_cells);
  }

 private:
  bool collect(const CGAL::Bbox_3& box, const K::Segment_3* seg, std::vector<int>& out, long max_cells) const {
    out.clear();
    if (empty()) return true;
    long a[3], b[3];
    range(box, a, b);
    if ((b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1) > max_cells) return false;
    if (++round_ == 0) std::fill(stamp_.begin(), stamp_.end(), 0), round_ = 1;
    for (long x = a[0]; x <= b[0]; ++x)
      for (long y = a[1]; y <= b[1]; ++y) {
        // A run of consecutive cells (along z), 64 at a time: the rank of
        // its first non-empty cell, then one more for each next one.
        const long c0 = index(x, y, a[2]), c1 = index(x, y, b[2]);
        uint32_t r = 0;
        bool ranked = false;
        for (long w = c0 >> 6; w <= c1 >> 6; ++w) {
          uint64_t bits = occupied_[w];
          if (w == c0 >> 6) bits &= ~uint64_t(0) << (c0 & 63);
          if (w == c1 >> 6 && (c1 & 63) != 63) bits &= (uint64_t(1) << ((c1 & 63) + 1)) - 1;
          if (!bits) continue;
          if (!ranked) r = rank_[w] + popcount(occupied_[w] & ((bits & (~bits + 1)) - 1)), ranked = true;
          for (; bits; bits &= bits - 1, ++r) {
            if (seg && !meets_cell(*seg, x, y, (((w << 6) | __builtin_ctzll(bits)) - index(x, y, 0)))) continue;
            for (uint32_t k = start_[r]; k < start_[r + 1]; ++k) {
              const int t = list_[k];
              if (stamp_[t] == round_) continue;
              stamp_[t] = round_;
              if (CGAL::do_overlap(boxes_[t], box)) out.push_back(t);
            }
          }
        }
      }
    std::sort(out.begin(), out.end());
    return true;
  }

  // Whether segment s may meet cell (x, y, z), widened as in build(): a
  // slab test in doubles on the cell widened by a further millionth of a
  // side, far above its rounding. A cell it drops the segment misses by
  // more than that, so it passes no point of the unwidened cells it meets,
  // and every triangle it meets is listed in one of those: the candidates
  // keep every triangle the segment meets.
  bool meets_cell(const K::Segment_3& s, long x, long y, long z) const {
    const double m = 0.01 * h_ + 1e-6 * h_;
    const long at[3] = {x, y, z};
    double t0 = 0, t1 = 1;
    for (int d = 0; d < 3; ++d) {
      const double lo = o_[d] + at[d] * h_ - m, hi = o_[d] + (at[d] + 1) * h_ + m;
      const double p = s.source()[d], q = s.target()[d];
      if (p == q) {
        if (p < lo || p > hi) return false;
        continue;
      }
      double ta = (lo - p) / (q - p), tb = (hi - p) / (q - p);
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) return false;
    }
    return true;
  }

  // Set bits of x (inline: the portable build has no popcnt instruction,
  // and the compiler's builtin would call libgcc). Once per run of cells.
  static uint32_t popcount(uint64_t x) {
    x = x - ((x >> 1) & 0x5555555555555555ull);
    x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
    x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
    return static_cast<uint32_t>((x * 0x0101010101010101ull) >> 56);
  }
  long index(long x, long y, long z) const { return (x * n_[1] + y) * n_[2] + z; }
  // The cells a box meets, clamped to the grid.
  void range(const CGAL::Bbox_3& box, long a[3], long b[3]) const {
    const double lo[3] = {box.xmin(), box.ymin(), box.zmin()}, hi[3] = {box.xmax(), box.ymax(), box.zmax()};
    for (int d = 0; d < 3; ++d) {
      const double u = std::floor((lo[d] - o_[d]) / h_), v = std::floor((hi[d] - o_[d]) / h_);
      a[d] = static_cast<long>(std::clamp(u, 0.0, static_cast<double>(n_[d] - 1)));
      b[d] = static_cast<long>(std::clamp(v, 0.0, static_cast<double>(n_[d] - 1)));
    }
  }

  double h_ = 1;
  double o_[3] = {0, 0, 0};
  long n_[3] = {1, 1, 1};
  std::vector<CGAL::Bbox_3> boxes_;
  std::vector<uint64_t> occupied_;  // bit c: cell c lists a triangle
  std::vector<uint32_t> rank_;      // per word of occupied_: the set bits before it
  // The r-th non-empty cell lists list_[start_[r] .. start_[r + 1]).
  std::vector<uint32_t> start_;
  std::vector<int> list_;
  mutable std::vector<uint32_t> stamp_;  // per triangle: last query that listed it
  mutable uint32_t round_ = 0;
};

}  // namespace delpsc::mesher
