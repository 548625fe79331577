#include "psc/psc_json.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "psc/atomic_file.h"
#include "psc/errors.h"

namespace delpsc {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "delpsc-psc";
constexpr int kVersion = 1;

// Shape errors name the JSON path, e.g. "patches[3].triangles[7]".
[[noreturn]] void shape_error(const std::string& source, const std::string& where,
                              const std::string& what) {
  throw InputError("json-shape", where, source + ": " + where + " " + what);
}

const json& require(const json& obj, const char* key, const std::string& source,
                    const std::string& where) {
  auto it = obj.find(key);
  if (it == obj.end()) shape_error(source, where, std::string("has no \"") + key + "\" key");
  return *it;
}

int as_index(const json& j, const std::string& source, const std::string& where) {
  if (!j.is_number_integer()) shape_error(source, where, "must be an integer index, got " + j.dump());
  const auto v = j.get<long long>();
  if (v < -1 || v > 2147483647LL) shape_error(source, where, "is out of the index range: " + j.dump());
  return static_cast<int>(v);
}

std::vector<int> as_index_list(const json& j, const std::string& source, const std::string& where) {
  if (!j.is_array()) shape_error(source, where, "must be an array of indices");
  std::vector<int> out;
  out.reserve(j.size());
  for (size_t i = 0; i < j.size(); ++i)
    out.push_back(as_index(j[i], source, where + "[" + std::to_string(i) + "]"));
  return out;
}

std::optional<std::vector<int>> opt_int_list(const json& obj, const char* key,
                                             const std::string& source, const std::string& where) {
  auto it = obj.find(key);
  if (it == obj.end()) return std::nullopt;
  return as_index_list(*it, source, where + "." + key);
}

ExpectedElement parse_expected_element(const json& j, const std::string& source,
                                       const std::string& where) {
  if (!j.is_object()) shape_error(source, where, "must be an object");
  ExpectedElement e;
  e.betti = opt_int_list(j, "betti", source, where);
  if (auto it = j.find("boundary_loops"); it != j.end())
    e.boundary_loops = as_index(*it, source, where + ".boundary_loops");
  for (const char* key : {"orientable", "closed"}) {
    auto it = j.find(key);
    if (it == j.end()) continue;
    if (!it->is_boolean()) shape_error(source, where + "." + key, "must be true or false");
    (std::string(key) == "orientable" ? e.orientable : e.closed) = it->get<bool>();
  }
  return e;
}

std::vector<ExpectedElement> parse_expected_list(const json& obj, const char* key,
                                                 const std::string& source) {
  std::vector<ExpectedElement> out;
  auto it = obj.find(key);
  if (it == obj.end()) return out;
  const std::string where = std::string("expected.") + key;
  if (!it->is_array()) shape_error(source, where, "must be an array");
  for (size_t i = 0; i < it->size(); ++i)
    out.push_back(parse_expected_element((*it)[i], source, where + "[" + std::to_string(i) + "]"));
  return out;
}

Expected parse_expected(const json& j, const std::string& source) {
  if (!j.is_object()) shape_error(source, "expected", "must be an object");
  Expected e;
  e.curves = parse_expected_list(j, "curves", source);
  e.patches = parse_expected_list(j, "patches", source);
  e.volumes = parse_expected_list(j, "volumes", source);
  if (auto it = j.find("complex"); it != j.end()) {
    if (!it->is_object()) shape_error(source, "expected.complex", "must be an object");
    e.complex_betti = opt_int_list(*it, "betti", source, "expected.complex");
  }
  return e;
}

json expected_element_json(const ExpectedElement& e) {
  json j = json::object();
  if (e.betti) j["betti"] = *e.betti;
  if (e.boundary_loops) j["boundary_loops"] = *e.boundary_loops;
  if (e.orientable) j["orientable"] = *e.orientable;
  if (e.closed) j["closed"] = *e.closed;
  return j;
}

json expected_json(const Expected& e) {
  json j = json::object();
  auto list = [](const std::vector<ExpectedElement>& v) {
    json a = json::array();
    for (const auto& x : v) a.push_back(expected_element_json(x));
    return a;
  };
  if (!e.curves.empty()) j["curves"] = list(e.curves);
  if (!e.patches.empty()) j["patches"] = list(e.patches);
  if (!e.volumes.empty()) j["volumes"] = list(e.volumes);
  if (e.complex_betti) j["complex"] = {{"betti", *e.complex_betti}};
  return j;
}

// One array of small items, one item per line: readable, diff-friendly.
template <class Items, class ToJson>
void write_array(std::ostringstream& out, const char* key, const Items& items, ToJson to_json,
                 bool last = false) {
  out << "  \"" << key << "\": [";
  for (size_t i = 0; i < items.size(); ++i)
    out << (i ? ",\n    " : "\n    ") << to_json(items[i]).dump();
  out << (items.empty() ? "]" : "\n  ]") << (last ? "\n" : ",\n");
}

}  // namespace

Psc parse_psc_json(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError("json-syntax", source,
                     source + ": not valid JSON (" + std::string(e.what()) + ")");
  } catch (const json::out_of_range& e) {
    // nlohmann refuses numbers beyond the double range, such as 1e999.
    throw InputError("vertex-finite", source,
                     source + ": a number is out of range, not a finite double (" + std::string(e.what()) + ")");
  }
  if (!root.is_object()) shape_error(source, "top level", "must be a JSON object");
  const json& format = require(root, "format", source, "top level");
  if (!format.is_string() || format.get<std::string>() != kFormat)
    throw InputError("format-tag", source,
                     source + ": \"format\" must be \"" + kFormat + "\", got " + format.dump());
  const json& version = require(root, "version", source, "top level");
  if (!version.is_number_integer() || version.get<long long>() < 1 ||
      version.get<long long>() > kVersion)
    throw InputError("format-version", source,
                     source + ": \"version\" " + version.dump() + " is not supported (this build reads 1)");

  Psc psc;
  if (auto it = root.find("name"); it != root.end()) {
    if (!it->is_string()) shape_error(source, "name", "must be a string");
    psc.name = it->get<std::string>();
  }

  const json& vertices = require(root, "vertices", source, "top level");
  if (!vertices.is_array()) shape_error(source, "vertices", "must be an array of [x, y, z]");
  psc.vertices.reserve(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    const json& v = vertices[i];
    const std::string where = "vertices[" + std::to_string(i) + "]";
    if (!v.is_array() || v.size() != 3) shape_error(source, where, "must be [x, y, z], got " + v.dump());
    Point3 p;
    for (int k = 0; k < 3; ++k) {
      if (!v[k].is_number()) shape_error(source, where, "must hold three numbers, got " + v.dump());
      p[k] = v[k].get<double>();
    }
    psc.vertices.push_back(p);
  }

  if (auto it = root.find("corners"); it != root.end())
    psc.corners = as_index_list(*it, source, "corners");

  if (auto it = root.find("curves"); it != root.end()) {
    if (!it->is_array()) shape_error(source, "curves", "must be an array");
    for (size_t i = 0; i < it->size(); ++i) {
      const json& c = (*it)[i];
      const std::string where = "curves[" + std::to_string(i) + "]";
      if (!c.is_object()) shape_error(source, where, "must be an object");
      Curve curve;
      curve.vertices = as_index_list(require(c, "vertices", source, where), source, where + ".vertices");
      if (auto cl = c.find("closed"); cl != c.end()) {
        if (!cl->is_boolean()) shape_error(source, where + ".closed", "must be true or false");
        curve.closed = cl->get<bool>();
      }
      psc.curves.push_back(std::move(curve));
    }
  }

  if (auto it = root.find("patches"); it != root.end()) {
    if (!it->is_array()) shape_error(source, "patches", "must be an array");
    for (size_t i = 0; i < it->size(); ++i) {
      const json& p = (*it)[i];
      const std::string where = "patches[" + std::to_string(i) + "]";
      if (!p.is_object()) shape_error(source, where, "must be an object");
      Patch patch;
      const json& tris = require(p, "triangles", source, where);
      if (!tris.is_array()) shape_error(source, where + ".triangles", "must be an array");
      patch.triangles.reserve(tris.size());
      for (size_t t = 0; t < tris.size(); ++t) {
        const std::string tw = where + ".triangles[" + std::to_string(t) + "]";
        if (!tris[t].is_array() || tris[t].size() != 3)
          shape_error(source, tw, "must be three vertex indices, got " + tris[t].dump());
        const auto idx = as_index_list(tris[t], source, tw);
        patch.triangles.push_back({idx[0], idx[1], idx[2]});
      }
      if (auto vol = p.find("volumes"); vol != p.end()) {
        const auto v = as_index_list(*vol, source, where + ".volumes");
        if (v.size() != 2) shape_error(source, where + ".volumes", "must be [front, back]");
        patch.volumes = {v[0], v[1]};
      }
      psc.patches.push_back(std::move(patch));
    }
  }

  if (auto it = root.find("volumes"); it != root.end()) {
    if (!it->is_array()) shape_error(source, "volumes", "must be an array");
    for (size_t i = 0; i < it->size(); ++i) {
      const json& v = (*it)[i];
      const std::string where = "volumes[" + std::to_string(i) + "]";
      if (!v.is_object()) shape_error(source, where, "must be an object");
      Volume volume;
      if (auto n = v.find("name"); n != v.end()) {
        if (!n->is_string()) shape_error(source, where + ".name", "must be a string");
        volume.name = n->get<std::string>();
      }
      psc.volumes.push_back(std::move(volume));
    }
  }

  if (auto it = root.find("expected"); it != root.end()) psc.expected = parse_expected(*it, source);
  return psc;
}

Psc read_psc_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("file-readable", path, "cannot open " + path);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (buffer.str().empty()) throw InputError("file-empty", path, path + ": the file is empty");
  return parse_psc_json(buffer.str(), path);
}

std::string psc_to_json_text(const Psc& psc) {
  std::ostringstream out;
  out << "{\n  \"format\": \"" << kFormat << "\",\n  \"version\": " << kVersion << ",\n";
  out << "  \"name\": " << json(psc.name).dump() << ",\n";
  write_array(out, "vertices", psc.vertices, [](const Point3& p) { return json(p); });
  out << "  \"corners\": " << json(psc.corners).dump() << ",\n";
  write_array(out, "curves", psc.curves, [](const Curve& c) {
    return json{{"vertices", c.vertices}, {"closed", c.closed}};
  });
  write_array(out, "patches", psc.patches, [](const Patch& p) {
    return json{{"triangles", p.triangles}, {"volumes", p.volumes}};
  });
  const bool has_expected = psc.expected.has_value();
  write_array(out, "volumes", psc.volumes, [](const Volume& v) { return json{{"name", v.name}}; },
              !has_expected);
  if (has_expected) out << "  \"expected\": " << expected_json(*psc.expected).dump() << "\n";
  out << "}\n";
  return out.str();
}

void write_psc_json(const Psc& psc, const std::string& path) {
  write_text_atomically(path, psc_to_json_text(psc));
}

}  // namespace delpsc
