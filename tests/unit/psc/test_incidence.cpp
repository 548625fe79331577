#include <gtest/gtest.h>

#include "psc/incidence.h"
#include "support/cube_fixture.h"

namespace delpsc {
namespace {

TEST(Incidence, CubeElementsBoundEachOther) {
  const Psc cube = testing::unit_cube_psc();
  const Incidences inc = derive_incidences(cube);
  for (int p = 0; p < 6; ++p) {
    EXPECT_EQ(inc.patch_curves[p].size(), 4u) << "patch " << p;   // a square face has 4 edges
    EXPECT_EQ(inc.patch_corners[p].size(), 4u) << "patch " << p;
  }
  for (int c = 0; c < 12; ++c) {
    EXPECT_EQ(inc.curve_patches[c].size(), 2u) << "curve " << c;  // each cube edge joins two faces
    EXPECT_GE(inc.curve_corners[c][0], 0);
  }
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(inc.corner_curves[k].size(), 3u);
    EXPECT_EQ(inc.corner_patches[k].size(), 3u);
    EXPECT_EQ(inc.corner_volumes[k], std::vector<int>{0});
  }
  EXPECT_EQ(inc.volume_patches[0], (std::vector<int>{0, 1, 2, 3, 4, 5}));
  // A specific edge: curve 0 joins vertices 0 and 1, on faces z=0 (0) and y=0 (2).
  EXPECT_EQ(cube.curves[0].vertices, (std::vector<int>{0, 1}));
  EXPECT_EQ(inc.curve_patches[0], (std::vector<int>{0, 2}));
  EXPECT_EQ(inc.curve_corners[0], (std::array<int, 2>{0, 1}));
}

}  // namespace
}  // namespace delpsc
