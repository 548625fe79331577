// A hand-built unit cube PSC: 8 corners, 12 curves (one per cube edge), 6
// patches (two triangles each, outward normals), 1 volume. Shared by tests.
#pragma once

#include "psc/psc.h"

namespace delpsc::testing {

inline Psc unit_cube_psc() {
  Psc psc;
  psc.name = "unit-cube";
  for (int i = 0; i < 8; ++i)
    psc.vertices.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  for (int i = 0; i < 8; ++i) psc.corners.push_back(i);
  // Cube edges join vertices differing in one bit.
  for (int a = 0; a < 8; ++a)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(a & bit)) psc.curves.push_back({{a, a | bit}, false});
  // Each face as a quad (counter-clockwise seen from outside), split in two.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    Patch p;
    p.triangles = {{f[0], f[1], f[2]}, {f[0], f[2], f[3]}};
    p.volumes = {-1, 0};  // front (normal side) outside, back the solid
    psc.patches.push_back(p);
  }
  psc.volumes.push_back({"solid"});
  return psc;
}

}  // namespace delpsc::testing
