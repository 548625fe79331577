// The comparative benchmark: DelPSC, TetGen (on the input surface and on
// DelPSC's own surface), CGAL Mesh_3 and Gmsh on the same inputs in the same run,
// each run as a child process and repeated for medians; every output
// verified by the same checkers. Ratios are against DelPSC.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace delpsc {

// The tools the bench runs: DelPSC, DelPSC with its certificate (`mesh
// --certify`: meshing, judging and refining, all timed) and the peers of
// `delpsc peer`.
inline const std::vector<std::string> kBenchTools{"delpsc", "delpsc-certify", "tetgen", "tetgen-keep", "tetgen-surface", "cgal", "cgal-opt", "cgal-sized",
                                                 "gmsh", "gmsh-hxt", "rt3-ceiling"};
std::string bench_tool_list();  // "delpsc, tetgen, ..."

struct BenchOptions {
  std::string manifest = "corpus/manifest.json";
  std::vector<std::string> cases{"fandisk", "anchor", "part", "paper-wedge"};
  std::vector<double> lambda_rel{0.05};  // several values make a size sweep
  double rho = 2.0;
  int repeats = 3;                       // medians over this many runs
  std::vector<std::string> tools{"delpsc",   "tetgen",   "tetgen-keep", "tetgen-surface", "cgal", "cgal-opt",
                                 "gmsh",     "gmsh-hxt", "rt3-ceiling"};
  bool verify = true;                    // run the checkers on every output
  double time_limit_s = 600;             // per child
  std::string out_dir;                   // bench.json, bench.html, the meshes
  std::string cad_dir = "data/cgal";
  std::string delpsc_binary;             // "" = this executable
};

// Runs the benchmark; writes out_dir/bench.json and out_dir/bench.html and
// returns the figures. Throws InputError for unknown cases or tools.
nlohmann::json run_bench(const BenchOptions& options);

// The tables printed on stdout, one row per (case, lambda, tool) in each:
// speed and memory (vertices, tets, time, vertices per second, peak memory,
// ratios against DelPSC), then quality (min and median dihedral, share of
// tets below 5 and 10 degrees, max radius-edge, min triangle angle,
// Hausdorff distance) with the checkers' verdicts.
std::string bench_table(const nlohmann::json& bench);

}  // namespace delpsc
