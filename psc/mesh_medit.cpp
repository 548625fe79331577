// Medit .mesh (ASCII), as read by Gmsh, CGAL and MMG. Refs are element id + 1.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "psc/claimed_count.h"
#include "psc/errors.h"
#include "psc/mesh_formats.h"

namespace delpsc {
namespace {

// The first line a delpsc-written file carries: its labels are ours.
constexpr const char* kSignature = "# delpsc stratified mesh";

// Whitespace-separated tokens with the line each came from; '#' starts a
// comment to the end of its line.
class Tokens {
 public:
  Tokens(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}
  bool next(std::string& tok) {
    while (true) {
      if (line_stream_ >> tok) {
        if (tok[0] != '#') return true;
        line_stream_.setstate(std::ios::eofbit);  // the rest of the line is a comment
        continue;
      }
      std::string line;
      if (!std::getline(in_, line)) return false;
      ++line_;
      line_stream_.clear();
      line_stream_.str(line);
    }
  }
  std::string word(const std::string& what) {
    std::string t;
    if (!next(t)) fail(what + " expected, but the file ends");
    return t;
  }
  long long integer(const std::string& what) {
    const std::string t = word(what);
    char* end = nullptr;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (*end != '\0') fail(what + " must be an integer, got '" + t + "'");
    return v;
  }
  double real(const std::string& what) {
    const std::string t = word(what);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (*end != '\0') fail(what + " must be a number, got '" + t + "'");
    if (!std::isfinite(v)) fail(what + " is not finite: '" + t + "'");
    return v;
  }
  int line() const { return line_; }
  [[noreturn]] void fail(const std::string& message, const std::string& rule = "medit-syntax") const {
    throw InputError(rule, source_, source_ + " line " + std::to_string(line_) + ": " + message + " [" + rule + "]");
  }

 private:
  std::istream& in_;
  std::string source_;
  std::istringstream line_stream_;
  int line_ = 0;
};

// Numbers in one record of each standard section delpsc knows: those it
// reads, and those it reads past (MMG and Gmsh write them), whose records
// are parsed, so a malformed one is refused, and then dropped.
const std::map<std::string, int>& section_fields() {
  static const std::map<std::string, int> fields = {
      {"Vertices", 4},          {"Corners", 1},               {"Edges", 3},
      {"Triangles", 4},         {"Tetrahedra", 5},            {"Ridges", 1},
      {"RequiredVertices", 1},  {"RequiredEdges", 1},         {"RequiredTriangles", 1},
      {"RequiredTetrahedra", 1}, {"Normals", 3},              {"Tangents", 3},
      {"NormalAtVertices", 2},  {"NormalAtTriangleVertices", 3}, {"TangentAtVertices", 2},
      {"TangentAtEdges", 3}};
  return fields;
}

// Numbers in one record of a section (1 for a section delpsc does not know).
int min_fields(const std::string& section) {
  const auto it = section_fields().find(section);
  return it == section_fields().end() ? 1 : it->second;
}

// Cells delpsc cannot judge: a mesh with them is not simplicial.
bool is_non_simplicial_section(const std::string& key) {
  return key == "Quadrilaterals" || key == "Hexahedra" || key == "Prisms" || key == "Pyramids";
}

void write_section_header(std::FILE* f, const char* name, size_t count) {
  std::fprintf(f, "\n%s\n%zu\n", name, count);
}

}  // namespace

void write_medit(const StratifiedMesh& mesh, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError("output-writable", path, "cannot open " + path + " for writing");
  // Only labels that are ours get the signature; a peer's output written
  // here stays foreign, so the checkers still assign its cells by geometry.
  if (mesh.labels_trusted)
    std::fprintf(f, "MeshVersionFormatted 2\n%s v1 (refs are element id + 1)\nDimension 3\n", kSignature);
  else
    std::fprintf(f, "MeshVersionFormatted 2\n# labels from another mesher, written by delpsc\nDimension 3\n");
  write_section_header(f, "Vertices", mesh.points.size());
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    const Point3& p = mesh.points[i];
    const int dim = i < mesh.point_dimension.size() ? mesh.point_dimension[i] : -1;
    std::fprintf(f, "%.17g %.17g %.17g %d\n", p[0], p[1], p[2], dim < 0 ? 0 : dim);
  }
  if (!mesh.corners.empty()) {
    write_section_header(f, "Corners", mesh.corners.size());
    for (const auto& c : mesh.corners) std::fprintf(f, "%d\n", c.vertex + 1);
  }
  write_section_header(f, "Edges", mesh.edges.size());
  for (const auto& e : mesh.edges) std::fprintf(f, "%d %d %d\n", e.v[0] + 1, e.v[1] + 1, e.curve + 1);
  write_section_header(f, "Triangles", mesh.triangles.size());
  for (const auto& t : mesh.triangles) std::fprintf(f, "%d %d %d %d\n", t.v[0] + 1, t.v[1] + 1, t.v[2] + 1, t.patch + 1);
  write_section_header(f, "Tetrahedra", mesh.tets.size());
  for (const auto& t : mesh.tets)
    std::fprintf(f, "%d %d %d %d %d\n", t.v[0] + 1, t.v[1] + 1, t.v[2] + 1, t.v[3] + 1, t.volume + 1);
  std::fprintf(f, "\nEnd\n");
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw InputError("output-writable", path, "cannot write " + path);
}

StratifiedMesh read_medit(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("file-readable", path, "cannot open " + path);
  std::string first_line;
  std::getline(in, first_line);
  std::string second_line;
  std::getline(in, second_line);
  const bool ours = second_line.rfind(kSignature, 0) == 0;
  in.clear();
  in.seekg(0);

  Tokens tok(in, path);
  const std::uintmax_t bytes = file_bytes(path);
  StratifiedMesh mesh;
  mesh.has_weights = false;
  mesh.labels_trusted = ours;
  std::string key;
  if (!tok.next(key)) tok.fail("the file is empty");
  if (key != "MeshVersionFormatted") tok.fail("must start with MeshVersionFormatted, got '" + key + "'");
  tok.integer("the version");
  bool ended = false;
  while (tok.next(key)) {
    auto count_of = [&](const std::string& section) {
      const long long n = tok.integer("the record count of " + section);
      if (n < 0 || n > 500000000) tok.fail(section + " has an impossible record count " + std::to_string(n));
      // A record is at least one number and a separator per field.
      require_count_fits(n, 2 * min_fields(section), bytes, path, path + " " + section, section + " records");
      return static_cast<size_t>(n);
    };
    auto index = [&](const std::string& section, size_t record) {
      const long long v = tok.integer(section + " record " + std::to_string(record) + " vertex");
      if (v < 1 || v > static_cast<long long>(mesh.points.size()))
        tok.fail(section + " record " + std::to_string(record) + " uses vertex " + std::to_string(v) + ", but there are " +
                 std::to_string(mesh.points.size()) + " vertices (1-based)");
      return static_cast<int>(v - 1);
    };
    auto ref = [&](const std::string& section, size_t record) {
      return static_cast<int>(tok.integer(section + " record " + std::to_string(record) + " ref")) - 1;
    };
    if (key == "Dimension") {
      if (tok.integer("the dimension") != 3) tok.fail("only Dimension 3 is supported");
    } else if (key == "Vertices") {
      const size_t n = count_of(key);
      mesh.points.reserve(n);
      for (size_t i = 0; i < n; ++i) {
        const std::string w = "Vertices record " + std::to_string(i + 1);
        Point3 p{tok.real(w + " x"), tok.real(w + " y"), tok.real(w + " z")};
        const long long r = tok.integer(w + " ref");
        mesh.points.push_back(p);
        mesh.point_dimension.push_back(ours ? static_cast<int>(r) : -1);
      }
      mesh.weights.assign(n, 0.0);
    } else if (key == "Corners") {
      const size_t n = count_of(key);
      for (size_t i = 0; i < n; ++i) mesh.corners.push_back({index(key, i + 1), static_cast<int>(i)});
    } else if (key == "Edges") {
      const size_t n = count_of(key);
      for (size_t i = 0; i < n; ++i) {
        StratifiedMesh::Edge e;
        for (int& v : e.v) v = index(key, i + 1);
        e.curve = ref(key, i + 1);
        mesh.edges.push_back(e);
      }
    } else if (key == "Triangles") {
      const size_t n = count_of(key);
      for (size_t i = 0; i < n; ++i) {
        StratifiedMesh::Triangle t;
        for (int& v : t.v) v = index(key, i + 1);
        t.patch = ref(key, i + 1);
        mesh.triangles.push_back(t);
      }
    } else if (key == "Tetrahedra") {
      const size_t n = count_of(key);
      for (size_t i = 0; i < n; ++i) {
        StratifiedMesh::Tetra t;
        for (int& v : t.v) v = index(key, i + 1);
        t.volume = ref(key, i + 1);
        mesh.tets.push_back(t);
      }
    } else if (key == "End") {
      ended = true;
      break;
    } else if (is_non_simplicial_section(key)) {
      tok.fail("section " + key + ": delpsc judges simplicial meshes only (vertices, edges, triangles, tetrahedra)",
               "medit-non-simplicial");
    } else if (section_fields().count(key)) {
      const int fields = min_fields(key);
      const int line = tok.line();
      const size_t n = count_of(key);
      for (size_t i = 0; i < n; ++i)
        for (int f = 0; f < fields; ++f) tok.real(key + " record " + std::to_string(i + 1));
      mesh.reader_notes.push_back(key + " (line " + std::to_string(line) + "): " + std::to_string(n) +
                                  " records read and not used");
    } else {
      tok.fail("unknown section '" + key + "' (delpsc reads Vertices, Corners, Edges, Triangles, Tetrahedra and "
               "reads past Ridges, Required*, Normals, Tangents, NormalAt*, TangentAt*)");
    }
  }
  if (!ended) tok.fail("the file ends without 'End' (truncated?)");
  if (mesh.points.empty()) tok.fail("has no Vertices section");
  check_mesh_consistency(mesh, path);
  return mesh;
}

}  // namespace delpsc
