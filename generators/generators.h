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

// One reproducible generator call: what fuzzing draws, shrinks and reports.
struct GeneratorCase {
  std::string family;
  std::uint64_t seed = 1;
  ParamValues params;  // overrides; every value inside its range
};

// A case from `seed`: a family drawn from `families` (all families when empty;
// "composite" only if named), each parameter uniform in its range (integers
// rounded). Parameters named in `fineness_caps` are clamped to at most the
// given value, so fuzzing can keep triangulations small.
GeneratorCase random_generator_case(std::uint64_t seed, const std::vector<std::string>& families = {},
                                    const ParamValues& fineness_caps = {});

// Runs generate_psc on the case.
Psc generate_case(const GeneratorCase& c);

// The command that reproduces the case: "delpsc generate wedge --seed 3 --set angle_deg=4.5".
std::string generator_command(const GeneratorCase& c);

// Places PSCs side by side along x (each shifted so boxes are apart by `gap`
// times the largest diagonal) and merges them into one PSC: indices renumbered,
// `expected` concatenated, complex Betti numbers added. Every input must carry
// `expected`.
Psc combine_side_by_side(const std::vector<Psc>& parts, const std::string& name, double gap = 0.25);

// A human-readable table of families and parameters with their ranges.
std::string describe_generator_families();

}  // namespace delpsc
