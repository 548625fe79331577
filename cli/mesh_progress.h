// The progress of `delpsc mesh` on stderr: phase, vertices, rate and an
// estimate of the time left. On a terminal one line is redrawn in place; on a
// pipe or a log file each phase gets one plain line when it starts and when
// the run ends, so logs stay readable.
#pragma once

#include <cstdio>
#include <string>

#include "mesher/delpsc_mesher.h"
#include "psc/psc.h"

namespace delpsc::cli {

// The vertex count DelPSC's output is expected to reach on this PSC at size
// bound lambda (absolute). DelPSC's surface triangles come out at about 1.45
// area / lambda^2 on CAD models and the output holds about 0.6 vertices per
// surface triangle (fandisk, anchor, part at lambda_rel 0.015 and 0.0075), so
// it is an estimate for the time-left figure, not a budget.
double expected_vertices(const Psc& psc, double lambda, bool surface_only);

class MeshProgressLine {
 public:
  MeshProgressLine(std::FILE* out, bool terminal, double expected_vertices);
  void update(const MeshProgress& p);
  void finish();  // ends the updating line, if one was drawn
  bool shown() const { return shown_; }

 private:
  std::string describe(const MeshProgress& p) const;
  std::FILE* out_;
  bool terminal_;
  double expected_;
  std::string last_phase_;
  bool shown_ = false;
};

}  // namespace delpsc::cli
