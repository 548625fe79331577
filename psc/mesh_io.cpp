#include "psc/mesh_io.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "psc/mesh_formats.h"

namespace delpsc {

MeshFormat mesh_format_from_path(const std::string& path) {
  auto ends_with = [&](const std::string& s) {
    return path.size() >= s.size() && std::equal(s.rbegin(), s.rend(), path.rbegin(),
                                                 [](char a, char b) { return std::tolower(a) == b; });
  };
  if (ends_with(".vtu")) return MeshFormat::Vtu;
  if (ends_with(".mesh")) return MeshFormat::Medit;
  if (ends_with(".msh")) return MeshFormat::Msh;
  throw InputError("mesh-format", path,
                   path + ": unknown mesh format; use .vtu (VTK XML, with weights), .msh (Gmsh) or .mesh (Medit)");
}

void write_mesh(const StratifiedMesh& mesh, const std::string& path) {
  const MeshFormat format = mesh_format_from_path(path);
  write_file_atomically(path, [&](const std::string& temp) {
    switch (format) {
      case MeshFormat::Vtu: write_vtu(mesh, temp); break;
      case MeshFormat::Msh: write_msh(mesh, temp); break;
      case MeshFormat::Medit: write_medit(mesh, temp); break;
    }
  });
}

StratifiedMesh read_mesh(const std::string& path) {
  switch (mesh_format_from_path(path)) {
    case MeshFormat::Vtu: return read_vtu(path);
    case MeshFormat::Msh: return read_msh(path);
    case MeshFormat::Medit: break;
  }
  return read_medit(path);
}

void check_mesh_consistency(const StratifiedMesh& mesh, const std::string& source) {
  const int n = static_cast<int>(mesh.points.size());
  for (int i = 0; i < n; ++i)
    for (double c : mesh.points[i])
      if (!std::isfinite(c))
        throw InputError("vertex-finite", source, source + ": point " + std::to_string(i) + " has a non-finite coordinate");
  auto check = [&](const char* kind, size_t cell, const int* v, int k) {
    for (int j = 0; j < k; ++j)
      if (v[j] < 0 || v[j] >= n)
        throw InputError("index-range", source, source + ": " + kind + " " + std::to_string(cell) + " uses point " +
                                                    std::to_string(v[j]) + ", but there are " + std::to_string(n) + " points");
  };
  for (size_t i = 0; i < mesh.corners.size(); ++i) check("corner cell", i, &mesh.corners[i].vertex, 1);
  for (size_t i = 0; i < mesh.edges.size(); ++i) check("edge", i, mesh.edges[i].v.data(), 2);
  for (size_t i = 0; i < mesh.triangles.size(); ++i) check("triangle", i, mesh.triangles[i].v.data(), 3);
  for (size_t i = 0; i < mesh.tets.size(); ++i) check("tetrahedron", i, mesh.tets[i].v.data(), 4);
}

nlohmann::json mesh_summary(const StratifiedMesh& mesh) {
  using nlohmann::json;
  // Counts per element id; std::map keeps the output order fixed.
  auto per_element = [](const auto& cells, auto label) {
    std::map<int, int> counts;
    for (const auto& c : cells) ++counts[label(c)];
    json j = json::object();
    for (const auto& [id, count] : counts) j[std::to_string(id)] = count;
    return j;
  };
  const Box3 box = bounding_box(mesh.points);
  int weighted = 0;
  for (double w : mesh.weights) weighted += w > 0;
  return json{
      {"points", mesh.points.size()},
      {"weighted_points", weighted},
      {"corners", mesh.corners.size()},
      {"edges", mesh.edges.size()},
      {"triangles", mesh.triangles.size()},
      {"tetrahedra", mesh.tets.size()},
      {"edges_per_curve", per_element(mesh.edges, [](const auto& e) { return e.curve; })},
      {"triangles_per_patch", per_element(mesh.triangles, [](const auto& t) { return t.patch; })},
      {"tetrahedra_per_volume", per_element(mesh.tets, [](const auto& t) { return t.volume; })},
      {"bounding_box", {{"min", box.min}, {"max", box.max}}},
      {"has_weights", mesh.has_weights},
      {"labels_trusted", mesh.labels_trusted},
      {"reader_notes", mesh.reader_notes},
  };
}

}  // namespace delpsc
