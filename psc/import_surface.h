// Import of plain triangle meshes (OFF, OBJ, STL, PLY) into the PSC model:
// sharp and non-manifold edges become curves, their junctions and sharp turns
// corners, the regions between them patches, a closed surface one volume.
#pragma once

#include <string>
#include <vector>

#include "psc/psc.h"

namespace delpsc {

struct ImportOptions {
  // An edge is sharp when the angle between its two faces' normals exceeds
  // this (degrees); as CGAL's detect_features default.
  double angle_deg = 60.0;
  // A curve vertex where consecutive feature edges turn by more than this
  // (degrees) becomes a corner.
  double turn_deg = 60.0;
};

struct ImportReport {
  int input_vertices = 0;
  int input_triangles = 0;
  int merged_vertices = 0;     // duplicates welded (STL soups)
  int dropped_triangles = 0;   // degenerate or repeated, removed
  int sharp_edges = 0;
  int boundary_edges = 0;
  int nonmanifold_edges = 0;
  int corners = 0, curves = 0, patches = 0, volumes = 0;
  bool closed = false;         // the surface bounds a volume
};

// Builds a PSC from a triangle soup (indices into points). Throws InputError
// (naming triangle and vertex) for out-of-range indices or non-finite points.
Psc psc_from_triangles(const std::vector<Point3>& points,
                       const std::vector<std::array<int, 3>>& triangles,
                       const ImportOptions& options = {}, ImportReport* report = nullptr);

// Reads OFF/OBJ/STL/PLY by extension (CGAL's readers), then
// psc_from_triangles. Throws InputError for unreadable or malformed files.
Psc import_surface(const std::string& path, const ImportOptions& options = {},
                   ImportReport* report = nullptr);

// True when the path's extension is one import_surface reads.
bool is_surface_file(const std::string& path);

// Reads a .psc.json or imports a surface file, then validates (require_valid).
Psc load_psc(const std::string& path, const ImportOptions& options = {},
             ImportReport* report = nullptr);

}  // namespace delpsc
