// Internal: the per-format readers and writers behind mesh_io.h.
#pragma once

#include <string>

#include "psc/stratified_mesh.h"

namespace delpsc {

// Writers write to exactly `path` (mesh_io.cpp makes it atomic) and throw
// InputError when the file cannot be written.
void write_medit(const StratifiedMesh& mesh, const std::string& path);
void write_vtu(const StratifiedMesh& mesh, const std::string& path);
void write_msh(const StratifiedMesh& mesh, const std::string& path);

// Readers throw InputError naming the file and the bad record.
StratifiedMesh read_medit(const std::string& path);
StratifiedMesh read_vtu(const std::string& path);
StratifiedMesh read_msh(const std::string& path);

// Checks a mesh just read: indices in range, finite points, array sizes.
// Throws InputError naming `source` and the offending cell.
void check_mesh_consistency(const StratifiedMesh& mesh, const std::string& source);

}  // namespace delpsc
