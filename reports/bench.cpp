#include "reports/bench.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "harness/child_process.h"
#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "reports/run_files.h"
#include "psc/mesh_io.h"
#include "reports/case_runner.h"
#include "reports/manifest.h"
#include "reports/svg_plot.h"

namespace delpsc {
namespace {

using nlohmann::json;

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// The command that meshes `input` with `tool`, writing `output` and a JSON
// run report; the tool's own meshing time and peak memory come from it.
std::vector<std::string> tool_command(const std::string& tool, const std::string& bin, const std::string& input,
                                      const std::string& output, const std::string& report, double lambda_rel,
                                      double rho, double time_limit) {
  if (tool == "delpsc")
    return {bin, "mesh", input, "-o", output, "--lambda-rel", number_text(lambda_rel), "--rho", number_text(rho),
            "--report", report, "--time-limit", number_text(time_limit), "--quiet"};
  // No run report: its times would be the last attempt's; the child's wall
  // time holds every attempt and every judgement.
  if (tool == "delpsc-certify")
    return {bin, "mesh", input, "-o", output, "--lambda-rel", number_text(lambda_rel), "--rho", number_text(rho),
            "--time-limit", number_text(time_limit), "--certify", "--quiet"};
  return {bin, "peer", tool, input, "-o", output, "--lambda-rel", number_text(lambda_rel), "--rho", number_text(rho),
          "--report", report, "--time-limit", number_text(time_limit)};
}

// Of a run's meshing time, the seconds of sliver removal after refinement
// (DelPSC's surface-sliver points, exudation, relocation and Steiner
// points; CGAL's perturb and exude): 0 for a tool that removes none.
double optimise_seconds(const json& report) {
  if (report.is_null()) return 0;
  const json& sec = report.value("seconds", json());
  if (sec.is_object()) {
    double s = 0;
    for (const char* phase : {"surface_slivers", "exude", "relocate", "steiner"}) s += sec.value(phase, 0.0);
    return s;
  }
  return report.value("seconds_optimise", 0.0);
}

// Seconds and peak memory of the meshing itself, from the tool's report;
// the child's wall time and maximum RSS when the report lacks them.
// start_kb: the process's peak before meshing began (0 when the report
// does not say), so that peak - start is the meshing's own memory.
void tool_figures(const json& report, const ChildResult& child, double& seconds, double& peak_kb,
                  double& start_kb) {
  seconds = child.seconds;
  peak_kb = static_cast<double>(child.peak_rss_kb);
  start_kb = 0;
  if (report.is_null()) return;
  if (report.contains("peak_rss_start_kb")) start_kb = report["peak_rss_start_kb"].get<double>();
  // Peers' reports: {"seconds": s, "peak_rss_kb": kb}; DelPSC's run report:
  // {"seconds": {"total": s, <phase>: s}, "peak_memory_mib": mib}. The
  // meshing time excludes reading the input and writing the output.
  const json& sec = report.value("seconds", json());
  if (sec.is_number()) seconds = sec.get<double>();
  if (sec.is_object() && sec.contains("total")) seconds = sec["total"].get<double>() - sec.value("output", 0.0);
  if (report.contains("peak_rss_kb") && report["peak_rss_kb"].get<double>() > 0) peak_kb = report["peak_rss_kb"];
  if (report.contains("peak_memory_mib")) peak_kb = report["peak_memory_mib"].get<double>() * 1024;
}

// Quality figures of one output, from the checker's quality figures and
// details: what a meshing person looks at first.
json quality_of(const json& verify, double rho) {
  json q = json::object();
  if (verify.is_null() || !verify.contains("checks")) return q;
  for (const json& check : verify["checks"]) {
    if (check.value("name", "") != "quality") continue;
    const json figures = check.value("figures", json::object());  // a named copy: items() must not outlive it
    for (const char* name : {"min_dihedral_deg", "median_dihedral_deg", "share_tets_below_5deg", "share_tets_below_10deg",
                             "max_radius_edge", "min_triangle_angle_deg"})
      if (figures.contains(name) && figures[name].is_number()) q[name] = figures[name];
    for (const auto& [name, value] : figures.items())
      if (name.find("hausdorff") != std::string::npos) q[name] = value;
    const json d = check.value("details", json::object());
    if (d.contains("radius_edge") && d["radius_edge"].contains("histogram")) {
      const json& h = d["radius_edge"]["histogram"];
      const double from = h.value("from", 0.0), to = h.value("to", 5.0);
      const std::vector<long> counts = h.value("counts", std::vector<long>{});
      long over = 0, all = 0;
      for (size_t i = 0; i < counts.size(); ++i) {
        const double lo = from + (to - from) * i / counts.size();
        all += counts[i];
        if (lo >= rho - 1e-12) over += counts[i];
      }
      if (all > 0) q["fraction_over_rho"] = static_cast<double>(over) / all;
    }
    if (d.contains("tet_min_dihedral_deg") && d["tet_min_dihedral_deg"].contains("histogram"))
      q["tet_min_dihedral_histogram"] = d["tet_min_dihedral_deg"]["histogram"];
  }
  return q;
}

// One plot per (case, lambda): each tool's share of tetrahedra by smallest
// dihedral angle, in one-degree bins, beside DelPSC's.
std::string dihedral_plots(const json& rows) {
  std::map<std::pair<std::string, double>, std::vector<Series>> plots;
  for (const json& row : rows) {
    if (row.value("status", "") != "ok" || !row.contains("quality")) continue;
    const json& q = row["quality"];
    if (!q.contains("tet_min_dihedral_histogram")) continue;
    const json& h = q["tet_min_dihedral_histogram"];
    const std::vector<long> counts = h.value("counts", std::vector<long>{});
    long all = 0;
    for (long c : counts) all += c;
    if (all == 0) continue;
    Series s;
    s.name = row.value("tool", "?");
    const double from = h.value("from", 0.0), to = h.value("to", 90.0);
    for (size_t i = 0; i < counts.size(); ++i) {
      s.x.push_back(from + (to - from) * (i + 0.5) / counts.size());
      s.y.push_back(100.0 * counts[i] / all);
    }
    plots[{row.value("case", ""), row.value("lambda_rel", 0.0)}].push_back(s);
  }
  std::ostringstream html;
  for (const auto& [key, series] : plots)
    html << svg_lines(key.first + " at lambda_rel " + number_text(key.second) + ": smallest dihedral per tet",
                      "degrees", "% of tets", series, false, false);
  return html.str();
}

// How the peers' sizes follow lambda (also in README, `delpsc peer`).
const char* const kCriteriaNote =
    "criteria: delpsc = DelPSC(D, lambda, rho0); cgal = Mesh_3 with facet_size lambda, edge_size 0.7 lambda\n"
    "  (DelPSC's curve spacing), facet_angle 25, facet_distance lambda/10, cell_radius_edge rho0 and no cell size,\n"
    "  as DelPSC has none; cgal-opt = cgal + CGAL's perturb_mesh_3 and exude_mesh_3 (no time limit, no bound),\n"
    "  its time included; cgal-sized = cgal + cell_size lambda (many cheap interior vertices DelPSC never makes);\n"
    "  cgal on one closed volume: Polyhedral_mesh_domain_with_features_3 (features at the angle), on any other PSC:\n"
    "  Polyhedral_complex_mesh_domain_3 (a surface per patch with its two volumes, the PSC's curves as features);\n"
    "  gmsh, gmsh-hxt = Gmsh on the input triangles as STL, ClassifySurfaces at the angle, MeshSizeMax 1.5 lambda,\n"
    "  Algorithm3D Delaunay (1) or HXT (10), one thread, one volume only; tetgen = TetGen -pq on the input\n"
    "  triangles, tetgen-keep = -pYq (the input triangles kept), tetgen-surface = -pYq on DelPSC's surface\n"
    "memory: KB/v = peak of the process / vertices; net/v = (peak - peak before meshing) / vertices, without the\n"
    "  executable, its libraries and the input that every tool's process holds alike\n";

// "pass", "fail" or "undecided" (exit 4: never counted as a pass), else how the child ended.
std::string verify_verdict(const ChildResult& child, const json& verify) {
  if (!verify.is_null() && verify.contains("status")) return verify["status"].get<std::string>();
  if (child.outcome == ChildResult::Outcome::Exited && child.exit_code == 4) return "undecided";
  return child.describe();
}

json verdicts_of(const json& verify) {
  json v = json::object();
  if (verify.is_null() || !verify.contains("checks")) return v;
  for (const json& check : verify["checks"]) v[check.value("name", "?")] = check.value("status", "?");
  return v;
}

}  // namespace

json run_bench(const BenchOptions& options) {
  if (options.out_dir.empty()) throw InputError("bench-output", "-o", "the benchmark needs an output folder (-o DIR)");
  if (options.repeats < 1) throw InputError("bench-repeats", "--repeats", "--repeats must be at least 1");
  for (const std::string& t : options.tools)
    if (std::find(kBenchTools.begin(), kBenchTools.end(), t) == kBenchTools.end())
      throw InputError("bench-tool", t, "unknown tool '" + t + "' (" + bench_tool_list() + ")");
  const Manifest manifest = read_manifest(options.manifest);
  make_dirs(options.out_dir);
  RunContext ctx;
  ctx.delpsc_binary = options.delpsc_binary.empty() ? self_executable() : options.delpsc_binary;
  ctx.cad_dir = options.cad_dir;
  const auto slash = options.manifest.find_last_of('/');
  ctx.manifest_dir = slash == std::string::npos ? "." : options.manifest.substr(0, slash);

  json rows = json::array();
  for (const std::string& name : options.cases) {
    const CorpusCase* c = nullptr;
    for (const CorpusCase& k : manifest.cases)
      if (k.name == name) c = &k;
    if (!c) throw InputError("bench-case", name, "no case '" + name + "' in " + options.manifest);
    const std::string dir = options.out_dir + "/" + name;
    make_dirs(dir);
    std::string error;
    const std::string input = materialise_input(*c, dir, ctx, error);
    if (input.empty()) throw InputError("bench-input", name, error);

    for (double lambda_rel : options.lambda_rel) {
      const std::string tag = name + "-" + number_text(lambda_rel);
      for (const std::string& tool : options.tools) {
        // TetGen on DelPSC's surface needs DelPSC's output of this size.
        const std::string delpsc_mesh = dir + "/delpsc-" + number_text(lambda_rel) + ".vtu";
        const bool on_delpsc_mesh = tool == "tetgen-surface" || tool == "rt3-ceiling";
        const std::string tool_input = on_delpsc_mesh ? delpsc_mesh : input;
        const std::string output = dir + "/" + tool + "-" + number_text(lambda_rel) + (tool.rfind("delpsc", 0) == 0 ? ".vtu" : ".mesh");
        const std::string report_path = output + ".report.json";
        std::vector<double> seconds, peaks, walls, starts, optimise;
        json row = {{"case", name}, {"lambda_rel", lambda_rel}, {"tool", tool}};
        ChildResult last;
        for (int r = 0; r < options.repeats; ++r) {
          std::remove(report_path.c_str());
          const auto argv = tool_command(tool, ctx.delpsc_binary, tool_input, output, report_path, lambda_rel,
                                         options.rho, options.time_limit_s);
          ChildLimits limits;
          limits.seconds = options.time_limit_s + 30;
          last = run_child(argv, limits);
          if (r == 0) {
            std::string cmd;
            for (const std::string& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
            row["command"] = cmd;
          }
          if (last.outcome != ChildResult::Outcome::Exited || last.exit_code != 0) break;
          double s = 0, kb = 0, start_kb = 0;
          const json report = read_json_file(report_path);
          tool_figures(report, last, s, kb, start_kb);
          seconds.push_back(s);
          peaks.push_back(kb);
          starts.push_back(start_kb);
          walls.push_back(last.seconds);
          optimise.push_back(optimise_seconds(report));
        }
        if (seconds.size() != static_cast<size_t>(options.repeats)) {
          row["status"] = last.describe();
          row["stderr"] = last.err.substr(0, 500);
          rows.push_back(row);
          std::cerr << "bench: " << tag << " " << tool << ": " << last.describe() << "\n";
          continue;
        }
        const json report = read_json_file(report_path);
        row["status"] = "ok";
        row["mesh_seconds"] = median(seconds);
        row["wall_seconds"] = median(walls);
        row["optimise_seconds"] = median(optimise);
        row["peak_rss_kb"] = median(peaks);
        row["peak_rss_start_kb"] = median(starts);
        row["repeats"] = options.repeats;
        if (tool.rfind("delpsc", 0) != 0 && !report.is_null()) row["switches"] = report.value("command", "");
        // Counts from the file each tool wrote, the same way for all.
        const json summary = mesh_summary(read_mesh(output));
        row["vertices"] = summary["points"];
        row["tetrahedra"] = summary["tetrahedra"];
        row["triangles"] = summary["triangles"];
        if (options.verify && tool != "rt3-ceiling") {  // the ceiling makes no mesh to judge
          const std::string verify_json = output + ".verify.json";
          ChildLimits limits;
          limits.seconds = options.time_limit_s;
          const ChildResult v = run_child({ctx.delpsc_binary, "verify", input, output, "--json", verify_json}, limits);
          const json vj = read_json_file(verify_json);
          row["verify"] = vj.is_null() ? json(v.describe()) : verdicts_of(vj);
          row["verify_verdict"] = verify_verdict(v, vj);
          row["quality"] = quality_of(vj, options.rho);
        }
        std::cerr << "bench: " << tag << " " << tool << ": " << row["vertices"] << " vertices in " << row["mesh_seconds"]
                  << " s\n";
        rows.push_back(row);
      }
    }
  }
  json bench = {{"format", "delpsc-bench"}, {"version", 1}, {"rho", options.rho}, {"repeats", options.repeats},
                {"rows", rows}};
  json counts = json::object();  // verify verdicts: pass, fail and undecided apart
  for (const json& row : rows)
    if (row.contains("verify_verdict")) counts[row["verify_verdict"].get<std::string>()] = counts.value(row["verify_verdict"].get<std::string>(), 0) + 1;
  bench["verify_verdicts"] = counts;
  // Throughput and memory per vertex, then ratios against DelPSC for the
  // same case and size. Each ratio is tool / DelPSC.
  auto vps = [](const json& r) { return r["vertices"].get<double>() / std::max(1e-9, r["mesh_seconds"].get<double>()); };
  auto kbpv = [](const json& r) { return r["peak_rss_kb"].get<double>() / std::max(1.0, r["vertices"].get<double>()); };
  for (json& row : bench["rows"]) {
    if (row.value("status", "") != "ok") continue;
    row["vertices_per_second"] = vps(row);
    row["kb_per_vertex"] = kbpv(row);
    // Without the memory every process of the same executable has before
    // meshing: the meshing's own memory per vertex.
    if (row.value("peak_rss_start_kb", 0.0) > 0)
      row["net_kb_per_vertex"] = (row["peak_rss_kb"].get<double>() - row["peak_rss_start_kb"].get<double>()) /
                                 std::max(1.0, row["vertices"].get<double>());
    for (const json& base : bench["rows"]) {
      if (base["tool"] != "delpsc" || base["case"] != row["case"] || base["lambda_rel"] != row["lambda_rel"]) continue;
      if (base.value("status", "") != "ok") continue;
      row["ratio_vs_delpsc"] = {{"time", row["mesh_seconds"].get<double>() / std::max(1e-9, base["mesh_seconds"].get<double>())},
                                {"vertices_per_second", vps(row) / std::max(1e-9, vps(base))},
                                {"kb_per_vertex", kbpv(row) / std::max(1e-9, kbpv(base))}};
    }
  }
  // Plot: time against vertices per tool across the size sweep.
  std::map<std::string, Series> per_tool, per_tool_memory;
  auto add = [](std::map<std::string, Series>& to, const json& row, double y) {
    Series& s = to[row["tool"]];
    s.name = row["tool"];
    s.x.push_back(row["vertices"].get<double>());
    s.y.push_back(y);
  };
  for (const json& row : bench["rows"]) {
    if (row.value("status", "") != "ok") continue;
    add(per_tool, row, row["mesh_seconds"].get<double>());
    add(per_tool_memory, row, row["peak_rss_kb"].get<double>() / 1024);
  }
  std::vector<Series> series, memory;
  for (auto& [_, s] : per_tool) series.push_back(s);
  for (auto& [_, m] : per_tool_memory) memory.push_back(m);
  std::ostringstream html;
  html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>delpsc bench</title></head><body>\n"
       << "<h1>Comparative benchmark</h1>\n"
       << svg_loglog("meshing time against vertices", "vertices", "seconds", series) << "\n"
       << svg_loglog("peak memory against vertices", "vertices", "MiB", memory) << "\n<pre>" << bench_table(bench)
       << "</pre>\n<h2>Smallest dihedral angle of each tetrahedron</h2>\n" << dihedral_plots(bench["rows"])
       << "\n</body></html>\n";
  write_text_atomically(options.out_dir + "/bench.html", html.str());
  write_text_atomically(options.out_dir + "/bench.json", bench.dump(1) + "\n");
  return bench;
}

namespace {

// Wide enough for the corpus's names (sharp-corner-3deg, multi-volume-3).
constexpr int kCaseWidth = 18;

// The first columns of both tables: which run a row is; false when the run
// failed (its status is printed instead of figures).
bool row_start(std::ostringstream& t, const json& r) {
  // The lambda as written on the command line (0.015, not the 0.01 a
  // fixed precision left over from the previous row would print).
  t << std::left << std::setw(kCaseWidth) << r.value("case", "") << std::setw(8) << number_text(r.value("lambda_rel", 0.0))
    << std::setw(16) << r.value("tool", "") << std::right << std::fixed;
  if (r.value("status", "") == "ok") return true;
  t << "  " << r.value("status", "") << "\n";
  return false;
}

void speed_table(std::ostringstream& t, const json& bench) {
  t << std::left << std::setw(kCaseWidth) << "case" << std::setw(8) << "lambda" << std::setw(16) << "tool" << std::right
    << std::setw(9) << "verts" << std::setw(9) << "tets" << std::setw(9) << "time s" << std::setw(10) << "verts/s"
    << std::setw(9) << "peak MB" << std::setw(8) << "KB/v" << std::setw(8) << "net/v" << std::setw(9) << "t/DelPSC"
    << std::setw(10) << "v/s/Del" << std::setw(9) << "KBv/Del" << "\n";
  for (const json& r : bench["rows"]) {
    if (!row_start(t, r)) continue;
    const json ratio = r.value("ratio_vs_delpsc", json::object());
    t << std::setw(9) << r.value("vertices", 0L) << std::setw(9) << r.value("tetrahedra", 0L) << std::setprecision(3)
      << std::setw(9) << r.value("mesh_seconds", 0.0) << std::setprecision(0) << std::setw(10)
      << r.value("vertices_per_second", 0.0) << std::setprecision(1) << std::setw(9) << r.value("peak_rss_kb", 0.0) / 1024
      << std::setprecision(2) << std::setw(8) << r.value("kb_per_vertex", 0.0) << std::setw(8)
      << r.value("net_kb_per_vertex", NAN) << std::setw(9) << ratio.value("time", NAN) << std::setw(10)
      << ratio.value("vertices_per_second", NAN) << std::setw(9) << ratio.value("kb_per_vertex", NAN) << "\n";
  }
}

// DelPSC's insertion rate as a share of CGAL's regular triangulation
// inserting the same points (rt3-ceiling's ratio is ceiling / DelPSC).
void ceiling_lines(std::ostringstream& t, const json& bench) {
  for (const json& r : bench["rows"]) {
    if (r.value("tool", "") != "rt3-ceiling" || r.value("status", "") != "ok") continue;
    const double ratio = r.value("ratio_vs_delpsc", json::object()).value("vertices_per_second", NAN);
    if (!(ratio > 0)) continue;
    t << "ceiling: " << r.value("case", "") << " " << number_text(r.value("lambda_rel", 0.0))
      << ": DelPSC's vertices per second are " << std::setprecision(1) << 100 / ratio
      << "% of CGAL's Regular_triangulation_3 inserting its points\n";
  }
}

const json* find_row(const json& bench, const std::string& tool, const json& like) {
  for (const json& r : bench["rows"])
    if (r.value("tool", "") == tool && r["case"] == like["case"] && r["lambda_rel"] == like["lambda_rel"] &&
        r.value("status", "") == "ok")
      return &r;
  return nullptr;
}

double rate(const json& r, double seconds) { return r.value("vertices", 0.0) / std::max(1e-9, seconds); }

// Like against like, as vertices per second (the counts differ a little):
// DelPSC's refinement alone (its time less sliver removal) against cgal,
// which removes no slivers; DelPSC whole against cgal-opt, both with their
// sliver removal.
void matched_lines(std::ostringstream& t, const json& bench) {
  for (const json& d : bench["rows"]) {
    if (d.value("tool", "") != "delpsc" || d.value("status", "") != "ok") continue;
    const double whole = d.value("mesh_seconds", 0.0);
    const double refine = whole - d.value("optimise_seconds", 0.0);
    const json* c = find_row(bench, "cgal", d);
    const json* o = find_row(bench, "cgal-opt", d);
    if (!c && !o) continue;
    t << "matched: " << d.value("case", "") << " " << number_text(d.value("lambda_rel", 0.0)) << ":"
      << std::setprecision(2);
    if (c)
      t << " refinement " << refine << " s, DelPSC " << rate(d, refine) / rate(*c, c->value("mesh_seconds", 0.0))
        << "x cgal's vertices per second;";
    if (o)
      t << " with sliver removal " << whole << " s, DelPSC " << rate(d, whole) / rate(*o, o->value("mesh_seconds", 0.0))
        << "x cgal-opt's;";
    t << "\n";
  }
}

// Time per vertex across a size sweep, per tool and case, smallest run
// first, and its spread from 10k vertices on (largest over smallest).
void scaling_lines(std::ostringstream& t, const json& bench) {
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, double>>> runs;
  for (const json& r : bench["rows"])
    if (r.value("status", "") == "ok" && r.value("tool", "") != "rt3-ceiling")
      runs[{r.value("tool", ""), r.value("case", "")}].push_back(
          {r.value("vertices", 0.0), 1e6 * r.value("mesh_seconds", 0.0) / std::max(1.0, r.value("vertices", 0.0))});
  for (auto& [key, v] : runs) {
    if (v.size() < 2) continue;
    std::sort(v.begin(), v.end());
    t << "time per vertex: " << key.first << " " << key.second << ":" << std::setprecision(0);
    double lo = 1e300, hi = 0;
    for (const auto& [n, us] : v) {
      t << " " << n << " v " << us << " us;";
      if (n >= 1e4) lo = std::min(lo, us), hi = std::max(hi, us);
    }
    if (hi > 0 && lo < 1e300) t << std::setprecision(2) << " from 10k vertices the largest is " << hi / lo << "x the smallest";
    t << "\n";
  }
}

// Angles in degrees; <5 and <10: percent of tetrahedra whose smallest
// dihedral angle is below 5 or 10 degrees.
void quality_table(std::ostringstream& t, const json& bench) {
  t << std::left << std::setw(kCaseWidth) << "case" << std::setw(8) << "lambda" << std::setw(16) << "tool" << std::right
    << std::setw(8) << "mindih" << std::setw(8) << "meddih" << std::setw(8) << "<5 %" << std::setw(8) << "<10 %"
    << std::setw(8) << "maxRE" << std::setw(7) << ">rho" << std::setw(8) << "mintri" << std::setw(9) << "hausd"
    << "  checks\n";
  for (const json& r : bench["rows"]) {
    if (!row_start(t, r)) continue;
    const json q = r.value("quality", json::object());
    t << std::setprecision(2) << std::setw(8) << q.value("min_dihedral_deg", NAN) << std::setprecision(1) << std::setw(8)
      << q.value("median_dihedral_deg", NAN) << std::setprecision(2) << std::setw(8)
      << 100 * q.value("share_tets_below_5deg", NAN) << std::setw(8) << 100 * q.value("share_tets_below_10deg", NAN)
      << std::setprecision(1) << std::setw(8) << q.value("max_radius_edge", NAN) << std::setprecision(3) << std::setw(7)
      << q.value("fraction_over_rho", NAN) << std::setprecision(1) << std::setw(8) << q.value("min_triangle_angle_deg", NAN)
      << std::setprecision(4) << std::setw(9) << q.value("max_hausdorff_rel", NAN) << "  ";
    if (r.contains("verify") && r["verify"].is_object())
      for (const auto& [check, status] : r["verify"].items()) t << check << ":" << status.get<std::string>() << " ";
    t << "\n";
  }
}

// What a row's checks say, in a few characters: "keeps" (every check passed
// or was not applicable), the failing checks, "undecided", or why there is
// no mesh.
std::string verdict_cell(const json& r) {
  if (r.value("status", "") != "ok") return "no mesh";
  if (!r.contains("verify") || !r["verify"].is_object()) return "not verified";
  std::string failing, undecided;
  for (const auto& [check, status] : r["verify"].items()) {
    if (status == "fail") failing += (failing.empty() ? "" : ",") + check;
    if (status == "undecided") undecided += (undecided.empty() ? "" : ",") + check;
  }
  if (!failing.empty()) return "fails " + failing;
  return undecided.empty() ? "keeps" : "undecided " + undecided;
}

// The headline: for each case and size, which tool keeps every promise the
// checks judge (topology included) and which does not.
void verdict_table(std::ostringstream& t, const json& bench) {
  std::vector<std::string> tools;
  std::vector<std::pair<std::string, double>> runs;
  std::map<std::pair<std::pair<std::string, double>, std::string>, std::string> cell;
  for (const json& r : bench["rows"]) {
    const std::pair<std::string, double> run{r.value("case", ""), r.value("lambda_rel", 0.0)};
    const std::string tool = r.value("tool", "");
    if (tool == "rt3-ceiling") continue;  // not a mesher
    if (std::find(tools.begin(), tools.end(), tool) == tools.end()) tools.push_back(tool);
    if (std::find(runs.begin(), runs.end(), run) == runs.end()) runs.push_back(run);
    cell[{run, tool}] = verdict_cell(r);
  }
  // Each column as wide as its longest cell (every check failing is 40).
  std::map<std::string, size_t> width;
  for (const std::string& tool : tools) width[tool] = tool.size() + 2;
  for (const auto& [key, text] : cell) width[key.second] = std::max(width[key.second], text.size() + 2);
  t << "who keeps the topology (every check of delpsc verify):\n" << std::left << std::setw(kCaseWidth) << "case"
    << std::setw(8) << "lambda";
  for (const std::string& tool : tools) t << std::setw(static_cast<int>(width[tool])) << tool;
  t << "\n";
  for (const auto& run : runs) {
    t << std::setw(kCaseWidth) << run.first << std::setw(8) << number_text(run.second);
    for (const std::string& tool : tools) t << std::setw(static_cast<int>(width[tool])) << cell[{run, tool}];
    t << "\n";
  }
  t << std::right;
}

}  // namespace

std::string bench_tool_list() {
  std::string list;
  for (const std::string& t : kBenchTools) list += (list.empty() ? "" : ", ") + t;
  return list;
}

std::string bench_table(const json& bench) {
  std::ostringstream t;
  verdict_table(t, bench);
  t << "\n";
  speed_table(t, bench);
  ceiling_lines(t, bench);
  matched_lines(t, bench);
  scaling_lines(t, bench);
  t << "\n";
  quality_table(t, bench);
  if (bench.contains("verify_verdicts") && !bench["verify_verdicts"].empty()) {
    t << "verify verdicts:";
    for (const auto& [verdict, n] : bench["verify_verdicts"].items()) t << " " << n.get<int>() << " " << verdict;
    t << "\n";
  }
  t << kCriteriaNote;
  return t.str();
}

}  // namespace delpsc
