// `delpsc mesh IN [-o OUT(.vtu|.msh|.mesh)] [--lambda L | --lambda-rel R] [--rho RHO]
//  [--facet-angle DEG] [--surface-only] [--max-vertices N] [--time-limit S] [--report OUT.json] [--quiet]`
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "certify/certificate.h"
#include "cli/commands.h"
#include "cli/mesh_progress.h"
#include "harness/peak_memory.h"
#include "mesher/delpsc_mesher.h"
#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "psc/import_surface.h"
#include "psc/mesh_io.h"

namespace delpsc::cli {
namespace {

struct MeshArgs {
  std::string input, output, report;
  double lambda = 0;
  bool quiet = false;
  bool no_exude = false;
  bool no_relocate = false;
  bool no_steiner = false;
  bool certify = false;
  int max_refinements = 3;
  std::string refine = "local";
  MeshParameters params;
  ImportOptions import;
};

// No -o: the input's name with .vtu, in the input's folder.
std::string default_mesh_output(const std::string& input) {
  const std::filesystem::path in(input);
  std::string stem = in.filename().string();
  for (const char* ext : {".psc.json", ".json", ".off", ".obj", ".stl", ".ply"})
    if (stem.size() > std::strlen(ext) && stem.compare(stem.size() - std::strlen(ext), std::string::npos, ext) == 0) {
      stem.resize(stem.size() - std::strlen(ext));
      break;
    }
  return (in.parent_path() / (stem + ".vtu")).string();
}

// What the user asked for, as the certificate records it.
nlohmann::json parameters_json(const MeshArgs& args, const MeshParameters& params) {
  nlohmann::json j = {{"rho", params.criteria.rho},
                      {"sliver_bound", params.criteria.sliver_bound},
                      {"ball_normal_deg", params.protection.normal_bound_deg},
                      {"relocate", params.relocate},
                      {"steiner", params.steiner},
                      {"exude", params.exude},
                      {"exude_share", params.budgets.exude_time_share},
                      {"surface_only", params.surface_only},
                      {"angle", args.import.angle_deg},
                      {"max_vertices", params.budgets.max_vertices},
                      {"time_limit", params.budgets.time_limit_s},
                      {"max_refinements", args.max_refinements},
                      {"refinement", args.refine}};
  if (params.criteria.lambda > 0) j["lambda"] = params.criteria.lambda;
  else j["lambda_rel"] = params.criteria.lambda_rel;
  return j;
}

// --certify: mesh, judge the written mesh, refine (around the failures or
// everywhere) until certified or out of refinements; OUT.certificate.json
// says what was reached.
int run_certified_mesh(const MeshArgs& args, const Psc& psc, const MeshParameters& params) {
  CertifyOptions options;
  options.params = params;
  options.params.progress = nullptr;
  options.max_refinements = args.max_refinements;
  options.refinement = args.refine == "halve" ? Refinement::Halve : Refinement::Local;
  options.on_attempt = [&args](const CertifyAttempt& a) {
    if (args.quiet) return;
    std::cerr << "certify: lambda " << a.lambda << ", " << a.zones << " zones: " << a.vertices << " vertices, "
              << a.verdict << " ("
              << a.mesh_seconds << " s meshing, " << a.verify_seconds << " s judging)\n";
  };
  const CertifyResult result = certify_mesh(psc, args.output, options);
  const std::string certificate_path = args.output + ".certificate.json";
  const nlohmann::json certificate = make_certificate(args.input, args.output, parameters_json(args, params), result);
  write_text_atomically(certificate_path, certificate.dump(2) + "\n");
  if (!args.report.empty())
    write_text_atomically(args.report, mesh_report_json(psc, options.params, result.mesh).dump(2) + "\n");
  if (!result.certified) {
    std::cerr << "delpsc mesh: " << result.message << "\n  wrote " << args.output << " and " << certificate_path
              << " (not certified)\n";
    return kExitCheckFailed;
  }
  if (!args.quiet)
    std::cout << args.input << ": certified at lambda " << result.attempts.back().lambda << " after "
              << result.attempts.size() - 1 << " refinement(s): " << result.mesh.mesh.points.size() << " points\n"
              << report_to_table(result.report) << "  wrote " << args.output << " and " << certificate_path << "\n";
  return kExitOk;
}

int run_mesh(MeshArgs& args) {
  const bool output_named = !args.output.empty();
  if (!output_named) args.output = default_mesh_output(args.input);
  mesh_format_from_path(args.output);  // a bad extension fails before meshing
  const Psc psc = load_psc(args.input, args.import);
  MeshParameters params = args.params;
  if (args.lambda > 0) params.criteria.lambda = args.lambda;
  params.exude = !args.no_exude;
  params.relocate = !args.no_relocate;
  params.steiner = !args.no_steiner;
  const double lambda = params.criteria.lambda > 0 ? params.criteria.lambda
                                                   : params.criteria.lambda_rel * bounding_box(psc.vertices).diagonal();
  if (args.certify) return run_certified_mesh(args, psc, params);
  MeshProgressLine line(stderr, isatty(fileno(stderr)) != 0, expected_vertices(psc, lambda, params.surface_only));
  if (!args.quiet) params.progress = [&line](const MeshProgress& p) { line.update(p); };
  // The process's peak before meshing (executable, libraries, the input):
  // the bench takes it off to show the meshing's own memory per vertex.
  const long start_kb = peak_rss_kb();
  const MeshResult result = mesh_psc(psc, params);
  line.finish();
  // The report (and its peak memory) before writing: the figures are the
  // meshing's, as the peers' are, not the file writer's.
  nlohmann::json report = mesh_report_json(psc, params, result);
  report["peak_rss_start_kb"] = start_kb;
  write_mesh(result.mesh, args.output);
  if (!args.report.empty()) write_text_atomically(args.report, report.dump(2) + "\n");
  if (!args.quiet) {
    const auto& c = report["counts"];
    std::cout << args.input << ": " << c["points"] << " points (" << c["weighted_points"] << " weighted), "
              << c["edges"] << " curve edges, " << c["triangles"] << " triangles, " << c["tetrahedra"]
              << " tetrahedra; lambda " << result.stats.lambda << ", " << report["seconds"]["total"]
              << " s\n  wrote " << args.output << (output_named ? "" : " (no -o: next to the input)")
              << (args.report.empty() ? "" : " and " + args.report) << "\n";
  }
  if (result.status != MeshStatus::Ok) {
    std::cerr << "delpsc mesh: budget exhausted: " << result.message << " (the mesh reached so far was written)\n";
    return kExitCheckFailed;
  }
  return kExitOk;
}

}  // namespace

void add_mesh_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<MeshArgs>();
  CLI::App* sub = app.add_subcommand("mesh", "Mesh a PSC with DelPSC: every curve, patch and volume gets its "
                                             "restricted Delaunay complex");
  sub->add_option("input", args->input, "the PSC (.psc.json) or a surface to import (.off, .obj, .stl, .ply)")
      ->required();
  sub->add_option("-o,--output", args->output,
                  "output mesh (.vtu or Gmsh .msh, with weights, or Medit .mesh); default: the input's name with .vtu, next to it");
  auto* lam = sub->add_option("--lambda", args->lambda, "size bound lambda, in the input's units")
                  ->check(CLI::PositiveNumber);
  sub->add_option("--lambda-rel", args->params.criteria.lambda_rel, "size bound as a fraction of the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->excludes(lam);
  sub->add_option("--rho", args->params.criteria.rho, "radius-edge bound rho0 for tetrahedra (> 1)")
      ->capture_default_str()
      ->check(CLI::Range(1.0 + 1e-9, 1e9));
  sub->add_flag("--surface-only", args->params.surface_only, "stop after the surface (no tetrahedra)");
  sub->add_option("--sliver-bound", args->params.criteria.sliver_bound,
                  "sliver exudation works on tetrahedra with a dihedral angle below this (degrees)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 70.0));
  sub->add_option("--facet-angle", args->params.criteria.facet_angle,
                  "refine surface triangles with an angle below this (degrees; 0 = off, up to about 30)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 35.0));
  sub->add_option("--ball-normal-deg", args->params.protection.normal_bound_deg,
                  "protecting balls shrink until the normals of each incident patch vary by at most this "
                  "within twice their radius (degrees; 0 = off; protection property 3(a))")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  sub->add_flag("--no-relocate", args->no_relocate, "no relocation of the volume points of slivers");
  sub->add_flag("--no-steiner", args->no_steiner, "no Steiner volume points in the slivers left");
  sub->add_flag("--no-exude", args->no_exude, "no sliver exudation");
  sub->add_option("--exude-share", args->params.budgets.exude_time_share,
                  "sliver exudation stops after this share of the time spent before it")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--max-vertices", args->params.budgets.max_vertices, "vertex budget")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--time-limit", args->params.budgets.time_limit_s, "time budget in seconds")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--angle", args->import.angle_deg, "feature angle when importing a surface (degrees)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--report", args->report, "write the JSON run report here");
  auto* certify = sub->add_flag("--certify", args->certify,
                                "judge the mesh with every check and refine until it is certified; writes "
                                "OUT.certificate.json (exit 1 when not certified within --max-refinements)");
  sub->add_option("--max-refinements", args->max_refinements, "with --certify: refinement rounds at most")
      ->capture_default_str()
      ->check(CLI::Range(0, 20))
      ->needs(certify);
  sub->add_option("--refine", args->refine,
                  "with --certify: halve lambda around the failing findings (local) or everywhere (halve)")
      ->capture_default_str()
      ->check(CLI::IsMember({"local", "halve"}))
      ->needs(certify);
  sub->add_flag("--quiet", args->quiet, "no progress line and no summary");
  sub->callback([&action, args] { action = [args] { return run_mesh(*args); }; });
}

}  // namespace delpsc::cli
