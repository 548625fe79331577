// verify_mesh: builds the context (incidences, geometry, grouping, foreign
// labels assigned) and runs the requested checks in their fixed order.
#include "verify/verify.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "psc/errors.h"
#include "verify/context.h"
#include "verify/finding_kinds.h"
#include "verify/patch_orientation.h"

namespace delpsc {

const char* check_status_name(CheckStatus status) {
  switch (status) {
    case CheckStatus::Pass: return "pass";
    case CheckStatus::Fail: return "fail";
    case CheckStatus::Undecided: return "undecided";
    default: return "n/a";
  }
}

int CheckResult::count(const std::string& kind, const std::string& element) const {
  int n = 0;
  for (const auto& f : findings)
    if (f.kind == kind && (element.empty() || f.element == element)) ++n;
  return n;
}

double CheckResult::figure(const std::string& name) const {
  for (const auto& [k, v] : figures)
    if (k == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

CheckStatus VerifyReport::verdict() const {
  const auto any = [this](CheckStatus s) {
    return std::any_of(checks.begin(), checks.end(), [s](const CheckResult& c) { return c.status == s; });
  };
  if (any(CheckStatus::Fail)) return CheckStatus::Fail;
  if (any(CheckStatus::Undecided)) return CheckStatus::Undecided;
  return CheckStatus::Pass;
}

const CheckResult* VerifyReport::find(const std::string& name) const {
  for (const auto& c : checks)
    if (c.name == name) return &c;
  return nullptr;
}

const std::vector<std::string>& all_check_names() {
  static const std::vector<std::string> names{"vertices", "manifold", "boundary", "topology", "tbp", "quality"};
  return names;
}

void mark_undecided(CheckResult& r, std::string reason) {
  if (r.status != CheckStatus::Fail) r.status = CheckStatus::Undecided;
  r.undecided_reasons.push_back(std::move(reason));
}

void add_finding(CheckResult& r, const VerifyContext& ctx, std::string kind, std::string element,
                 std::vector<int> simplex, std::string message) {
  // An unregistered kind is a bug in verify, never a finding about the mesh.
  if (!find_finding_kind(kind)) throw std::logic_error("add_finding: unregistered finding kind '" + kind + "'");
  r.status = CheckStatus::Fail;
  ++r.total_findings;
  if (static_cast<int>(r.findings.size()) < ctx.options.max_findings)
    r.findings.push_back({std::move(kind), std::move(element), std::move(simplex), std::move(message)});
}

namespace {

// Index and label ranges: a mesh that breaks them is bad input, not a failed check.
void require_mesh_in_range(const Psc& psc, const StratifiedMesh& m) {
  const int n = static_cast<int>(m.points.size());
  auto vertex_ok = [&](int v, const std::string& what) {
    if (v < 0 || v >= n)
      throw InputError("mesh-vertex-index", "mesh",
                       what + " uses vertex " + std::to_string(v) + ", but the mesh has " + std::to_string(n) + " vertices");
  };
  auto label_ok = [&](int id, int count, bool allow_unassigned, const std::string& what, const char* stratum) {
    if ((id < 0 && !(allow_unassigned && id == -1)) || id >= count)
      throw InputError("mesh-label", "mesh",
                       what + " is labelled " + stratum + " " + std::to_string(id) + ", but the PSC has " +
                           std::to_string(count) + " of them");
  };
  const bool foreign = !m.labels_trusted;
  for (size_t i = 0; i < m.corners.size(); ++i) {
    vertex_ok(m.corners[i].vertex, "corner cell " + std::to_string(i));
    if (!foreign) label_ok(m.corners[i].corner, static_cast<int>(psc.corners.size()), false, "corner cell " + std::to_string(i), "corner");
  }
  for (size_t i = 0; i < m.edges.size(); ++i) {
    for (int v : m.edges[i].v) vertex_ok(v, "edge " + std::to_string(i));
    if (!foreign) label_ok(m.edges[i].curve, static_cast<int>(psc.curves.size()), false, "edge " + std::to_string(i), "curve");
  }
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    for (int v : m.triangles[i].v) vertex_ok(v, "triangle " + std::to_string(i));
    if (!foreign) label_ok(m.triangles[i].patch, static_cast<int>(psc.patches.size()), false, "triangle " + std::to_string(i), "patch");
  }
  for (size_t i = 0; i < m.tets.size(); ++i) {
    for (int v : m.tets[i].v) vertex_ok(v, "tetrahedron " + std::to_string(i));
    if (!foreign) label_ok(m.tets[i].volume, static_cast<int>(psc.volumes.size()), false, "tetrahedron " + std::to_string(i), "volume");
  }
  if (m.has_weights && m.weights.size() != m.points.size())
    throw InputError("mesh-weights", "mesh", "the mesh has " + std::to_string(m.points.size()) + " points but " +
                                                 std::to_string(m.weights.size()) + " weights");
}

}  // namespace

VerifyReport verify_mesh(const Psc& psc, const StratifiedMesh& input_mesh, const VerifyOptions& options) {
  std::vector<std::string> requested = options.checks.empty() ? all_check_names() : options.checks;
  for (const auto& name : requested)
    if (std::find(all_check_names().begin(), all_check_names().end(), name) == all_check_names().end())
      throw InputError("unknown-check", name, "unknown check '" + name + "' (known: vertices, manifold, boundary, topology, tbp, quality)");
  require_mesh_in_range(psc, input_mesh);

  VerifyReport report;
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const auto t_setup = Clock::now();
  const InputGeometry geometry(psc);
  const Incidences inc = derive_incidences(psc);
  const double tol = options.tolerance_rel * geometry.diagonal();

  std::optional<StratifiedMesh> relabelled;
  if (!input_mesh.labels_trusted) {
    relabelled = assign_labels_by_geometry(psc, input_mesh, geometry, tol, report.notes);
    report.labels_assigned_by_geometry = true;
  }
  const StratifiedMesh& mesh = relabelled ? *relabelled : input_mesh;

  VerifyContext ctx{psc, mesh, options, inc, geometry, tol, {}, {}, {}, {}, {}, {}, {}, relabelled.has_value()};
  ctx.curve_edges.resize(psc.curves.size());
  ctx.patch_triangles.resize(psc.patches.size());
  ctx.volume_tets.resize(psc.volumes.size());
  ctx.corner_vertex.assign(psc.corners.size(), -1);
  for (size_t i = 0; i < mesh.edges.size(); ++i) {
    if (mesh.edges[i].curve < 0) ctx.unassigned_edges.push_back(static_cast<int>(i));
    else ctx.curve_edges[mesh.edges[i].curve].push_back(static_cast<int>(i));
  }
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (mesh.triangles[i].patch < 0) ctx.unassigned_triangles.push_back(static_cast<int>(i));
    else ctx.patch_triangles[mesh.triangles[i].patch].push_back(static_cast<int>(i));
  }
  for (size_t i = 0; i < mesh.tets.size(); ++i) {
    if (mesh.tets[i].volume < 0) ctx.unassigned_tets.push_back(static_cast<int>(i));
    else ctx.volume_tets[mesh.tets[i].volume].push_back(static_cast<int>(i));
  }
  for (const auto& c : mesh.corners)
    if (c.corner >= 0 && ctx.corner_vertex[c.corner] < 0) ctx.corner_vertex[c.corner] = c.vertex;

  report.setup_seconds = since(t_setup);
  for (const auto& name : all_check_names()) {
    if (std::find(requested.begin(), requested.end(), name) == requested.end()) continue;
    const auto t0 = Clock::now();
    CheckResult r;
    if (name == "vertices") r = check_vertices(ctx);
    else if (name == "manifold") r = check_manifold(ctx);
    else if (name == "boundary") r = check_boundary(ctx);
    else if (name == "topology") r = check_topology(ctx);
    else if (name == "tbp") r = check_tbp(ctx);
    else r = check_quality(ctx);
    r.name = name;
    r.seconds = since(t0);
    report.checks.push_back(std::move(r));
  }
  return report;
}

StratifiedMesh restricted_delaunay_complex(const Psc& psc, const std::vector<Point3>& points,
                                           const std::vector<double>& weights, const VerifyOptions& options) {
  if (points.size() != weights.size())
    throw InputError("mesh-weights", "points", "restricted_delaunay_complex: " + std::to_string(points.size()) +
                                                   " points but " + std::to_string(weights.size()) + " weights");
  StratifiedMesh mesh;
  mesh.points = points;
  mesh.weights = weights;
  mesh.point_dimension.assign(points.size(), -1);
  const InputGeometry geometry(psc);
  const Incidences inc = derive_incidences(psc);
  const double tol = options.tolerance_rel * geometry.diagonal();
  VerifyContext ctx{psc, mesh, options, inc, geometry, tol, {}, {}, {}, {}, {}, {}, {}, false};
  ctx.curve_edges.resize(psc.curves.size());
  ctx.patch_triangles.resize(psc.patches.size());
  ctx.volume_tets.resize(psc.volumes.size());
  ctx.corner_vertex.assign(psc.corners.size(), -1);
  RestrictedSets rs;
  run_tbp(ctx, &rs);
  StratifiedMesh out = mesh;
  for (size_t k = 0; k < psc.corners.size(); ++k) {
    const Point3& q = psc.vertices[psc.corners[k]];
    for (size_t v = 0; v < points.size(); ++v)
      if (std::hypot(points[v][0] - q[0], points[v][1] - q[1], points[v][2] - q[2]) <= tol) {
        out.corners.push_back({static_cast<int>(v), static_cast<int>(k)});
        break;
      }
  }
  for (size_t c = 0; c < rs.curve_edges.size(); ++c)
    for (const auto& e : rs.curve_edges[c]) out.edges.push_back({e, static_cast<int>(c)});
  // Oriented like the patch's input triangles, as the output contract asks.
  for (size_t p = 0; p < rs.patch_triangles.size(); ++p)
    for (auto t : rs.patch_triangles[p]) {
      if (patch_orientation_vote(ctx, static_cast<int>(p), t) < 0) std::swap(t[1], t[2]);
      out.triangles.push_back({t, static_cast<int>(p)});
    }
  for (size_t v = 0; v < rs.volume_tets.size(); ++v)
    for (auto t : rs.volume_tets[v]) {
      // Positively oriented, as a mesher would write them.
      const auto& a = points[t[0]];
      double u[3], w[3], x[3];
      for (int k = 0; k < 3; ++k) u[k] = points[t[1]][k] - a[k], w[k] = points[t[2]][k] - a[k], x[k] = points[t[3]][k] - a[k];
      const double det = u[0] * (w[1] * x[2] - w[2] * x[1]) - u[1] * (w[0] * x[2] - w[2] * x[0]) + u[2] * (w[0] * x[1] - w[1] * x[0]);
      if (det < 0) std::swap(t[2], t[3]);
      out.tets.push_back({t, static_cast<int>(v)});
    }
  return out;
}

}  // namespace delpsc
