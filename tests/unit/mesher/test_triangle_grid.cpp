// The triangle grid lists every triangle a segment meets: its candidates,
// tested exactly, give the same triangles as testing all of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "mesher/triangle_grid.h"

namespace delpsc::mesher {
namespace {

using K = TriangleGrid::K;

std::vector<int> brute_force(const std::vector<K::Triangle_3>& tris, const K::Segment_3& s) {
  std::vector<int> out;
  for (size_t i = 0; i < tris.size(); ++i)
    if (CGAL::do_intersect(s, tris[i])) out.push_back(static_cast<int>(i));
  return out;
}

size_t cand_count(const TriangleGrid& grid, const K::Segment_3& s) {
  std::vector<int> cand;
  grid.candidates(s.bbox(), cand);
  return cand.size();
}

std::vector<int> through_grid(const TriangleGrid& grid, const std::vector<K::Triangle_3>& tris,
                              const K::Segment_3& s, bool* answered) {
  std::vector<int> cand, out;
  *answered = grid.candidates(s.bbox(), cand);
  for (size_t i = 1; i < cand.size(); ++i) EXPECT_LT(cand[i - 1], cand[i]) << "candidates ascending, each once";
  for (int t : cand)
    if (CGAL::do_intersect(s, tris[t])) out.push_back(t);
  return out;
}

TEST(TriangleGrid, FindsEveryTriangleASegmentMeets) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1), small(-0.03, 0.03);
  std::vector<K::Triangle_3> tris;
  // Small triangles (a fine input mesh) and a few big tilted ones that span
  // many cells, plus one exactly on cell boundaries.
  for (int i = 0; i < 400; ++i) {
    const K::Point_3 a(u(rng), u(rng), u(rng));
    tris.emplace_back(a, a + K::Vector_3(small(rng), small(rng), small(rng)),
                      a + K::Vector_3(small(rng), small(rng), small(rng)));
  }
  tris.emplace_back(K::Point_3(0, 0, 0), K::Point_3(1, 0.2, 0.9), K::Point_3(0.1, 1, 0.3));
  tris.emplace_back(K::Point_3(1, 1, 0), K::Point_3(0, 0.8, 1), K::Point_3(0.9, 0, 0.6));
  tris.emplace_back(K::Point_3(0, 0.5, 0), K::Point_3(1, 0.5, 0), K::Point_3(0, 0.5, 1));
  TriangleGrid grid;
  grid.build(tris, 0.05);
  int hits = 0, answered_count = 0, pruned = 0;
  for (int q = 0; q < 4000; ++q) {
    const K::Point_3 a(u(rng), u(rng), u(rng));
    const double len = q % 10 == 0 ? 0.8 : 0.06;  // some too long for the grid
    const K::Point_3 b = a + K::Vector_3(len * (u(rng) - 0.5), len * (u(rng) - 0.5), len * (u(rng) - 0.5));
    const K::Segment_3 s = q % 97 == 0 ? K::Segment_3(K::Point_3(0.3, 0.5, 0.2), K::Point_3(0.3, 0.5, 0.4))
                                       : K::Segment_3(a, b);
    bool answered = false;
    const std::vector<int> got = through_grid(grid, tris, s, &answered);
    if (!answered) continue;
    ++answered_count;
    const std::vector<int> want = brute_force(tris, s);
    hits += !want.empty();
    ASSERT_EQ(got, want) << "segment " << s;
    // The segment's own candidates (the cells along it) lose none either.
    std::vector<int> along, met;
    ASSERT_TRUE(grid.candidates(s, along));
    for (int t : along)
      if (CGAL::do_intersect(s, tris[t])) met.push_back(t);
    ASSERT_EQ(met, want) << "segment " << s;
    pruned += along.size() < cand_count(grid, s);
  }
  EXPECT_GT(answered_count, 3000);
  EXPECT_GT(hits, 100) << "the queries should meet triangles often";
  EXPECT_GT(pruned, 30) << "the cells along a segment should hold fewer triangles than its box";
}

// A fine grid (about 80 cells a side) and long boxes: they span runs of
// cells longer than one 64-cell word of the occupancy bits, starting and
// ending anywhere in a word. Every triangle meeting the box is a candidate,
// and every candidate's box overlaps it.
TEST(TriangleGrid, LongRunsOfCellsAcrossOccupancyWords) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1), small(-0.02, 0.02);
  std::vector<K::Triangle_3> tris;
  for (int i = 0; i < 300; ++i) {
    const K::Point_3 a(u(rng), u(rng), u(rng));
    tris.emplace_back(a, a + K::Vector_3(small(rng), small(rng), small(rng)),
                      a + K::Vector_3(small(rng), small(rng), small(rng)));
  }
  tris.emplace_back(K::Point_3(0, 0, 0), K::Point_3(1, 0.3, 1), K::Point_3(0.2, 1, 0.1));
  TriangleGrid grid;
  grid.build(tris, 0.01);
  int met = 0;
  for (int q = 0; q < 1500; ++q) {
    // Mostly long along z, some wide in every direction.
    const double x = u(rng), y = u(rng), z = u(rng);
    const double wx = q % 3 == 0 ? 0.2 * u(rng) : 0.02 * u(rng), wy = q % 3 == 0 ? 0.2 * u(rng) : 0.02 * u(rng);
    const CGAL::Bbox_3 box(x, y, z, x + wx, y + wy, z + 0.8 * u(rng));
    std::vector<int> cand;
    ASSERT_TRUE(grid.candidates(box, cand, 1L << 22));
    for (size_t i = 1; i < cand.size(); ++i) ASSERT_LT(cand[i - 1], cand[i]);
    for (int t : cand) ASSERT_TRUE(CGAL::do_overlap(tris[t].bbox(), box)) << "triangle " << t;
    for (size_t t = 0; t < tris.size(); ++t)
      if (CGAL::do_intersect(tris[t], box)) {
        ++met;
        ASSERT_TRUE(std::binary_search(cand.begin(), cand.end(), static_cast<int>(t)))
            << "triangle " << t << " meets box " << box << " but is no candidate";
      }
  }
  EXPECT_GT(met, 500);
}

TEST(TriangleGrid, CapsTheNumberOfCellsAndRefusesHugeBoxes) {
  std::vector<K::Triangle_3> tris{{K::Point_3(0, 0, 0), K::Point_3(10, 0, 0), K::Point_3(0, 10, 10)}};
  TriangleGrid grid;
  grid.build(tris, 1e-4, 1000);  // would be 1e15 cells: the side grows instead
  std::vector<int> cand;
  EXPECT_TRUE(grid.candidates(CGAL::Bbox_3(1, 1, 1, 1.01, 1.01, 1.01), cand));
  EXPECT_FALSE(grid.candidates(CGAL::Bbox_3(-1, -1, -1, 11, 11, 11), cand)) << "a box over the whole grid";
  EXPECT_TRUE(cand.empty());
  TriangleGrid none;
  EXPECT_TRUE(none.empty());
  EXPECT_TRUE(none.candidates(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), cand));
  EXPECT_TRUE(cand.empty());
}

}  // namespace
}  // namespace delpsc::mesher
