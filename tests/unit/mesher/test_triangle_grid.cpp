// The triangle grid lists every triangle a segment meets: its candidates,
// tested exactly, give the same triangles as testing all of them.
#include <gtest/gtest.h>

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
  int hits = 0, answered_count = 0;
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
  }
  EXPECT_GT(answered_count, 3000);
  EXPECT_GT(hits, 100) << "the queries should meet triangles often";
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
