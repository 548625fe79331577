#include "fuzz/fuzz.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "certify/local_refinement.h"
#include "fuzz/oracle_property.h"
#include "mesher/delpsc_mesher.h"
#include "psc/validate.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

bool same_mesh(const StratifiedMesh& a, const StratifiedMesh& b) {
  if (a.points != b.points || a.weights != b.weights || a.point_dimension != b.point_dimension) return false;
  if (a.corners.size() != b.corners.size() || a.edges.size() != b.edges.size() ||
      a.triangles.size() != b.triangles.size() || a.tets.size() != b.tets.size())
    return false;
  for (std::size_t i = 0; i < a.corners.size(); ++i)
    if (a.corners[i].vertex != b.corners[i].vertex || a.corners[i].corner != b.corners[i].corner) return false;
  for (std::size_t i = 0; i < a.edges.size(); ++i)
    if (a.edges[i].v != b.edges[i].v || a.edges[i].curve != b.edges[i].curve) return false;
  for (std::size_t i = 0; i < a.triangles.size(); ++i)
    if (a.triangles[i].v != b.triangles[i].v || a.triangles[i].patch != b.triangles[i].patch) return false;
  for (std::size_t i = 0; i < a.tets.size(); ++i)
    if (a.tets[i].v != b.tets[i].v || a.tets[i].volume != b.tets[i].volume) return false;
  return true;
}

// The input itself as a stratified mesh (curves and patches; no tetrahedra),
// so the topology checker can be asked about the input's own truth.
StratifiedMesh input_as_mesh(const Psc& psc) {
  StratifiedMesh m;
  m.points = psc.vertices;
  m.weights.assign(psc.vertices.size(), 0.0);
  m.point_dimension.assign(psc.vertices.size(), -1);
  m.has_weights = false;
  for (std::size_t k = 0; k < psc.corners.size(); ++k) m.corners.push_back({psc.corners[k], static_cast<int>(k)});
  for (std::size_t c = 0; c < psc.curves.size(); ++c) {
    const auto& vs = psc.curves[c].vertices;
    for (int i = 0; i < psc.curves[c].edge_count(); ++i)
      m.edges.push_back({{vs[i], vs[(i + 1) % vs.size()]}, static_cast<int>(c)});
  }
  for (std::size_t p = 0; p < psc.patches.size(); ++p)
    for (const auto& t : psc.patches[p].triangles) m.triangles.push_back({t, static_cast<int>(p)});
  return m;
}

std::string first_findings(const VerifyReport& report, const std::vector<std::string>& checks) {
  std::string out;
  for (const std::string& name : checks) {
    const CheckResult* r = report.find(name);
    if (!r || r->status != CheckStatus::Fail) continue;
    out += name + ": " + std::to_string(r->total_findings) + " findings";
    if (!r->findings.empty()) out += " (first: " + r->findings.front().kind + " " + r->findings.front().element + ": " +
                                     r->findings.front().message + ")";
    out += "; ";
  }
  return out;
}

// The checks among `checks` that are undecided, with their first reason ("" when none).
std::string undecided_checks(const VerifyReport& report, const std::vector<std::string>& checks) {
  std::string out;
  for (const std::string& name : checks) {
    const CheckResult* r = report.find(name);
    if (!r || r->status != CheckStatus::Undecided) continue;
    out += name + " undecided";
    if (!r->undecided_reasons.empty()) out += " (" + r->undecided_reasons.front() + ")";
    out += "; ";
  }
  return out;
}

const std::vector<std::string> kEveryCheck = {"vertices", "manifold", "boundary", "topology", "tbp"};

// `certify`: the finest lambda's judgement, then up to certify_halvings
// further refinement rounds as `delpsc mesh --certify` makes them (lambda
// halved in zones around the failures, everywhere when none can be
// placed), until every check passes. Fails with the last round's findings;
// undecided when the last round's only trouble was undecided.
template <class Fail, class Undecided>
void judge_certify(const Psc& psc, const FuzzOptions& options, const VerifyReport& finest, const StratifiedMesh& mesh,
                   const std::string& at, FuzzOutcome& out, Fail fail, Undecided undecided) {
  if (finest.passed()) return;
  std::string findings = at + first_findings(finest, kEveryCheck);
  std::string unsure = at + undecided_checks(finest, kEveryCheck);
  bool failed = finest.verdict() == CheckStatus::Fail;
  MeshParameters params;
  params.criteria.lambda = options.lambda_rel / std::pow(2.0, options.halvings) * bounding_box(psc.vertices).diagonal();
  params.budgets.max_vertices = options.max_vertices;
  params.budgets.time_limit_s = options.time_limit_s;
  VerifyReport report = finest;
  StratifiedMesh judged = mesh;
  for (int h = 1; h <= options.certify_halvings; ++h) {
    const auto more = zones_around_failures(psc, report, judged, params.criteria.lambda, params.criteria.zones);
    if (more.empty()) params.criteria.lambda /= 2;
    params.criteria.zones.insert(params.criteria.zones.end(), more.begin(), more.end());
    MeshResult result = mesh_psc(psc, params);
    const std::string here = "lambda " + std::to_string(params.criteria.lambda) + ", " +
                             std::to_string(params.criteria.zones.size()) + " zones: ";
    out.mesh_vertices = static_cast<long>(result.mesh.points.size());
    if (result.status != MeshStatus::Ok) {
      fail("certify", here + "budget exhausted before a certified mesh: " + result.message + " (before: " + findings + ")");
      return;
    }
    VerifyOptions vo;
    vo.checks = kEveryCheck;
    report = verify_mesh(psc, result.mesh, vo);
    if (report.passed()) return;
    judged = std::move(result.mesh);
    failed = report.verdict() == CheckStatus::Fail;
    findings = here + first_findings(report, kEveryCheck);
    unsure = here + undecided_checks(report, kEveryCheck);
  }
  const std::string tried = " (after " + std::to_string(options.certify_halvings) + " further refinement rounds)";
  if (failed) fail("certify", findings + tried);
  else undecided("certify", unsure + tried);
}

}  // namespace

const std::vector<std::string>& fuzz_property_names() {
  static const std::vector<std::string> names = {"generator-valid", "expected-on-input",        "terminates",
                                                 "t1-t2",           "tbp-implies-homeomorphic", "certify",
                                                 "oracle-agrees",   "deterministic",            "no-exception"};
  return names;
}

bool FuzzOutcome::fails(const std::string& property) const {
  for (const auto& f : failures)
    if (f.property == property) return true;
  return false;
}

bool FuzzOutcome::undecided_on(const std::string& property) const {
  for (const auto& f : undecided)
    if (f.property == property) return true;
  return false;
}

std::vector<std::string> FuzzOutcome::failing_properties() const {
  std::vector<std::string> out;
  for (const auto& f : failures) out.push_back(f.property);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::string> default_fuzz_families() {
  return {"box",  "wedge", "cone",     "fan",  "thin-slab", "sharp-corner",   "book",  "fin",
          "multi-volume", "touching", "sheets", "torus", "ellipsoid", "band", "nested", "box-with-holes",
          "extruded-polygon", "convex-polytope", "part", "metaball", "genus"};
}

ParamValues default_fuzz_caps() {
  return {{"rings", 6}, {"around", 16}, {"nu", 32}, {"nv", 12}, {"grid", 8}, {"subdivision", 6}, {"segments", 16},
          {"cells", 20}, {"cells_per_tube", 2}, {"genus", 2}, {"parts", 2}};
}

FuzzOutcome run_fuzz_case(const GeneratorCase& c, const FuzzOptions& options) {
  try {
    return run_fuzz_input(generate_case(c), c, options);
  } catch (const std::exception& e) {
    FuzzOutcome out;
    out.input = c;
    out.failures.push_back({"no-exception", std::string("generating: ") + e.what()});
    return out;
  }
}

FuzzOutcome run_fuzz_input(const Psc& psc, const GeneratorCase& c, const FuzzOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FuzzOutcome out;
  out.input = c;
  auto fail = [&](const std::string& property, const std::string& message) {
    out.failures.push_back({property, message});
  };
  auto undecided = [&](const std::string& property, const std::string& message) {
    if (!out.fails(property) && !out.undecided_on(property)) out.undecided.push_back({property, message});
  };
  try {
    const ValidationResult valid = validate(psc);
    if (!valid.ok()) {
      fail("generator-valid", valid.violations.front().rule + " " + valid.violations.front().element + ": " +
                                  valid.violations.front().message);
    } else {
      VerifyOptions topo;
      topo.checks = {"topology"};
      const VerifyReport on_input = verify_mesh(psc, input_as_mesh(psc), topo);
      // Only curves and patches: the input has no tetrahedra for volumes and |D|.
      if (const CheckResult* r = on_input.find("topology"))
        for (const Finding& f : r->findings)
          if (f.element.rfind("curve:", 0) == 0 || f.element.rfind("patch:", 0) == 0) {
            fail("expected-on-input", f.kind + " " + f.element + ": " + f.message);
            break;
          }
      StratifiedMesh first_mesh;
      for (int h = 0; h <= options.halvings; ++h) {
        MeshParameters params;
        params.criteria.lambda_rel = options.lambda_rel / std::pow(2.0, h);
        params.budgets.max_vertices = options.max_vertices;
        params.budgets.time_limit_s = options.time_limit_s;
        const MeshResult result = mesh_psc(psc, params);
        out.mesh_vertices = static_cast<long>(result.mesh.points.size());
        if (result.status != MeshStatus::Ok) {
          fail("terminates", "lambda_rel " + std::to_string(params.criteria.lambda_rel) + ": " + result.message);
          break;
        }
        const bool finest = h == options.halvings;
        const std::string at = "lambda_rel " + std::to_string(params.criteria.lambda_rel) + ": ";
        VerifyOptions vo;
        vo.checks = {"vertices", "manifold", "boundary", "topology", "tbp"};
        const VerifyReport report = verify_mesh(psc, result.mesh, vo);
        const std::string t12 = first_findings(report, {"vertices", "manifold", "boundary"});
        if (!t12.empty()) fail("t1-t2", at + t12);
        const std::string t12_undecided = undecided_checks(report, {"vertices", "manifold", "boundary"});
        if (t12.empty() && !t12_undecided.empty()) undecided("t1-t2", at + t12_undecided);
        // Edelsbrunner-Shah: a restricted Delaunay complex with the topological
        // ball property is homeomorphic to the input, at any lambda. A failure
        // is a mesher bug or a gap in the tbp checker.
        const std::string topology = first_findings(report, {"topology"});
        const CheckResult* tbp = report.find("tbp");
        if (t12.empty() && tbp && tbp->status == CheckStatus::Pass && !topology.empty() &&
            !out.fails("tbp-implies-homeomorphic"))
          fail("tbp-implies-homeomorphic", at + "tbp passes but " + topology);
        if (t12.empty() && tbp && tbp->status == CheckStatus::Undecided && !topology.empty())
          undecided("tbp-implies-homeomorphic", at + "topology fails and " + undecided_checks(report, {"tbp"}));
        if (finest) judge_certify(psc, options, report, result.mesh, at, out, fail, undecided);
        if (out.mesh_vertices < kOracleMaxVertices && !out.fails("oracle-agrees"))
          if (const std::string o = oracle_property_message(psc, result.mesh); !o.empty()) fail("oracle-agrees", at + o);
        if (h == 0 && options.check_determinism) {
          // A second run that ran out of its time budget stopped elsewhere:
          // that is a termination failure, not a nondeterministic mesher.
          const MeshResult again = mesh_psc(psc, params);
          if (again.status != MeshStatus::Ok)
            fail("terminates", at + "the second run: " + again.message);
          else if (!same_mesh(result.mesh, again.mesh))
            fail("deterministic", "two runs at lambda_rel " + std::to_string(params.criteria.lambda_rel) + " differ");
        }
        if (!t12.empty()) break;  // finer runs of a broken mesh add nothing
      }
    }
  } catch (const std::exception& e) {
    fail("no-exception", e.what());
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

GeneratorCase shrink_case(const GeneratorCase& c, const std::string& property, const FuzzOptions& options,
                          int max_runs, double max_seconds) {
  const auto start = std::chrono::steady_clock::now();
  auto out_of_time = [&] {
    return max_seconds > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > max_seconds;
  };
  const FamilyInfo* family = find_generator_family(c.family);
  if (!family) return c;
  GeneratorCase best = c;
  int runs = 0;
  auto still_fails = [&](const GeneratorCase& candidate) {
    ++runs;
    return run_fuzz_case(candidate, options).fails(property);
  };
  bool progress = true;
  while (progress && runs < max_runs && !out_of_time()) {
    progress = false;
    // Candidates: each parameter at its default, then halfway there; seed 1.
    std::vector<GeneratorCase> candidates;
    for (const ParamSpec& p : family->params) {
      auto it = best.params.find(p.name);
      if (it == best.params.end() || it->second == p.default_value) continue;
      GeneratorCase to_default = best;
      to_default.params.erase(p.name);
      candidates.push_back(to_default);
      double half = (it->second + p.default_value) / 2;
      if (p.integer) half = std::round(half);
      if (half != it->second && half != p.default_value) {
        GeneratorCase halfway = best;
        halfway.params[p.name] = half;
        candidates.push_back(halfway);
      }
    }
    if (best.seed != 1) {
      GeneratorCase seed1 = best;
      seed1.seed = 1;
      candidates.push_back(seed1);
    }
    for (const GeneratorCase& candidate : candidates) {
      if (runs >= max_runs || out_of_time()) break;
      if (still_fails(candidate)) {
        best = candidate;
        progress = true;
        break;
      }
    }
  }
  return best;
}

void showValue(const GeneratorCase& c, std::ostream& os) { os << generator_command(c); }

}  // namespace delpsc
