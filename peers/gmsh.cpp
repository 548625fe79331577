#include "peers/gmsh.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "harness/child_process.h"
#include "psc/errors.h"
#include "psc/mesh_io.h"

namespace delpsc {
namespace {

// "" when no folder could be made.
std::string make_workdir(const std::string& wanted) {
  if (!wanted.empty()) return wanted;
  char templ[] = "/tmp/delpsc-gmsh-XXXXXX";
  const char* dir = ::mkdtemp(templ);
  return dir ? dir : "";
}

bool write_stl(const std::string& path, const Psc& psc) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "solid delpsc\n");
  for (const Patch& p : psc.patches)
    for (const auto& t : p.triangles) {
      std::fprintf(f, "facet normal 0 0 0\nouter loop\n");
      for (int v : t) std::fprintf(f, "vertex %.17g %.17g %.17g\n", psc.vertices[v][0], psc.vertices[v][1], psc.vertices[v][2]);
      std::fprintf(f, "endloop\nendfacet\n");
    }
  std::fprintf(f, "endsolid delpsc\n");
  return std::fclose(f) == 0;
}

// The script Gmsh runs in batch mode: classify, reparametrize, one volume,
// size, algorithm, one thread (as every other tool in the bench), save 4.1.
std::string script(const GmshOptions& o) {
  char text[1024];
  std::snprintf(text, sizeof text,
                "Merge \"in.stl\";\n"
                "ClassifySurfaces{%.17g * Pi / 180, 1, 1, Pi};\n"
                "CreateGeometry;\n"
                "Surface Loop(1) = Surface{:};\n"
                "Volume(1) = {1};\n"
                "Physical Volume(1) = {1};\n"
                "Physical Surface(1) = Surface{:};\n"
                "General.NumThreads = 1;\n"
                "Mesh.MeshSizeMax = %.17g;\n"
                "Mesh.Algorithm3D = %d;\n"
                "Mesh 3;\n"
                "Mesh.MshFileVersion = 4.1;\n"
                "Save \"out.msh\";\n",
                o.feature_angle_deg, o.size, o.hxt ? 10 : 1);
  return text;
}

std::string describe_switches(const GmshOptions& o) {
  char text[256];
  std::snprintf(text, sizeof text, "gmsh in.geo - (STL, ClassifySurfaces %g deg, CreateGeometry, MeshSizeMax %.6g, %s, 1 thread)",
                o.feature_angle_deg, o.size, o.hxt ? "Algorithm3D 10 HXT" : "Algorithm3D 1 Delaunay");
  return text;
}

}  // namespace

PeerRun run_gmsh_on_psc(const Psc& psc, const GmshOptions& options) {
  PeerRun run;
  run.tool = options.hxt ? "gmsh-hxt" : "gmsh";
  run.command = describe_switches(options);
  if (psc.volumes.size() != 1) {
    run.message = "the gmsh peer meshes one volume bounded by the patches; this PSC has " +
                  std::to_string(psc.volumes.size());
    return run;
  }
  const std::string dir = make_workdir(options.workdir);
  if (dir.empty()) {
    run.message = "cannot make a temporary folder for Gmsh";
    return run;
  }
  std::FILE* geo = std::fopen((dir + "/in.geo").c_str(), "w");
  const bool written = geo && std::fputs(script(options).c_str(), geo) >= 0 && std::fclose(geo) == 0;
  if (!written || !write_stl(dir + "/in.stl", psc)) {
    run.message = "cannot write Gmsh's input in " + dir;
    return run;
  }
  ChildLimits limits;
  limits.seconds = options.time_limit_s;
  limits.memory_mb = options.memory_limit_mb;
  const ChildResult child = run_child({options.binary, "in.geo", "-"}, limits, dir);
  run.seconds = child.seconds;
  run.peak_rss_kb = child.peak_rss_kb;
  const bool exited = child.outcome == ChildResult::Outcome::Exited && child.exit_code == 0;
  if (!exited || !std::filesystem::exists(dir + "/out.msh")) {
    const std::string& said = child.err.empty() ? child.out : child.err;
    run.message = "gmsh " + child.describe() + (said.empty() ? "" : ": " + said.substr(said.size() > 400 ? said.size() - 400 : 0));
  } else {
    try {
      run.mesh = read_mesh(dir + "/out.msh");
      run.mesh.labels_trusted = false;
      run.mesh.has_weights = false;
      run.ok = !run.mesh.tets.empty();
      if (!run.ok) run.message = "gmsh wrote no tetrahedra";
    } catch (const InputError& e) {
      run.message = std::string("gmsh's output could not be read: ") + e.what();
    }
  }
  if (options.workdir.empty()) std::filesystem::remove_all(dir);
  return run;
}

}  // namespace delpsc
