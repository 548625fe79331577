// The bounding boxes of every patch's triangles, for the protection tests at
// a ball (ball_topology.cpp, ball_normals.cpp): each needs the triangles of
// one patch within R of a ball's center, and a box test per triangle, in
// memory order, saves the exact distance to all the others.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "psc/psc.h"

namespace delpsc::mesher {

class PatchBoxes {
 public:
  explicit PatchBoxes(const Psc& psc) : boxes_(psc.patches.size()) {
    for (size_t p = 0; p < psc.patches.size(); ++p)
      for (const auto& t : psc.patches[p].triangles) {
        std::array<double, 6> b;
        for (int d = 0; d < 3; ++d) {
          b[d] = std::min({psc.vertices[t[0]][d], psc.vertices[t[1]][d], psc.vertices[t[2]][d]});
          b[3 + d] = std::max({psc.vertices[t[0]][d], psc.vertices[t[1]][d], psc.vertices[t[2]][d]});
        }
        boxes_[p].push_back(b);
      }
  }

  // The triangles of `patch` (ascending indices) whose box comes within R
  // of c, widened by a margin well above the rounding of a distance: every
  // triangle within R of c is among them.
  void near(int patch, const Point3& c, double R, std::vector<int>& out) const {
    out.clear();
    const double m = 1e-6 * R + 1e-9 * std::max({std::abs(c[0]), std::abs(c[1]), std::abs(c[2])});
    const double reach = R + m;
    const auto& boxes = boxes_[patch];
    for (size_t t = 0; t < boxes.size(); ++t) {
      const auto& b = boxes[t];
      if (c[0] - reach > b[3] || c[0] + reach < b[0] || c[1] - reach > b[4] || c[1] + reach < b[1] ||
          c[2] - reach > b[5] || c[2] + reach < b[2])
        continue;
      out.push_back(static_cast<int>(t));
    }
  }

 private:
  std::vector<std::vector<std::array<double, 6>>> boxes_;  // per patch: min x, y, z, max x, y, z
};

}  // namespace delpsc::mesher
