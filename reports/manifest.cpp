#include "reports/manifest.h"

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "psc/errors.h"

namespace delpsc {
namespace {

using nlohmann::json;

[[noreturn]] void manifest_error(const std::string& path, const std::string& where, const std::string& what) {
  throw InputError("manifest", where, path + ": " + where + ": " + what + " [manifest]");
}

template <class T>
T get_or(const json& j, const char* key, T fallback) {
  auto it = j.find(key);
  return it == j.end() ? fallback : it->get<T>();
}

ParamSet parse_params(const json& j, const ParamSet& defaults) {
  ParamSet p = defaults;
  p.name = get_or<std::string>(j, "name", p.name);
  p.lambda_rel = get_or(j, "lambda_rel", p.lambda_rel);
  p.rho = get_or(j, "rho", p.rho);
  p.surface_only = get_or(j, "surface_only", p.surface_only);
  p.time_limit_s = get_or(j, "time_limit_s", p.time_limit_s);
  p.memory_mb = get_or(j, "memory_mb", p.memory_mb);
  if (j.contains("must_pass")) p.must_pass = j["must_pass"].get<std::vector<std::string>>();
  if (j.contains("counts"))
    for (const auto& [key, range] : j["counts"].items()) p.counts[key] = range.get<std::array<double, 2>>();
  return p;
}

CaseSource parse_source(const json& j, const std::string& path, const std::string& where) {
  CaseSource s;
  if (j.contains("cad")) {
    s.kind = CaseSource::Kind::Cad;
    s.path = j["cad"].get<std::string>();
  } else if (j.contains("generator")) {
    s.kind = CaseSource::Kind::Generator;
    s.family = j["generator"].get<std::string>();
    s.seed = get_or<std::uint64_t>(j, "seed", 1);
    if (j.contains("set"))
      for (const auto& [key, value] : j["set"].items()) s.params[key] = value.get<double>();
  } else if (j.contains("file")) {
    s.kind = CaseSource::Kind::File;
    s.path = j["file"].get<std::string>();
  } else {
    manifest_error(path, where, "source must name \"cad\", \"generator\" or \"file\"");
  }
  return s;
}

}  // namespace

std::string CaseSource::describe() const {
  std::ostringstream s;
  switch (kind) {
    case Kind::Cad: s << "cad:" << path; break;
    case Kind::File: s << "file:" << path; break;
    case Kind::Generator:
      s << "generator:" << family << " seed=" << seed;
      for (const auto& [k, v] : params) s << " " << k << "=" << v;
      break;
  }
  return s.str();
}

bool CorpusCase::has_tag(const std::string& tag) const {
  for (const std::string& t : tags)
    if (t == tag) return true;
  return false;
}

Manifest read_manifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("file-readable", path, "cannot open the corpus manifest " + path);
  json root;
  try {
    root = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError("json-syntax", path, path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  Manifest m;
  m.path = path;
  try {
    if (get_or<std::string>(root, "format", "") != "delpsc-corpus")
      manifest_error(path, "top level", "\"format\" must be \"delpsc-corpus\"");
    ParamSet defaults;
    if (root.contains("defaults")) defaults = parse_params(root["defaults"], defaults);
    std::set<std::string> names;
    for (const json& c : root.at("cases")) {
      CorpusCase k;
      k.name = c.at("name").get<std::string>();
      const std::string where = "case " + k.name;
      if (!names.insert(k.name).second) manifest_error(path, where, "the name is used twice");
      k.source = parse_source(c.at("source"), path, where);
      k.tags = get_or<std::vector<std::string>>(c, "tags", {});
      k.mesh_command = get_or<std::vector<std::string>>(c, "mesh_command", {});
      k.note = get_or<std::string>(c, "note", "");
      for (const json& p : c.at("params")) k.params.push_back(parse_params(p, defaults));
      if (k.params.empty()) manifest_error(path, where, "needs at least one parameter set");
      for (const ParamSet& p : k.params)
        if (p.name.empty()) manifest_error(path, where, "every parameter set needs a name");
      m.cases.push_back(std::move(k));
    }
  } catch (const json::exception& e) {
    throw InputError("manifest", path, path + ": malformed manifest (" + std::string(e.what()) + ") [manifest]");
  }
  return m;
}

std::vector<CorpusCase> select_cases(const Manifest& manifest, const std::vector<std::string>& tags,
                                     std::array<int, 2> shard) {
  std::vector<CorpusCase> tagged;
  for (const CorpusCase& c : manifest.cases) {
    bool keep = tags.empty();
    for (const std::string& t : tags) keep = keep || c.has_tag(t);
    if (keep) tagged.push_back(c);
  }
  std::vector<CorpusCase> slice;
  for (size_t k = 0; k < tagged.size(); ++k)
    if (static_cast<int>(k % shard[1]) + 1 == shard[0]) slice.push_back(tagged[k]);
  return slice;
}

std::array<int, 2> parse_shard(const std::string& text) {
  int i = 0, n = 0;
  char slash = 0;
  std::istringstream s(text);
  if (!(s >> i >> slash >> n) || slash != '/' || n < 1 || i < 1 || i > n || !s.eof())
    throw InputError("shard", "--shard", "--shard must be i/n with 1 <= i <= n, got '" + text + "'");
  return {i, n};
}

}  // namespace delpsc
