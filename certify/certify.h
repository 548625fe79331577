// A mesh and the proof that it is right: mesh with DelPSC, judge the written
// mesh with every independent check, and while it is not certified refine
// (halve lambda around the failures, or everywhere) until it is or the
// budget of refinements ends. DelPSC's
// theorem promises a homeomorphic mesh for lambda small enough; this finds
// such a lambda and says which.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mesher/delpsc_mesher.h"
#include "psc/psc.h"
#include "verify/verify.h"

namespace delpsc {

// One mesh-and-judge round.
struct CertifyAttempt {
  double lambda = 0;        // the absolute size bound meshed at
  int zones = 0;            // local refinement zones it was meshed with
  long vertices = 0;
  std::string mesh_status;  // "ok" or "budget_exhausted"
  std::string verdict;      // "pass", "fail", "undecided" (or "not judged" after a budget)
  double mesh_seconds = 0, verify_seconds = 0;
  std::vector<std::string> failing;  // "check: kind on element (vertices ...)", the first few
};

// How a round that did not certify refines: `Local` halves lambda in zones
// around the failing findings (certify/local_refinement.h), and everywhere
// only when no finding can be placed; `Halve` halves lambda everywhere.
enum class Refinement { Local, Halve };
const char* refinement_name(Refinement r);  // "local", "halve"

struct CertifyOptions {
  MeshParameters params;    // the first attempt's
  int max_refinements = 3;  // refinement rounds after the first attempt
  Refinement refinement = Refinement::Local;
  VerifyOptions verify;     // every check by default
  std::function<void(const CertifyAttempt&)> on_attempt;  // after each round
};

struct CertifyResult {
  bool certified = false;
  MeshResult mesh;                      // the last attempt's (the one written)
  VerifyReport report;                  // its judgement, of the file as written
  std::vector<CertifyAttempt> attempts;
  std::vector<SizeZone> zones;          // the last attempt's: with its lambda, what reproduces the mesh
  // Why not certified, naming the failing checks, pairs and elements ("" when certified).
  std::string message;
};

// Meshes psc (validated) and writes each attempt's mesh to `output` (the
// format from its extension), then judges what was written, read back.
// Certified when every check passes: undecided is not certified.
CertifyResult certify_mesh(const Psc& psc, const std::string& output, const CertifyOptions& options);

// The first findings (or undecided reasons) of every check that did not pass.
std::vector<std::string> failing_lines(const VerifyReport& report, int per_check = 5);

}  // namespace delpsc
