// `delpsc info FILE`: counts per stratum, bounding box, validation verdict,
// for a PSC (.psc.json or a surface to import) or a mesh (.vtu, .msh, .mesh).
#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "psc/errors.h"
#include "psc/import_surface.h"
#include "psc/mesh_io.h"
#include "psc/psc_json.h"
#include "psc/validate.h"

namespace delpsc::cli {
namespace {

struct InfoArgs {
  std::string file;
  bool json = false;
};

bool is_mesh_file(const std::string& path) {
  try {
    mesh_format_from_path(path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

nlohmann::json psc_summary(const Psc& psc, const ValidationResult& verdict) {
  using nlohmann::json;
  size_t triangles = 0;
  for (const Patch& p : psc.patches) triangles += p.triangles.size();
  const Box3 box = bounding_box(psc.vertices);
  json violations = json::array();
  for (const Violation& v : verdict.violations) violations.push_back(v.message);
  return json{{"kind", "psc"},
              {"name", psc.name},
              {"vertices", psc.vertices.size()},
              {"corners", psc.corners.size()},
              {"curves", psc.curves.size()},
              {"patches", psc.patches.size()},
              {"volumes", psc.volumes.size()},
              {"input_triangles", triangles},
              {"bounding_box", {{"min", box.min}, {"max", box.max}, {"diagonal", box.diagonal()}}},
              {"valid", verdict.ok()},
              {"violations_total", verdict.total},
              {"violations", violations}};
}

void print_box(const nlohmann::json& box) {
  std::cout << "  bounding box: [" << box["min"][0] << ", " << box["min"][1] << ", " << box["min"][2] << "] - ["
            << box["max"][0] << ", " << box["max"][1] << ", " << box["max"][2] << "]\n";
}

int run_info(const InfoArgs& args) {
  if (is_mesh_file(args.file)) {
    const nlohmann::json s = mesh_summary(read_mesh(args.file));
    if (args.json) {
      std::cout << s.dump(2) << "\n";
      return kExitOk;
    }
    std::cout << args.file << ": stratified mesh\n"
              << "  points: " << s["points"] << " (" << s["weighted_points"] << " weighted)\n"
              << "  corners: " << s["corners"] << ", edges: " << s["edges"] << " on " << s["edges_per_curve"].size()
              << " curves, triangles: " << s["triangles"] << " on " << s["triangles_per_patch"].size()
              << " patches, tetrahedra: " << s["tetrahedra"] << " in " << s["tetrahedra_per_volume"].size()
              << " volumes\n";
    print_box(s["bounding_box"]);
    if (!s["has_weights"].get<bool>()) std::cout << "  no weights in this file (the tbp check cannot run on it)\n";
    if (!s["labels_trusted"].get<bool>()) std::cout << "  labels are not delpsc's: checkers assign cells by geometry\n";
    for (const auto& note : s["reader_notes"]) std::cout << "  " << note.get<std::string>() << "\n";
    return kExitOk;
  }
  const Psc psc = is_surface_file(args.file) ? import_surface(args.file) : read_psc_json(args.file);
  const ValidationResult verdict = validate(psc);
  const nlohmann::json s = psc_summary(psc, verdict);
  if (args.json) {
    std::cout << s.dump(2) << "\n";
  } else {
    std::cout << args.file << ": PSC" << (psc.name.empty() ? "" : " '" + psc.name + "'") << "\n"
              << "  vertices: " << s["vertices"] << ", input triangles: " << s["input_triangles"] << "\n"
              << "  corners (D0): " << s["corners"] << ", curves (D1): " << s["curves"] << ", patches (D2): "
              << s["patches"] << ", volumes (D3): " << s["volumes"] << "\n";
    print_box(s["bounding_box"]);
    if (verdict.ok()) {
      std::cout << "  valid: every rule of psc-format.md holds\n";
    } else {
      std::cout << "  INVALID: " << verdict.total << " rule violations\n";
      for (const Violation& v : verdict.violations) std::cout << "    " << v.message << "\n";
    }
  }
  if (!verdict.ok())
    std::cerr << "delpsc: error: " << args.file << " is not a valid PSC (" << verdict.total
              << " rule violations; first: " << verdict.violations.front().message << ")\n";
  return verdict.ok() ? kExitOk : kExitBadInput;
}

}  // namespace

void add_info_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* sub = app.add_subcommand("info", "Summarise a PSC (.psc.json, .off, .obj, .stl, .ply) or a mesh "
                                             "(.vtu, .msh, .mesh): counts per stratum, bounding box, validation verdict");
  sub->add_option("file", args->file, "the file to describe")->required();
  sub->add_flag("--json", args->json, "print the summary as JSON");
  sub->callback([&action, args] { action = [args] { return run_info(*args); }; });
}

}  // namespace delpsc::cli
