#include "psc/surface_reader.h"

#include <fstream>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include "psc/errors.h"

namespace delpsc {

TriangleSoup read_triangle_soup(const std::string& path) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError("file-readable", path, "cannot open " + path);
    if (probe.peek() == std::ifstream::traits_type::eof())
      throw InputError("file-empty", path, path + ": the file is empty");
  }
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    throw InputError("surface-readable", path, path + ": cannot parse the surface (" + std::string(e.what()) + ")");
  }
  if (!ok)
    throw InputError("surface-readable", path,
                     path + ": cannot parse the surface (truncated, malformed, or not OFF/OBJ/STL/PLY)");
  TriangleSoup soup;
  soup.points.reserve(points.size());
  for (const auto& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& poly = polygons[f];
    if (poly.size() < 3)
      throw InputError("surface-face", path, path + ": face " + std::to_string(f) + " has " +
                                                 std::to_string(poly.size()) + " vertices; a face needs at least 3");
    for (std::size_t v : poly)
      if (v >= points.size())
        throw InputError("index-range", path, path + ": face " + std::to_string(f) + " uses vertex " + std::to_string(v) +
                                                  ", but there are " + std::to_string(points.size()) + " vertices");
    if (poly.size() > 3) ++soup.fan_triangulated_polygons;
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
      soup.triangles.push_back({static_cast<int>(poly[0]), static_cast<int>(poly[i]), static_cast<int>(poly[i + 1])});
  }
  if (soup.triangles.empty()) throw InputError("surface-readable", path, path + ": holds no triangle");
  return soup;
}

}  // namespace delpsc
