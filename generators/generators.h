// Random and parametric PSC generators with known topology (issue 5).
//
// Each family builds a PSC from a construction whose topology is known, and
// writes that truth into `Psc::expected` (per curve closed; per patch betti,
// boundary_loops, orientable; per volume betti; whole-complex betti). Nothing
// here runs a mesher. Output is deterministic given (family, seed, params): the
// only randomness is std::mt19937_64 read through our own portable
// distributions (generators/rng.h).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "psc/psc.h"

namespace delpsc {

// One numeric parameter of a family. Integer parameters take whole values only.
struct ParamSpec {
  std::string name;
  double default_value = 0;
  double min = 0;
  double max = 0;
  bool integer = false;
  std::string description;
};

struct FamilyInfo {
  std::string name;
  std::string category;     // "small-angle", "non-manifold", "smooth", "polyhedral", "paper"
  std::string description;  // one sentence
  std::vector<ParamSpec> params;
};

using ParamValues = std::map<std::string, double>;

// Every family, in the order `delpsc generate --list` shows them.
const std::vector<FamilyInfo>& generator_families();

// The family named `name`, or nullptr.
const FamilyInfo* find_generator_family(const std::string& name);

// Builds family `name` with `seed`; `overrides` replace parameter defaults.
// Throws InputError (rule "generator-family" or "generator-param") for an
// unknown family, an unknown parameter, a value outside [min, max] or a
// fractional value for an integer parameter. The result passes validate().
Psc generate_psc(const std::string& name, std::uint64_t seed, const ParamValues& overrides = {});

// Parses "key=value" into overrides (throws InputError "generator-param").
void parse_param_assignment(const std::string& text, ParamValues& overrides);

// A human-readable table of families and parameters with their ranges.
std::string describe_generator_families();

}  // namespace delpsc
