// `delpsc import IN.(off|obj|stl|ply) -o OUT.psc.json [--angle DEG]`
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "psc/errors.h"
#include "psc/import_surface.h"
#include "psc/psc_json.h"
#include "psc/validate.h"

namespace delpsc::cli {
namespace {

struct ImportArgs {
  std::string input;
  std::string output;
  ImportOptions options;
};

int run_import(const ImportArgs& args) {
  if (!is_surface_file(args.input))
    throw InputError("import-format", args.input, args.input + ": import reads .off, .obj, .stl or .ply surface meshes");
  ImportReport rep;
  Psc psc = import_surface(args.input, args.options, &rep);
  require_valid(psc);  // nothing is written for an invalid result
  write_psc_json(psc, args.output);
  std::cout << args.input << ": " << rep.input_vertices << " vertices, " << rep.input_triangles << " triangles";
  if (rep.merged_vertices) std::cout << " (" << rep.merged_vertices << " duplicate vertices welded)";
  if (rep.dropped_triangles) std::cout << " (" << rep.dropped_triangles << " degenerate or repeated triangles dropped)";
  std::cout << "\n  features at " << args.options.angle_deg << " deg: " << rep.sharp_edges << " sharp, "
            << rep.boundary_edges << " boundary, " << rep.nonmanifold_edges << " non-manifold edges\n"
            << "  PSC: " << rep.corners << " corners, " << rep.curves << " curves, " << rep.patches << " patches, "
            << rep.volumes << " volumes" << (rep.closed ? "" : " (the surface is not closed: no volume)") << "\n"
            << "  wrote " << args.output << "\n";
  return kExitOk;
}

}  // namespace

void add_import_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* sub = app.add_subcommand("import", "Import a triangle mesh as a PSC: sharp edges become curves, "
                                               "their junctions corners, the regions between them patches");
  sub->add_option("input", args->input, "surface mesh (.off, .obj, .stl, .ply)")->required();
  sub->add_option("-o,--output", args->output, "output .psc.json")->required();
  sub->add_option("--angle", args->options.angle_deg,
                  "an edge is sharp when its faces' normals differ by more than this (degrees)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--turn", args->options.turn_deg,
                  "a curve vertex turning by more than this (degrees) becomes a corner")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  sub->callback([&action, args] { action = [args] { return run_import(*args); }; });
}

}  // namespace delpsc::cli
