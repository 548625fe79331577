#include "peers/tetgen.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "harness/child_process.h"

namespace delpsc {
namespace {

struct Facet {
  std::array<int, 3> v;
  int marker;
};

std::string make_workdir(const std::string& wanted) {
  if (!wanted.empty()) return wanted;
  char templ[] = "/tmp/delpsc-tetgen-XXXXXX";
  const char* dir = ::mkdtemp(templ);
  return dir ? dir : "/tmp";
}

void write_smesh(const std::string& path, const std::vector<Point3>& points, const std::vector<Facet>& facets) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return;
  std::fprintf(f, "# written by delpsc: nodes, facets with markers, no holes, no regions\n");
  std::fprintf(f, "%zu 3 0 0\n", points.size());
  for (size_t i = 0; i < points.size(); ++i)
    std::fprintf(f, "%zu %.17g %.17g %.17g\n", i, points[i][0], points[i][1], points[i][2]);
  std::fprintf(f, "%zu 1\n", facets.size());
  for (const Facet& t : facets) std::fprintf(f, "3 %d %d %d %d\n", t.v[0], t.v[1], t.v[2], t.marker);
  std::fprintf(f, "0\n0\n");
  std::fclose(f);
}

// Reads TetGen's zero-based (-z) .node/.ele/.face. False when a file is
// missing or short.
bool read_outputs(const std::string& base, StratifiedMesh& mesh) {
  std::ifstream node(base + ".node"), ele(base + ".ele"), face(base + ".face");
  if (!node || !ele || !face) return false;
  long n = 0, dim = 0, attrs = 0, markers = 0;
  if (!(node >> n >> dim >> attrs >> markers) || dim != 3) return false;
  mesh.points.resize(n);
  for (long i = 0; i < n; ++i) {
    long id;
    double skip;
    if (!(node >> id >> mesh.points[i][0] >> mesh.points[i][1] >> mesh.points[i][2])) return false;
    for (long k = 0; k < attrs + markers; ++k) node >> skip;
  }
  long nt = 0, per = 0, region = 0;
  if (!(ele >> nt >> per >> region) || per < 4) return false;
  mesh.tets.resize(nt);
  for (long i = 0; i < nt; ++i) {
    long id;
    ele >> id;
    for (int& v : mesh.tets[i].v) ele >> v;
    for (long k = 4; k < per; ++k) {
      long skip;
      ele >> skip;  // second-order nodes
    }
    double attribute = 0;
    if (region) ele >> attribute;
    mesh.tets[i].volume = 0;  // one volume: the PSCs given to TetGen bound one
  }
  long nf = 0, has_marker = 0;
  if (!(face >> nf >> has_marker)) return false;
  mesh.triangles.resize(nf);
  for (long i = 0; i < nf; ++i) {
    long id, marker = 0;
    face >> id;
    for (int& v : mesh.triangles[i].v) face >> v;
    if (has_marker) face >> marker;
    mesh.triangles[i].patch = static_cast<int>(marker) - 1;
  }
  if (!ele || !face) return false;
  mesh.weights.assign(n, 0.0);
  mesh.point_dimension.assign(n, -1);
  mesh.has_weights = false;
  mesh.labels_trusted = false;
  return true;
}

PeerRun run(const std::vector<Point3>& points, const std::vector<Facet>& facets, const TetgenOptions& options,
            bool preserve_surface) {
  PeerRun run;
  run.tool = "tetgen";
  const std::string dir = make_workdir(options.workdir);
  write_smesh(dir + "/in.smesh", points, facets);
  std::ostringstream sw;
  // p: a PLC; Y: keep its surface; q: radius-edge bound; a: volume bound;
  // z: number from zero; Q: quiet.
  // M: keep every input facet (no merging of coplanar ones).
  sw << "-p" << (preserve_surface ? "Y" : "") << (options.merge_coplanar_facets ? "" : "M") << "q" << options.radius_edge;
  if (options.max_volume > 0) sw << "a" << options.max_volume;
  sw << "zQ";
  run.command = "tetgen " + sw.str() + " in.smesh";
  ChildLimits limits;
  limits.seconds = options.time_limit_s;
  limits.memory_mb = options.memory_limit_mb;
  const ChildResult child = run_child({options.binary, sw.str(), "in.smesh"}, limits, dir);
  run.seconds = child.seconds;
  run.peak_rss_kb = child.peak_rss_kb;
  if (child.outcome != ChildResult::Outcome::Exited || child.exit_code != 0) {
    run.message = "tetgen " + child.describe() + (child.err.empty() ? "" : ": " + child.err.substr(0, 400));
    return run;
  }
  if (!read_outputs(dir + "/in.1", run.mesh)) {
    run.message = "tetgen exited 0 but its .node/.ele/.face output could not be read";
    return run;
  }
  run.ok = true;
  if (options.workdir.empty()) {
    for (const char* f : {"in.smesh", "in.1.node", "in.1.ele", "in.1.face", "in.1.edge", "in.1.smesh"})
      std::remove((dir + "/" + f).c_str());
    ::rmdir(dir.c_str());
  }
  return run;
}

}  // namespace

PeerRun run_tetgen_on_psc(const Psc& psc, const TetgenOptions& options, bool keep_surface) {
  std::vector<Facet> facets;
  for (size_t p = 0; p < psc.patches.size(); ++p)
    for (const auto& t : psc.patches[p].triangles) facets.push_back({t, static_cast<int>(p) + 1});
  PeerRun r = run(psc.vertices, facets, options, keep_surface);
  if (keep_surface) r.tool = "tetgen-keep";
  return r;
}

PeerRun run_tetgen_on_surface(const StratifiedMesh& surface, const TetgenOptions& options) {
  // Only the surface's own points: interior vertices would become Steiner points.
  std::vector<int> index(surface.points.size(), -1);
  std::vector<Point3> points;
  std::vector<Facet> facets;
  for (const auto& t : surface.triangles) {
    Facet f{t.v, t.patch + 1};
    for (int& v : f.v) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(points.size());
        points.push_back(surface.points[v]);
      }
      v = index[v];
    }
    facets.push_back(f);
  }
  return run(points, facets, options, true);
}

}  // namespace delpsc
