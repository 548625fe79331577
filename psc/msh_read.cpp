// Gmsh .msh, formats 2.2 and 4.1, ASCII and binary: points, lines,
// triangles and tetrahedra, with the physical group of each element. The
// labels are delpsc's (labels_trusted) when every element's physical group is
// named as delpsc names them ("curve:3" for the group of tag 4 of dimension
// 1); weights and point dimensions come from delpsc's two $NodeData views.
// Sections delpsc does not use are read past and listed in reader_notes.
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "psc/claimed_count.h"
#include "psc/mesh_formats.h"
#include "psc/msh_input.h"
#include "psc/msh_names.h"

namespace delpsc {
namespace {

// Where an element came from: its dimension, its entity and physical tags.
struct Origin {
  int dim;
  long long entity;
  std::vector<long long> physicals;
};

struct MshReader {
  MshReader(std::string bytes, const std::string& file) : in(std::move(bytes), file), path(file) {}
  MshInput in;
  std::string path;
  int major = 0;
  std::map<std::pair<int, long long>, std::string> names;                 // (dim, physical tag) -> name
  std::map<std::pair<int, long long>, std::vector<long long>> entity_phys;  // (dim, entity tag) -> physical tags
  std::unordered_map<long long, int> node_index;
  std::vector<Origin> origins;  // per element group (one per 4.1 block, per 2.2 tag set)
  std::vector<int> corner_origin, edge_origin, tri_origin, tet_origin;
  std::map<std::string, std::vector<double>> views;  // delpsc's $NodeData, per node
  StratifiedMesh mesh;

  void expect_end(const std::string& section) {
    const std::string m = in.mark("$End" + section);
    if (m != "$End" + section) in.fail("section $" + section + " must end with $End" + section + ", got '" + m + "'");
  }
  long long count(long long n, int min_bytes, const std::string& what) {
    if (n < 0) in.fail(what + ": negative count " + std::to_string(n));
    require_count_fits(n, min_bytes, in.bytes(), path, path + " line " + std::to_string(in.line()), what);
    return n;
  }
  int node(long long tag, const std::string& what) {
    const auto it = node_index.find(tag);
    if (it == node_index.end()) in.fail(what + " uses node " + std::to_string(tag) + ", which $Nodes does not define", "msh-node-tag");
    return it->second;
  }

  void read_format();
  void read_physical_names();
  void read_entities();
  void add_node(long long tag, const Point3& p);
  void read_nodes_v4();
  void read_nodes_v2();
  void add_element(int type, int origin, const std::vector<int>& v, const std::string& what);
  void read_elements_v4();
  void read_elements_v2();
  void read_node_data();
  void label_elements();
};

void MshReader::read_format() {
  const std::string version = in.word("the format version");
  if (version.rfind("2.", 0) == 0) major = 2;
  else if (version.rfind("4.1", 0) == 0) major = 4;
  else in.fail("format version " + version + " is not read (delpsc reads 2.2 and 4.1)", "msh-version");
  const long long type = in.ascii_integer("the file type");
  const long long data_size = in.ascii_integer("the data size");
  if (type != 0 && type != 1) in.fail("file type must be 0 (ASCII) or 1 (binary), got " + std::to_string(type));
  if (data_size != 8) in.fail("data size must be 8, got " + std::to_string(data_size));
  if (type == 1) {
    in.skip_line_end();
    in.binary = true;
    if (in.int32("the endianness mark") != 1) in.fail("the binary file is not little-endian (the mark is not 1)", "msh-endianness");
    in.binary = false;
  }
  expect_end("MeshFormat");
  in.binary = type == 1;
}

void MshReader::read_physical_names() {
  const long long n = count(in.ascii_integer("the number of physical names"), 7, "physical names");
  for (long long i = 0; i < n; ++i) {
    const std::string w = "physical name " + std::to_string(i + 1);
    const int dim = static_cast<int>(in.ascii_integer(w + " dimension"));
    const long long tag = in.ascii_integer(w + " tag");
    names[{dim, tag}] = in.quoted(w);
  }
}

void MshReader::read_entities() {
  const bool was_binary = in.binary;
  if (was_binary) in.skip_line_end();
  long long n[4];
  for (auto& c : n) c = count(in.size("the number of entities"), was_binary ? 36 : 10, "entities");
  for (int dim = 0; dim < 4; ++dim)
    for (long long i = 0; i < n[dim]; ++i) {
      const std::string w = "entity " + std::to_string(i + 1) + " of dimension " + std::to_string(dim);
      const long long tag = in.int32(w + " tag");
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) in.real(w + " coordinate");
      const long long np = count(in.size(w + " physical count"), 2, w + " physical tags");
      std::vector<long long>& phys = entity_phys[{dim, tag}];
      for (long long k = 0; k < np; ++k) phys.push_back(in.int32(w + " physical tag"));
      if (dim > 0) {
        const long long nb = count(in.size(w + " boundary count"), 2, w + " boundary tags");
        for (long long k = 0; k < nb; ++k) in.int32(w + " boundary tag");
      }
    }
  expect_end("Entities");
}

void MshReader::add_node(long long tag, const Point3& p) {
  if (!node_index.emplace(tag, static_cast<int>(mesh.points.size())).second)
    in.fail("node " + std::to_string(tag) + " is defined twice", "msh-duplicate-node");
  mesh.points.push_back(p);
}

void MshReader::read_nodes_v4() {
  if (in.binary) in.skip_line_end();
  const int per_node = in.binary ? 32 : 8;
  const long long blocks = count(in.size("the number of node blocks"), in.binary ? 20 : 8, "node blocks");
  const long long total = count(in.size("the number of nodes"), per_node, "nodes");
  in.size("the smallest node tag"), in.size("the largest node tag");
  mesh.points.reserve(static_cast<size_t>(total));
  for (long long b = 0; b < blocks; ++b) {
    const std::string w = "node block " + std::to_string(b + 1);
    const int dim = static_cast<int>(in.int32(w + " entity dimension"));
    in.int32(w + " entity tag");
    const long long parametric = in.int32(w + " parametric flag");
    const long long n = count(in.size(w + " node count"), per_node, w + " nodes");
    std::vector<long long> tags(static_cast<size_t>(n));
    for (auto& t : tags) t = in.size(w + " node tag");
    for (long long t : tags) {
      Point3 p{in.real(w + " x"), in.real(w + " y"), in.real(w + " z")};
      for (int k = 0; k < (parametric ? dim : 0); ++k) in.real(w + " parametric coordinate");
      add_node(t, p);
    }
  }
  if (static_cast<long long>(mesh.points.size()) != total)
    in.fail("the header claims " + std::to_string(total) + " nodes, the blocks hold " + std::to_string(mesh.points.size()),
            "msh-count");
  expect_end("Nodes");
}

void MshReader::read_nodes_v2() {
  const long long n = count(in.ascii_integer("the number of nodes"), in.binary ? 28 : 8, "nodes");
  if (in.binary) in.skip_line_end();
  mesh.points.reserve(static_cast<size_t>(n));
  for (long long i = 0; i < n; ++i) {
    const std::string w = "node record " + std::to_string(i + 1);
    const long long tag = in.int32(w + " tag");
    add_node(tag, {in.real(w + " x"), in.real(w + " y"), in.real(w + " z")});
  }
  expect_end("Nodes");
}

// Nodes of the simplices delpsc reads; 0 for a type it refuses.
int simplex_nodes(int type) {
  switch (type) {
    case 15: return 1;  // point
    case 1: return 2;   // line
    case 2: return 3;   // triangle
    case 4: return 4;   // tetrahedron
    default: return 0;
  }
}

void refuse_type(const MshInput& in, int type, const std::string& what) {
  const bool linear_cell = type == 3 || type == 5 || type == 6 || type == 7;  // quad, hexahedron, prism, pyramid
  if (linear_cell)
    in.fail(what + " has element type " + std::to_string(type) +
                ": delpsc judges simplicial meshes only (points, lines, triangles, tetrahedra)",
            "msh-non-simplicial");
  in.fail(what + " has element type " + std::to_string(type) +
              " (higher order or unknown): delpsc reads types 15, 1, 2 and 4 (linear simplices)",
          "msh-element-type");
}

void MshReader::add_element(int type, int origin, const std::vector<int>& v, const std::string& what) {
  for (size_t i = 0; i < v.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (v[i] == v[j]) in.fail(what + " uses one node twice", "msh-degenerate-element");
  switch (type) {
    case 15: mesh.corners.push_back({v[0], -1}), corner_origin.push_back(origin); break;
    case 1: mesh.edges.push_back({{v[0], v[1]}, -1}), edge_origin.push_back(origin); break;
    case 2: mesh.triangles.push_back({{v[0], v[1], v[2]}, -1}), tri_origin.push_back(origin); break;
    default: mesh.tets.push_back({{v[0], v[1], v[2], v[3]}, -1}), tet_origin.push_back(origin); break;
  }
}

void MshReader::read_elements_v4() {
  if (in.binary) in.skip_line_end();
  const int word = in.binary ? 8 : 2;
  const long long blocks = count(in.size("the number of element blocks"), in.binary ? 20 : 8, "element blocks");
  const long long total = count(in.size("the number of elements"), 2 * word, "elements");
  in.size("the smallest element tag"), in.size("the largest element tag");
  long long read = 0;
  for (long long b = 0; b < blocks; ++b) {
    const std::string w = "element block " + std::to_string(b + 1);
    const int dim = static_cast<int>(in.int32(w + " entity dimension"));
    const long long entity = in.int32(w + " entity tag");
    const int type = static_cast<int>(in.int32(w + " element type"));
    const int k = simplex_nodes(type);
    if (k == 0) refuse_type(in, type, w);
    const long long n = count(in.size(w + " element count"), word * (1 + k), w + " elements");
    const auto it = entity_phys.find({dim, entity});
    origins.push_back({dim, entity, it == entity_phys.end() ? std::vector<long long>{} : it->second});
    std::vector<int> v(static_cast<size_t>(k));
    for (long long i = 0; i < n; ++i) {
      const std::string e = w + " element " + std::to_string(i + 1);
      in.size(e + " tag");
      for (int& x : v) x = node(in.size(e + " node"), e);
      add_element(type, static_cast<int>(origins.size()) - 1, v, e);
    }
    read += n;
  }
  if (read != total)
    in.fail("the header claims " + std::to_string(total) + " elements, the blocks hold " + std::to_string(read), "msh-count");
  expect_end("Elements");
}

void MshReader::read_elements_v2() {
  const long long total = count(in.ascii_integer("the number of elements"), in.binary ? 16 : 8, "elements");
  if (in.binary) in.skip_line_end();
  std::map<std::vector<long long>, int> origin_of;  // (dim, tags...) -> origin
  long long read = 0;
  while (read < total) {
    // Binary: a header (type, count, tags) before each run of one type; ASCII: per element.
    const std::string w = "element " + std::to_string(read + 1);
    long long type = 0, run = 1, ntags = 0;
    if (in.binary) {
      type = in.int32(w + " block type"), run = in.int32(w + " block count"), ntags = in.int32(w + " block tag count");
      if (run < 1 || run > total - read) in.fail(w + ": a block of " + std::to_string(run) + " elements does not fit the header's count");
    }
    for (long long i = 0; i < run; ++i, ++read) {
      const std::string e = "element " + std::to_string(read + 1);
      in.int32(e + " tag");
      if (!in.binary) type = in.ascii_integer(e + " type"), ntags = in.ascii_integer(e + " tag count");
      const int k = simplex_nodes(static_cast<int>(type));
      if (k == 0) refuse_type(in, static_cast<int>(type), e);
      if (ntags < 0 || ntags > 64) in.fail(e + " has " + std::to_string(ntags) + " tags", "msh-tags");
      std::vector<long long> key{k - 1};
      for (long long t = 0; t < ntags; ++t) key.push_back(in.int32(e + " tag value"));
      std::vector<int> v(static_cast<size_t>(k));
      for (int& x : v) x = node(in.int32(e + " node"), e);
      auto [it, fresh] = origin_of.emplace(key, static_cast<int>(origins.size()));
      if (fresh) {
        Origin o{k - 1, key.size() > 2 ? key[2] : 0, {}};
        if (key.size() > 1 && key[1] > 0) o.physicals.push_back(key[1]);  // tag 0: no physical group
        origins.push_back(o);
      }
      add_element(static_cast<int>(type), it->second, v, e);
    }
  }
  expect_end("Elements");
}

void MshReader::read_node_data() {
  const long long nstrings = count(in.ascii_integer("the number of string tags"), 3, "string tags");
  std::string name;
  for (long long i = 0; i < nstrings; ++i) {
    const std::string tag = in.quoted("a string tag");
    if (i == 0) name = tag;  // the view's name
  }
  const bool ours = name == kMshRadiusView || name == kMshDimensionView;
  if (!ours || in.binary) {
    in.skip_section("$EndNodeData");
    mesh.reader_notes.push_back("$NodeData \"" + name + "\": read past, not used");
    return;
  }
  const long long nreals = count(in.ascii_integer("the number of real tags"), 2, "real tags");
  for (long long i = 0; i < nreals; ++i) in.ascii_real("a real tag");
  const long long nints = count(in.ascii_integer("the number of integer tags"), 2, "integer tags");
  if (nints < 3) in.fail("$NodeData \"" + name + "\" needs 3 integer tags (step, components, count)");
  in.ascii_integer("the time step");
  const long long components = in.ascii_integer("the number of components");
  const long long n = count(in.ascii_integer("the number of values"), 4, "node values");
  for (long long i = 3; i < nints; ++i) in.ascii_integer("an integer tag");
  if (components != 1) in.fail("$NodeData \"" + name + "\" must have 1 component");
  std::vector<double> values(mesh.points.size(), 0.0);
  for (long long i = 0; i < n; ++i) {
    const int v = node(in.ascii_integer("a node tag"), "$NodeData \"" + name + "\"");
    values[v] = in.real("$NodeData \"" + name + "\" value");
  }
  if (n != static_cast<long long>(mesh.points.size()))
    in.fail("$NodeData \"" + name + "\" has " + std::to_string(n) + " values for " + std::to_string(mesh.points.size()) +
            " nodes", "msh-count");
  views[name] = std::move(values);
  expect_end("NodeData");
}

// delpsc's labels when every element has one physical group named as
// delpsc names them; else the physical (or entity) tag minus one (-1, no
// element, for a tag below 1), and the checkers assign elements by
// geometry.
void MshReader::label_elements() {
  bool trusted = !origins.empty();
  std::vector<int> label(origins.size());
  for (size_t i = 0; i < origins.size(); ++i) {
    const Origin& o = origins[i];
    const long long tag = o.physicals.size() == 1 ? o.physicals[0] : o.entity;
    label[i] = tag >= 1 ? static_cast<int>(tag - 1) : -1;  // tags are int32: tag - 1 fits; none below 1
    const auto name = names.find({o.dim, tag});
    trusted = trusted && o.physicals.size() == 1 && name != names.end() && name->second == msh_group_name(o.dim, label[i]);
  }
  for (size_t i = 0; i < mesh.corners.size(); ++i) mesh.corners[i].corner = label[corner_origin[i]];
  for (size_t i = 0; i < mesh.edges.size(); ++i) mesh.edges[i].curve = label[edge_origin[i]];
  for (size_t i = 0; i < mesh.triangles.size(); ++i) mesh.triangles[i].patch = label[tri_origin[i]];
  for (size_t i = 0; i < mesh.tets.size(); ++i) mesh.tets[i].volume = label[tet_origin[i]];
  mesh.labels_trusted = trusted;
  const auto radius = views.find(kMshRadiusView), dimension = views.find(kMshDimensionView);
  mesh.has_weights = radius != views.end();
  mesh.weights = mesh.has_weights ? radius->second : std::vector<double>(mesh.points.size(), 0.0);
  mesh.point_dimension.assign(mesh.points.size(), -1);
  if (dimension != views.end())
    for (size_t i = 0; i < mesh.points.size(); ++i) mesh.point_dimension[i] = static_cast<int>(dimension->second[i]);
}

std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError("file-readable", path, "cannot open " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

StratifiedMesh read_msh(const std::string& path) {
  MshReader r(read_bytes(path), path);
  if (r.in.at_end()) r.in.fail("the file is empty");
  if (r.in.mark("$MeshFormat") != "$MeshFormat") r.in.fail("must start with $MeshFormat");
  r.read_format();
  bool nodes = false, elements = false;
  while (!r.in.at_end()) {
    const std::string m = r.in.mark("a section");
    const int line = r.in.line();
    if (m == "$PhysicalNames") r.read_physical_names(), r.expect_end("PhysicalNames");
    else if (m == "$Entities" && r.major == 4) r.read_entities();
    else if (m == "$Nodes" && !nodes) r.major == 4 ? r.read_nodes_v4() : r.read_nodes_v2(), nodes = true;
    else if (m == "$Elements" && nodes && !elements) r.major == 4 ? r.read_elements_v4() : r.read_elements_v2(), elements = true;
    else if (m == "$Elements" || m == "$Nodes") r.in.fail(m + " out of order (one $Nodes, then one $Elements)");
    else if (m == "$NodeData" && nodes) r.read_node_data();
    else if (m.rfind("$End", 0) == 0) r.in.fail("'" + m + "' without its section");
    else {
      r.in.skip_section("$End" + m.substr(1));
      r.mesh.reader_notes.push_back(m + " (line " + std::to_string(line) + "): read past, not used");
    }
  }
  if (!nodes) r.in.fail("has no $Nodes section");
  if (!elements) r.in.fail("has no $Elements section");
  r.label_elements();
  check_mesh_consistency(r.mesh, path);
  return std::move(r.mesh);
}

}  // namespace delpsc
