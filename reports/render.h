// Pictures of a stratified mesh for the reports, rendered offscreen with VTK
// (under Xvfb where no display exists: see `delpsc render`).
#pragma once

#include <string>

#include "psc/stratified_mesh.h"

namespace delpsc {

enum class RenderKind {
  Surface,  // patch triangles coloured by patch, curve edges dark, corners red
  Cut,      // tetrahedra on one side of a plane through the centre, coloured by volume
};

struct RenderOptions {
  RenderKind kind = RenderKind::Surface;
  int width = 800;
  int height = 600;
  double azimuth_deg = 35;    // camera turn about the vertical axis
  double elevation_deg = 25;  // camera tilt
  int cut_axis = 0;           // Cut: the plane's normal axis (0 = x)
};

// Renders to a PNG file (atomically). Throws InputError when the mesh has
// nothing to show for the kind, or std::runtime_error when VTK cannot open a
// rendering context (no display: run under xvfb-run).
void render_png(const StratifiedMesh& mesh, const std::string& png_path, const RenderOptions& options = {});

}  // namespace delpsc
