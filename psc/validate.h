// Validation of a PSC against every rule of shared/psc-format.md section 1.
#pragma once

#include <string>
#include <vector>

#include "psc/psc.h"

namespace delpsc {

struct Violation {
  std::string rule;     // stable id, e.g. "patch-boundary-on-curve"
  std::string element;  // "patch:4", "curve:0", "vertex:17", "file"
  std::string message;  // full sentence naming the element and indices
};

struct ValidationOptions {
  // Pairwise test of all triangles for crossings (CGAL AABB tree); the most
  // expensive rule, so callers that built the PSC themselves may skip it.
  bool check_crossings = true;
  // A triangle whose area is below this fraction of diagonal^2 is degenerate.
  double degenerate_area_rel = 1e-14;
  // Stop collecting after this many violations (the rest are counted only).
  int max_violations = 50;
};

struct ValidationResult {
  std::vector<Violation> violations;  // at most max_violations of them
  int total = 0;                      // how many there were in all
  bool ok() const { return total == 0; }
};

// Checks every rule and returns all violations found (none stops the others,
// except that index errors skip the geometric rules that would read out of
// range). Never throws for rule violations.
ValidationResult validate(const Psc& psc, const ValidationOptions& options = {});

// validate(), then throws InputError carrying the first violation's rule and
// element, with a message listing the first few and the total count.
void require_valid(const Psc& psc, const ValidationOptions& options = {});

}  // namespace delpsc
