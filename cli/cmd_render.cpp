// `delpsc render MESH -o OUT.png [--cut]`: a picture of a mesh (VTK,
// offscreen). Without a display, run it as `xvfb-run -a delpsc render ...`.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "psc/errors.h"
#include "psc/mesh_io.h"
#include "reports/render.h"

namespace delpsc::cli {
namespace {

struct RenderArgs {
  std::string mesh;
  std::string output;
  bool cut = false;
  RenderOptions options;
};

int run_render(RenderArgs args) {
  const StratifiedMesh mesh = read_mesh(args.mesh);
  args.options.kind = args.cut ? RenderKind::Cut : RenderKind::Surface;
  render_png(mesh, args.output, args.options);
  std::cout << "wrote " << args.output << "\n";
  return kExitOk;
}

}  // namespace

void add_render_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Draw a mesh to PNG: surface coloured by patch with curves and "
                                               "corners, or (--cut) the tetrahedra behind a cut plane");
  sub->add_option("mesh", args->mesh, "mesh (.vtu, .msh or .mesh)")->required();
  sub->add_option("-o,--output", args->output, "output .png")->required();
  sub->add_flag("--cut", args->cut, "cut through the tetrahedra instead of the surface");
  sub->add_option("--size", args->options.width, "image width in pixels (height is 3/4 of it)")
      ->capture_default_str()
      ->check(CLI::Range(64, 4096))
      ->each([args](const std::string&) { args->options.height = args->options.width * 3 / 4; });
  sub->add_option("--azimuth", args->options.azimuth_deg, "camera azimuth (degrees)")->capture_default_str();
  sub->add_option("--elevation", args->options.elevation_deg, "camera elevation (degrees)")->capture_default_str();
  sub->callback([&action, args] { action = [args] { return run_render(*args); }; });
}

}  // namespace delpsc::cli
