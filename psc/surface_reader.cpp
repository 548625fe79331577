#include "psc/surface_reader.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include "psc/claimed_count.h"
#include "psc/errors.h"

namespace delpsc {
namespace {

// OFF is read by our own parser so that a bad file gets a message naming the
// line and the record (CGAL's reader only says that it failed).
class OffParser {
 public:
  OffParser(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}

  TriangleSoup parse() {
    std::string header = next_line("the OFF header");
    std::istringstream hs(header);
    std::string tag;
    hs >> tag;
    if (tag.size() < 3 || tag.compare(tag.size() - 3, 3, "OFF") != 0)
      fail("must start with OFF, got '" + tag + "'");
    if (tag != "OFF" && tag != "COFF" && tag != "NOFF" && tag != "CNOFF")
      fail("the variant '" + tag + "' is not supported (OFF, COFF, NOFF, CNOFF are)");
    long long nv = -1, nf = -1, ne = 0;
    if (!(hs >> nv)) {
      std::istringstream cs(next_line("the vertex and face counts"));
      if (!(cs >> nv >> nf >> ne)) fail("the counts line must hold three integers");
    } else if (!(hs >> nf)) {
      fail("the header must give vertex, face and edge counts");
    }
    if (nv < 0 || nf < 0 || nv > 100000000 || nf > 100000000)
      fail("impossible counts: " + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces");
    // "0 0 0\n" and "3 0 1 2\n": the shortest vertex and face records.
    const std::uintmax_t bytes = file_bytes(path_);
    const std::string where = path_ + " line " + std::to_string(line_);
    require_count_fits(nv, 6, bytes, path_, where, "vertices");
    require_count_fits(nf, 8, bytes, path_, where, "faces");
    TriangleSoup soup;
    soup.points.reserve(nv);
    for (long long i = 0; i < nv; ++i) {
      std::istringstream ls(next_line("vertex " + std::to_string(i)));
      Point3 p;
      std::string tok;
      for (int k = 0; k < 3; ++k) {
        if (!(ls >> tok)) fail("vertex " + std::to_string(i) + " needs three coordinates");
        char* end = nullptr;
        p[k] = std::strtod(tok.c_str(), &end);
        if (*end != '\0') fail("vertex " + std::to_string(i) + " has a coordinate that is not a number: '" + tok + "'");
        if (!std::isfinite(p[k]))
          throw InputError("vertex-finite", "vertex:" + std::to_string(i),
                           path_ + " line " + std::to_string(line_) + ": vertex:" + std::to_string(i) +
                               " has a non-finite coordinate '" + tok + "' [vertex-finite]");
      }
      soup.points.push_back(p);
    }
    for (long long f = 0; f < nf; ++f) {
      std::istringstream ls(next_line("face " + std::to_string(f)));
      long long n = 0;
      if (!(ls >> n)) fail("face " + std::to_string(f) + " must start with its vertex count");
      if (n < 3) fail("face " + std::to_string(f) + " has " + std::to_string(n) + " vertices; a face needs at least 3");
      std::vector<int> poly;
      for (long long k = 0; k < n; ++k) {
        long long v = -1;
        if (!(ls >> v)) fail("face " + std::to_string(f) + " lists fewer than " + std::to_string(n) + " vertices");
        if (v < 0 || v >= nv)
          throw InputError("index-range", "face:" + std::to_string(f),
                           path_ + " line " + std::to_string(line_) + ": face " + std::to_string(f) + " uses vertex " +
                               std::to_string(v) + ", but there are " + std::to_string(nv) + " vertices [index-range]");
        poly.push_back(static_cast<int>(v));
      }
      if (n > 3) ++soup.fan_triangulated_polygons;
      for (size_t i = 1; i + 1 < poly.size(); ++i) soup.triangles.push_back({poly[0], poly[i], poly[i + 1]});
    }
    return soup;
  }

 private:
  // The next line that is neither blank nor a comment.
  std::string next_line(const std::string& what) {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
    }
    fail(what + " expected, but the file ends at line " + std::to_string(line_) + " (truncated?)");
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError("off-syntax", path_, path_ + " line " + std::to_string(line_) + ": " + message + " [off-syntax]");
  }

  std::istream& in_;
  std::string path_;
  int line_ = 0;
};

bool has_extension(const std::string& path, const char* wanted) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == wanted;
}

// One PLY property as CGAL 5.5 reads it (it skips types it does not know).
struct PlyProperty {
  std::string name;
  std::string type;       // the scalar's type, or a list's index type
  std::string size_type;  // a list's length type; empty for a scalar
};
struct PlyElement {
  std::string name;
  long long items = 0;
  int line = 0;
  std::vector<PlyProperty> properties;
};
struct PlyHeader {
  std::size_t format = 0;  // CGAL's numbering: 0 ascii, 1 little endian, 2 big endian
  std::streamoff body = 0;
  std::vector<PlyElement> elements;
};

// Calls f with a value of the PLY type `type` (char ... double), or returns false.
template <class F>
bool with_ply_type(const std::string& type, F&& f) {
  if (type == "char" || type == "int8") return f(std::int8_t{}), true;
  if (type == "uchar" || type == "uint8") return f(std::uint8_t{}), true;
  if (type == "short" || type == "int16") return f(std::int16_t{}), true;
  if (type == "ushort" || type == "uint16") return f(std::uint16_t{}), true;
  if (type == "int" || type == "int32") return f(std::int32_t{}), true;
  if (type == "uint" || type == "uint32") return f(std::uint32_t{}), true;
  if (type == "float" || type == "float32") return f(float{}), true;
  if (type == "double" || type == "float64") return f(double{}), true;
  return false;
}

// CGAL's PLY reader (5.5) trusts the header where it reads: a "property" line
// is added to the last element declared without checking that there is one
// (std::vector::back() of an empty vector), and the first property named x, y
// or z of a vertex element (source or target of a halfedge element) is cast to
// the type CGAL expects (float or double; unsigned int) and dereferenced
// unchecked when it has another. Both are undefined behaviour, found by the ply
// fuzz harnesses (tests/fuzz_readers/findings/ply_*): refused here, before
// CGAL reads.
PlyHeader check_ply_header(const std::string& path) {
  static const std::set<std::string> scalars = {"char",  "int8",   "uchar", "uint8",   "short",  "int16",
                                                "ushort", "uint16", "int",   "int32",   "uint",   "uint32",
                                                "float", "float32", "double", "float64"};
  static const std::set<std::string> list_sizes = {"uchar", "uint8", "char", "int8", "ushort", "uint16",
                                                   "short", "int16", "uint", "uint32", "int",   "int32"};
  std::ifstream in(path, std::ios::binary);
  const std::uintmax_t bytes = file_bytes(path);
  PlyHeader header;
  std::string line, element, format;
  bool any_element = false;
  long long items = 0;
  int properties = 0;  // those CGAL reads (it skips unknown types silently)
  int element_line = 0;
  std::map<std::string, bool> seen;  // the property names of this element
  auto fail = [&](int number, const std::string& why) {
    throw InputError("ply-syntax", path, path + " line " + std::to_string(number) + ": " + why + " [ply-syntax]");
  };
  // CGAL reads an element's items property by property: an element without a
  // property it reads consumes nothing, so a large count loops (and a vertex
  // element grows its points) until memory runs out. Found by ply_ascii.
  auto end_element = [&] {
    if (!any_element || items == 0) return;
    if (properties == 0)
      fail(element_line, "element " + element + " claims " + std::to_string(items) + " items but has no readable property");
    const long long min_bytes = format == "ascii" ? 2LL * properties : properties;
    require_count_fits(items, min_bytes, bytes, path, path + " line " + std::to_string(element_line), element + " items");
  };
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream ls(line);
    std::string keyword;
    ls >> keyword;
    // The walk of the lists below reads the body as the header says: a
    // header without its format would be read one way here and another by
    // CGAL (an OOM found by ply_ascii).
    if (number == 1 && keyword != "ply") fail(number, "the first line must be 'ply'");
    if (keyword == "format") {
      ls >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        fail(number, "unknown format '" + format + "' (ascii, binary_little_endian or binary_big_endian)");
      header.format = format == "binary_little_endian" ? 1 : format == "binary_big_endian" ? 2 : 0;
    }
    if ((keyword == "element" || keyword == "property") && format.empty())
      fail(number, (keyword == "element" ? "an " : "a ") + keyword + " before the format line");
    if (keyword == "end_header") {
      end_element();
      header.body = in.tellg();
      return header;
    }
    if (keyword == "element") {
      end_element();
      any_element = true;
      element.clear();
      items = 0;
      properties = 0;
      element_line = number;
      ls >> element >> items;  // CGAL reads the count as std::size_t: "-9" would wrap around
      if (items < 0) fail(number, "element " + element + " has a negative count");
      seen.clear();
      header.elements.push_back({element, items, number, {}});
    }
    if (keyword != "property") continue;
    if (!any_element) fail(number, "a property before any element");
    std::string type, name;
    ls >> type >> name;
    if (type == "list") {  // property list SIZE_TYPE INDEX_TYPE NAME
      const std::string size_type = name;
      std::string index_type;
      ls >> index_type >> name;
      if (list_sizes.count(size_type) && scalars.count(index_type)) {
        ++properties;
        header.elements.back().properties.push_back({name, index_type, size_type});
      }
    } else if (scalars.count(type)) {
      ++properties;
      header.elements.back().properties.push_back({name, type, ""});
    }
    // CGAL finds a property by name and type but reads the first of that
    // name, cast to the type: a repeated name of another type is a null
    // property (UB in PLY_element::assign, found by ply_ascii).
    if (seen[name]) fail(number, "element " + element + " has a second property named '" + name + "'");
    seen[name] = true;
    const bool vertex = element == "vertex" || element == "vertices";
    if (vertex && (name == "x" || name == "y" || name == "z") &&
        !(type == "float" || type == "float32" || type == "double" || type == "float64"))
      fail(number, "vertex coordinate " + name + " has type " + type + "; it must be float or double");
    if (element == "halfedge" && (name == "source" || name == "target") && !(type == "uint" || type == "uint32"))
      fail(number, "halfedge " + name + " has type " + type + "; it must be uint");
  }
  // CGAL then reads the elements from the end of the file (found by ply_ascii).
  throw InputError("ply-syntax", path, path + ": the header has no end_header line [ply-syntax]");
}

// CGAL 5.5 sizes a list's buffer from the length it reads in the body before
// it reads one entry: a length of about 2^31 in a 300-byte file allocated
// gigabytes (found by ply_ascii and ply_binary; tests/fuzz_readers/findings/
// ply_*/list-length-*). The body is walked here with CGAL's own number reader
// (so every length is the one CGAL will see) up to where CGAL would stop, and
// a list longer than the bytes left could hold is refused. Lengths of 8 or 16
// bits cannot cost more than half a megabyte, so only files with a 32-bit
// length are walked.
void check_ply_lists(const std::string& path, const PlyHeader& header) {
  using CGAL::IO::internal::PLY_read_typed_number;
  bool wide = false;
  for (const PlyElement& e : header.elements)
    for (const PlyProperty& p : e.properties)
      wide = wide || p.size_type == "int" || p.size_type == "int32" || p.size_type == "uint" || p.size_type == "uint32";
  const std::uintmax_t bytes = file_bytes(path);
  if (!wide || bytes == 0) return;
  std::ifstream in(path, std::ios::binary);
  in.seekg(header.body);
  auto read = [&](const std::string& type) {
    long double value = 0;
    with_ply_type(type, [&](auto t) {
      using T = decltype(t);
      value = static_cast<long double>(PLY_read_typed_number<T>("", header.format).template read<T>(in));
    });
    return value;
  };
  for (const PlyElement& e : header.elements)
    for (long long item = 0; item < e.items; ++item)
      for (const PlyProperty& p : e.properties) {
        // The message is built only when the walk refuses: this loop reads every value of the body.
        auto refuse = [&](const std::string& why) {
          throw InputError("ply-list-length", e.name + ":" + std::to_string(item),
                           path + " line " + std::to_string(e.line) + ": element " + e.name + " item " +
                               std::to_string(item) + (p.size_type.empty() ? ", property " : ", list ") + p.name +
                               why + " [ply-list-length]");
        };
        // CGAL reads on after a value it cannot read, and sizes the next list
        // from whatever it then holds (OOM found by ply_ascii): a body the
        // walk cannot read is refused.
        constexpr const char* unreadable = ": the body cannot be read there (malformed or cut short)";
        if (p.size_type.empty()) {
          read(p.type);
          if (in.fail()) refuse(unreadable);
          continue;
        }
        const long double length = read(p.size_type);
        // CGAL would size the list from a failed read (0, a clamped or an unset value).
        if (in.fail()) refuse(": its length is missing or unreadable");
        // tellg fails (and sets failbit) on a stream at its end, which would
        // end this walk where CGAL reads on (an OOM found by ply_ascii).
        const std::ios::iostate state = in.rdstate();
        in.clear();
        const std::streamoff here = in.tellg();
        in.clear(state);
        const std::uintmax_t at = here < 0 ? bytes : static_cast<std::uintmax_t>(here);
        const std::uintmax_t left = bytes > at ? bytes - at : 0;
        std::uintmax_t entry_bytes = 1;  // an ASCII entry is one character at least
        if (header.format != 0) with_ply_type(p.type, [&](auto t) { entry_bytes = sizeof(t); });
        if (length < 0 || length > static_cast<long double>(left / entry_bytes))
          refuse(" claims " + std::to_string(static_cast<long long>(length)) + " entries, but the " +
                 std::to_string(left) + " bytes left hold at most " + std::to_string(left / entry_bytes));
        for (long long k = 0; k < static_cast<long long>(length) && !in.fail(); ++k) read(p.type);
        if (in.fail()) refuse(unreadable);
      }
}

}  // namespace

TriangleSoup read_triangle_soup(const std::string& path) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError("file-readable", path, "cannot open " + path);
    if (probe.peek() == std::ifstream::traits_type::eof())
      throw InputError("file-empty", path, path + ": the file is empty");
  }
  if (has_extension(path, ".off")) {
    std::ifstream in(path, std::ios::binary);
    TriangleSoup soup = OffParser(in, path).parse();
    if (soup.triangles.empty()) throw InputError("surface-readable", path, path + ": holds no triangle");
    return soup;
  }
  if (has_extension(path, ".ply")) check_ply_lists(path, check_ply_header(path));
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    throw InputError("surface-readable", path, path + ": cannot parse the surface (" + std::string(e.what()) + ")");
  }
  if (!ok)
    throw InputError("surface-readable", path,
                     path + ": cannot parse the surface (truncated, malformed, or not OFF/OBJ/STL/PLY)");
  TriangleSoup soup;
  soup.points.reserve(points.size());
  for (const auto& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& poly = polygons[f];
    if (poly.size() < 3)
      throw InputError("surface-face", path, path + ": face " + std::to_string(f) + " has " +
                                                 std::to_string(poly.size()) + " vertices; a face needs at least 3");
    for (std::size_t v : poly)
      if (v >= points.size())
        throw InputError("index-range", path, path + ": face " + std::to_string(f) + " uses vertex " + std::to_string(v) +
                                                  ", but there are " + std::to_string(points.size()) + " vertices");
    if (poly.size() > 3) ++soup.fan_triangulated_polygons;
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
      soup.triangles.push_back({static_cast<int>(poly[0]), static_cast<int>(poly[i]), static_cast<int>(poly[i + 1])});
  }
  if (soup.triangles.empty()) throw InputError("surface-readable", path, path + ": holds no triangle");
  return soup;
}

}  // namespace delpsc
