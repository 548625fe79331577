// Internal: reads a triangle soup from OFF/OBJ/STL/PLY (CGAL's readers).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "psc/psc.h"

namespace delpsc {

struct TriangleSoup {
  std::vector<Point3> points;
  std::vector<std::array<int, 3>> triangles;
  int fan_triangulated_polygons = 0;  // faces with more than 3 sides, split
};

// Throws InputError (rule "surface-readable") naming the file when it cannot
// be opened, parsed, or holds no triangle.
TriangleSoup read_triangle_soup(const std::string& path);

}  // namespace delpsc
