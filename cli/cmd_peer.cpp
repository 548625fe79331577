// `delpsc peer (tetgen|cgal) IN -o OUT.(vtu|mesh)`: mesh a PSC with another
// mesher, for comparisons and for checking its output with `delpsc verify`.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "peers/cgal_mesh3.h"
#include "peers/gmsh.h"
#include "peers/rt3_ceiling.h"
#include "peers/tetgen.h"
#include "psc/atomic_file.h"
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
  std::string report;  // JSON run report
};

// TetGen bounds tet volume; match CGAL's cell_size (circumradius lambda): a
// regular tet of circumradius r has volume 8 r^3 / (9 sqrt 3).
TetgenOptions tetgen_options(const PeerArgs& args, double lambda) {
  TetgenOptions o;
  o.radius_edge = args.rho;
  o.time_limit_s = args.time_limit;
  o.max_volume = 8 * lambda * lambda * lambda / (9 * 1.7320508075688772);
  return o;
}

// Gmsh's size is a target edge length. DelPSC's surface Delaunay balls of
// radius up to lambda make edges up to sqrt(3) lambda; 1.5 lambda gives Gmsh
// about DelPSC's vertex count (fandisk at lambda-rel 0.015: 4.7k and 4.3k).
GmshOptions gmsh_options(const PeerArgs& args, double lambda) {
  GmshOptions o;
  o.size = 1.5 * lambda;
  o.feature_angle_deg = args.angle;
  o.hxt = args.tool == "gmsh-hxt";
  o.time_limit_s = args.time_limit;
  return o;
}

double size_bound(const PeerArgs& args, const std::vector<Point3>& points) {
  return args.lambda > 0 ? args.lambda : args.lambda_rel * bounding_box(points).diagonal();
}

int run_peer(const PeerArgs& args) {
  mesh_format_from_path(args.output);  // fail on a bad extension before meshing
  PeerRun run;
  double lambda = 0;
  if (args.tool == "rt3-ceiling") {
    // Not a mesher: CGAL's regular triangulation inserting a mesh's own points.
    const StratifiedMesh points = read_mesh(args.input);
    lambda = size_bound(args, points.points);
    run = run_rt3_ceiling(points);
  } else if (args.tool == "tetgen-surface") {
    // Volume refinement on a given boundary (e.g. DelPSC's own surface).
    const StratifiedMesh surface = read_mesh(args.input);
    if (surface.triangles.empty()) throw InputError("peer-input", args.input, args.input + " has no triangles to keep");
    lambda = size_bound(args, surface.points);
    run = run_tetgen_on_surface(surface, tetgen_options(args, lambda));
  } else {
    ImportOptions import;
    import.angle_deg = args.angle;
    const Psc psc = load_psc(args.input, import);
    lambda = size_bound(args, psc.vertices);
    if (args.tool == "tetgen") run = run_tetgen_on_psc(psc, tetgen_options(args, lambda));
    else if (args.tool == "tetgen-keep") run = run_tetgen_on_psc(psc, tetgen_options(args, lambda), true);
    else if (args.tool == "gmsh" || args.tool == "gmsh-hxt") run = run_gmsh_on_psc(psc, gmsh_options(args, lambda));
    else if (args.tool == "cgal") run = run_cgal_mesh3(psc, CgalMesh3Options::matched(lambda, args.rho, args.angle));
    else if (args.tool == "cgal-opt") run = run_cgal_mesh3(psc, CgalMesh3Options::optimised(lambda, args.rho, args.angle));
    else run = run_cgal_mesh3(psc, CgalMesh3Options::sized(lambda, args.rho, args.angle));
  }
  const nlohmann::json report = {{"tool", run.tool},       {"command", run.command},
                                 {"status", run.ok ? "ok" : "failed"}, {"message", run.message},
                                 {"lambda", lambda},        {"rho", args.rho},
                                 {"seconds", run.seconds},  {"seconds_setup", run.seconds_setup},
                                 {"seconds_optimise", run.seconds_optimise},
                                 {"peak_rss_kb", run.peak_rss_kb}, {"peak_rss_start_kb", run.peak_rss_start_kb},
                                 {"counts", mesh_summary(run.mesh)}};
  if (!args.report.empty()) write_text_atomically(args.report, report.dump(1) + "\n");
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
  CLI::App* sub = app.add_subcommand("peer", "Mesh a PSC with another mesher (TetGen, CGAL Mesh_3 or Gmsh) for comparison");
  sub->add_option("tool", args->tool,
                  "tetgen (TetGen -pq on the input's triangles); tetgen-keep (-pYq: the input's triangles kept); "
                  "tetgen-surface (TetGen -pY keeping the triangles of a mesh); cgal (Mesh_3: facet size lambda, "
                  "edge size 0.7 lambda, facet angle 25, facet distance lambda/10, radius-edge rho, no cell size, as "
                  "DelPSC); cgal-opt (cgal plus CGAL's perturb and exude); cgal-sized (cgal plus cell size lambda); gmsh "
                  "(Gmsh: the surface classified by --angle, remeshed at edge length 1.5 lambda, Delaunay 3D); gmsh-hxt "
                  "(the same with HXT); rt3-ceiling (not a mesher: CGAL's Regular_triangulation_3 inserting a mesh's "
                  "weighted points in spatial order, the ceiling of an insertion rate)")
      ->required()
      ->check(CLI::IsMember({"tetgen", "tetgen-keep", "cgal", "cgal-opt", "cgal-sized", "tetgen-surface", "gmsh", "gmsh-hxt",
                                    "rt3-ceiling"}));
  sub->add_option("input", args->input, "PSC (.psc.json) or surface (.off, .obj, .stl, .ply); a mesh for tetgen-surface and rt3-ceiling")
      ->required();
  sub->add_option("-o,--output", args->output, "output mesh (.vtu, .msh or .mesh)")->required();
  auto* l = sub->add_option("--lambda", args->lambda, "size bound (absolute units)")->check(CLI::PositiveNumber);
  sub->add_option("--lambda-rel", args->lambda_rel, "size bound as a fraction of the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 10.0))
      ->excludes(l);
  sub->add_option("--rho", args->rho, "radius-edge ratio bound of tetrahedra (> 1)")
      ->capture_default_str()
      ->check(CLI::Range(1.0001, 100.0));
  sub->add_option("--angle", args->angle, "feature angle (degrees)")->capture_default_str()->check(CLI::Range(0.0, 180.0));
  sub->add_option("--time-limit", args->time_limit, "seconds before TetGen or Gmsh is killed")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--report", args->report, "write a JSON run report (tool, switches, seconds, peak memory, counts)");
  sub->callback([&action, args] { action = [args] { return run_peer(*args); }; });
}

}  // namespace delpsc::cli
