// `delpsc peer (tetgen|cgal) IN -o OUT.(vtu|mesh)`: mesh a PSC with another
// mesher, for comparisons and for checking its output with `delpsc verify`.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "peers/cgal_mesh3.h"
#include "peers/tetgen.h"
#include "psc/errors.h"
#include "psc/import_surface.h"
#include "psc/mesh_io.h"

namespace delpsc::cli {
namespace {

struct PeerArgs {
  std::string tool;
  std::string input;
  std::string output;
  double lambda = 0;
  double lambda_rel = 0.05;
  double rho = 2.0;
  double angle = 60;
  double time_limit = 600;
};

int run_peer(const PeerArgs& args) {
  mesh_format_from_path(args.output);  // fail on a bad extension before meshing
  ImportOptions import;
  import.angle_deg = args.angle;
  const Psc psc = load_psc(args.input, import);
  const double lambda = args.lambda > 0 ? args.lambda : args.lambda_rel * bounding_box(psc.vertices).diagonal();
  PeerRun run;
  if (args.tool == "tetgen") {
    TetgenOptions o;
    o.radius_edge = args.rho;
    o.time_limit_s = args.time_limit;
    // TetGen bounds tet volume; match CGAL's cell_size (circumradius
    // lambda): a regular tet of circumradius r has volume 8 r^3 / (9 sqrt 3).
    o.max_volume = 8 * lambda * lambda * lambda / (9 * 1.7320508075688772);
    run = run_tetgen_on_psc(psc, o);
  } else {
    run = run_cgal_mesh3(psc, CgalMesh3Options::matched(lambda, args.rho, args.angle));
  }
  if (!run.ok) {
    std::cerr << "delpsc: " << run.tool << " failed: " << run.message << "\n";
    return kExitCheckFailed;
  }
  write_mesh(run.mesh, args.output);
  std::cout << run.tool << " (" << run.command << "): " << run.mesh.points.size() << " vertices, "
            << run.mesh.triangles.size() << " boundary triangles, " << run.mesh.tets.size() << " tetrahedra in "
            << run.seconds << " s, peak " << run.peak_rss_kb / 1024 << " MiB\n  wrote " << args.output
            << " (labels are " << run.tool << "'s: verify assigns cells by geometry)\n";
  return kExitOk;
}

}  // namespace

void add_peer_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<PeerArgs>();
  CLI::App* sub = app.add_subcommand("peer", "Mesh a PSC with another mesher (TetGen or CGAL Mesh_3) for comparison");
  sub->add_option("tool", args->tool, "tetgen or cgal")->required()->check(CLI::IsMember({"tetgen", "cgal"}));
  sub->add_option("input", args->input, "PSC (.psc.json) or surface (.off, .obj, .stl, .ply)")->required();
  sub->add_option("-o,--output", args->output, "output mesh (.vtu or .mesh)")->required();
  auto* l = sub->add_option("--lambda", args->lambda, "size bound (absolute units)")->check(CLI::PositiveNumber);
  sub->add_option("--lambda-rel", args->lambda_rel, "size bound as a fraction of the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 10.0))
      ->excludes(l);
  sub->add_option("--rho", args->rho, "radius-edge ratio bound of tetrahedra (> 1)")
      ->capture_default_str()
      ->check(CLI::Range(1.0001, 100.0));
  sub->add_option("--angle", args->angle, "feature angle (degrees)")->capture_default_str()->check(CLI::Range(0.0, 180.0));
  sub->add_option("--time-limit", args->time_limit, "seconds before TetGen is killed")->capture_default_str();
  sub->callback([&action, args] { action = [args] { return run_peer(*args); }; });
}

}  // namespace delpsc::cli
