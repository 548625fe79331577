// The table of families: --list, the CLI and the test sweep all read it.
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "generators/builder.h"
#include "psc/errors.h"

namespace delpsc {
namespace {

const std::vector<gen::FamilyEntry>& entries() {
  static const std::vector<gen::FamilyEntry> table = [] {
    std::vector<gen::FamilyEntry> t;
    gen::register_small_angle_families(t);
    gen::register_nonmanifold_families(t);
    gen::register_smooth_families(t);
    gen::register_polyhedral_families(t);
    gen::register_composite_families(t);
    return t;
  }();
  return table;
}

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

const std::vector<FamilyInfo>& generator_families() {
  static const std::vector<FamilyInfo> infos = [] {
    std::vector<FamilyInfo> out;
    for (const auto& e : entries()) out.push_back(e.info);
    return out;
  }();
  return infos;
}

const FamilyInfo* find_generator_family(const std::string& name) {
  for (const FamilyInfo& f : generator_families())
    if (f.name == name) return &f;
  return nullptr;
}

Psc generate_psc(const std::string& name, std::uint64_t seed, const ParamValues& overrides) {
  const gen::FamilyEntry* entry = nullptr;
  for (const auto& e : entries())
    if (e.info.name == name) entry = &e;
  if (!entry)
    throw InputError("generator-family", name,
                     "unknown generator family '" + name + "' (delpsc generate --list shows them)");
  ParamValues values;
  for (const ParamSpec& p : entry->info.params) values[p.name] = p.default_value;
  for (const auto& [key, value] : overrides) {
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& p : entry->info.params)
      if (p.name == key) spec = &p;
    if (!spec) throw InputError("generator-param", key, "family '" + name + "' has no parameter '" + key + "'");
    if (!std::isfinite(value) || value < spec->min || value > spec->max)
      throw InputError("generator-param", key,
                       "parameter '" + key + "' of family '" + name + "' is " + format_number(value) +
                           ", outside its range [" + format_number(spec->min) + ", " + format_number(spec->max) +
                           "]");
    if (spec->integer && value != std::floor(value))
      throw InputError("generator-param", key,
                       "parameter '" + key + "' of family '" + name + "' takes whole numbers, not " +
                           format_number(value));
    values[key] = value;
  }
  // Mix the family name into the seed so families do not share streams.
  std::uint64_t mixed = seed * 0x9E3779B97F4A7C15ULL;
  for (unsigned char c : name) mixed = (mixed ^ c) * 0x100000001B3ULL;
  gen::Rng rng(mixed);
  std::string instance = name;
  if (seed != 1 || !overrides.empty()) {
    instance += "-s" + std::to_string(seed);
    for (const auto& [key, value] : overrides) instance += "-" + key + format_number(value);
  }
  return entry->generate(rng, gen::Params(values), instance);
}

void parse_param_assignment(const std::string& text, ParamValues& overrides) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("generator-param", text, "expected key=value, got '" + text + "'");
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0')
    throw InputError("generator-param", key, "value of '" + key + "' is not a number: '" + value + "'");
  overrides[key] = x;
}

std::string describe_generator_families() {
  std::ostringstream out;
  for (const FamilyInfo& f : generator_families()) {
    out << f.name << "  [" << f.category << "]  " << f.description << "\n";
    for (const ParamSpec& p : f.params)
      out << "    " << p.name << " = " << format_number(p.default_value) << "  in [" << format_number(p.min)
          << ", " << format_number(p.max) << "]" << (p.integer ? " (integer)" : "") << "  " << p.description
          << "\n";
  }
  return out.str();
}

}  // namespace delpsc
