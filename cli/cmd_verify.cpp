// `delpsc verify IN.psc.json MESH(.vtu|.msh|.mesh) [--checks LIST] [--json OUT.json]`:
// the independent checkers (verify/verify.h). A table on stdout, the full
// report as JSON; exit 0 when every requested check passes, 1 when one fails, 4 when
// none fails but one is undecided.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "certify/certificate.h"
#include "cli/commands.h"
#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "psc/import_surface.h"
#include "psc/mesh_io.h"
#include "verify/verify.h"

namespace delpsc::cli {
namespace {

struct VerifyArgs {
  std::string psc;
  std::string mesh;
  std::string checks;  // comma-separated; empty = all
  std::string json;
  std::string certificate;  // re-check a delivered mesh against it
  VerifyOptions options;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

nlohmann::json read_certificate(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("file-readable", path, "cannot open " + path);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError("certificate-format", path, path + " is not JSON");
  return j;
}

int run_verify(VerifyArgs args) {
  args.options.checks = split_list(args.checks);
  nlohmann::json certificate;
  if (!args.certificate.empty()) {
    certificate = read_certificate(args.certificate);
    args.options.checks = certificate_checks(certificate);  // judge again with the same checks
  }
  ImportOptions import;  // a surface input is imported as the certified run imported it
  if (certificate.contains("parameters") && certificate["parameters"].contains("angle"))
    import.angle_deg = certificate["parameters"]["angle"].get<double>();
  const Psc psc = load_psc(args.psc, import);
  const StratifiedMesh mesh = read_mesh(args.mesh);
  const VerifyReport report = verify_mesh(psc, mesh, args.options);
  std::cout << args.mesh << " against " << args.psc << "\n" << report_to_table(report);
  if (!certificate.is_null()) {
    const std::vector<std::string> diffs = certificate_differences(certificate, args.psc, args.mesh, report);
    for (const std::string& d : diffs) std::cout << "certificate: differs: " << d << "\n";
    if (!diffs.empty()) {
      std::cerr << "delpsc verify: " << args.mesh << " does not match " << args.certificate << " (" << diffs.size()
                << " differences)\n";
      return kExitCheckFailed;
    }
    std::cout << "certificate: " << args.certificate << " matches (hashes, every check's verdict and figures)\n";
  }
  if (!args.json.empty()) {
    nlohmann::json j = report_to_json(report);
    j["psc"] = args.psc;
    j["mesh"] = args.mesh;
    write_text_atomically(args.json, j.dump(2) + "\n");
    std::cout << "wrote " << args.json << "\n";
  }
  switch (report.verdict()) {
    case CheckStatus::Pass: return kExitOk;
    case CheckStatus::Undecided: return kExitUndecided;
    default: return kExitCheckFailed;
  }
}

}  // namespace

void add_verify_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* sub = app.add_subcommand("verify", "Check a stratified mesh against its PSC: vertices, manifold, boundary, "
                                               "topology, tbp, quality (independent of the mesher)");
  sub->add_option("psc", args->psc, "the input PSC (.psc.json, or a surface to import)")->required();
  sub->add_option("mesh", args->mesh, "the mesh (.vtu, .msh, .mesh; a foreign .msh or .mesh is assigned by geometry)")->required();
  sub->add_option("--checks", args->checks, "comma-separated subset of vertices,manifold,boundary,topology,tbp,quality");
  sub->add_option("--json", args->json, "write the full report as JSON here");
  sub->add_option("--certificate", args->certificate,
                  "re-check a delivered mesh against its certificate (delpsc mesh --certify): hashes of both files, "
                  "every check's verdict and figures; exit 1 on any difference");
  sub->add_option("--tolerance", args->options.tolerance_rel,
                  "a vertex lies on an element within this fraction of the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--max-findings", args->options.max_findings, "findings listed per check")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--max-radius-edge", args->options.quality.max_radius_edge, "quality: fail above (0 = off)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--min-dihedral", args->options.quality.min_dihedral_deg, "quality: fail below, degrees (0 = off)")
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--min-angle", args->options.quality.min_triangle_angle_deg, "quality: fail below, degrees (0 = off)")
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--max-hausdorff", args->options.quality.max_hausdorff_rel,
                  "quality: fail above, fraction of the diagonal (0 = off)")
      ->check(CLI::NonNegativeNumber);
  sub->callback([&action, args] { action = [args] { return run_verify(*args); }; });
}

}  // namespace delpsc::cli
