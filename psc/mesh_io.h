// Readers and writers of the stratified mesh: .vtu (VTK XML, full fidelity),
// Gmsh .msh (4.1 written; 2.2 and 4.1, ASCII and binary, read) and Medit
// .mesh (no weights), chosen by extension; and a JSON summary.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "psc/stratified_mesh.h"

namespace delpsc {

enum class MeshFormat { Vtu, Medit, Msh };

// By extension (.vtu, .mesh, .msh). Throws InputError for any other.
MeshFormat mesh_format_from_path(const std::string& path);

// Writes atomically: on failure no file (and no temporary) is left behind.
void write_mesh(const StratifiedMesh& mesh, const std::string& path);

// Reads by extension. Throws InputError naming the file and the bad record.
// A .mesh file yields has_weights = false; labels_trusted = true only when
// the file says it was written by delpsc (.msh: when every element's physical
// group has delpsc's name; weights when delpsc's radius view is there).
StratifiedMesh read_mesh(const std::string& path);

// Counts per stratum and per element, and the bounding box.
nlohmann::json mesh_summary(const StratifiedMesh& mesh);

}  // namespace delpsc
