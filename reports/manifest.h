// The corpus manifest (corpus/manifest.json): every named case, where its
// input comes from, its parameter sets, its tags and what it expects.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace delpsc {

struct CaseSource {
  enum class Kind { Cad, Generator, File };
  Kind kind = Kind::File;
  std::string path;                       // Cad: file in data/cgal; File: path relative to the manifest
  std::string family;                     // Generator
  std::uint64_t seed = 0;                 // Generator
  std::map<std::string, double> params;   // Generator overrides
  std::string describe() const;           // "cad:fandisk.off", "generator:wedge seed=1 angle_deg=5"
};

// One run of a case: DelPSC's parameters and what must hold afterwards.
struct ParamSet {
  std::string name;                       // "coarse", "fine"
  double lambda_rel = 0.05;               // fraction of the bounding-box diagonal
  double rho = 2.0;                       // radius-edge bound
  bool surface_only = false;
  double time_limit_s = 120;              // per child process
  long memory_mb = 4096;
  std::vector<std::string> must_pass;     // checks that must pass ("manifold", ...)
  // Count ranges the output must fall in: "points", "triangles", "tetrahedra".
  std::map<std::string, std::array<double, 2>> counts;
};

struct CorpusCase {
  std::string name;
  CaseSource source;
  std::vector<std::string> tags;          // smoke, nightly, small-angle, non-manifold, smooth, cad, regression
  std::vector<ParamSet> params;
  // Replaces `delpsc mesh` for this case (tests of the harness itself, or
  // another mesher): placeholders {input} {output} {report} {lambda_rel} {rho}
  // {delpsc} (this executable).
  std::vector<std::string> mesh_command;
  std::string note;                       // why the case is here
  bool has_tag(const std::string& tag) const;
};

struct Manifest {
  std::string path;                       // where it was read from
  std::vector<CorpusCase> cases;
};

// Reads and checks a manifest: unique case names, known source kinds, at
// least one parameter set per case. Throws InputError naming the case.
Manifest read_manifest(const std::string& path);

// The cases having any of `tags` (all when empty), then the i-th of n
// slices (shard = {i, n}, 1-based; {1, 1} = all): case k goes to slice
// (k mod n) + 1, so slices are balanced and stable as the corpus grows.
std::vector<CorpusCase> select_cases(const Manifest& manifest, const std::vector<std::string>& tags,
                                     std::array<int, 2> shard = {1, 1});

// "2/4" -> {2, 4}. Throws InputError for anything else (0/4, 5/4, x).
std::array<int, 2> parse_shard(const std::string& text);

}  // namespace delpsc
