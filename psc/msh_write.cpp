// Gmsh .msh 4.1 ASCII: one entity per element of the PSC (corner, curve,
// patch, volume), each with a physical group of tag id + 1 named as
// msh_names.h says, so Gmsh and ParaView show the strata and read_msh gives
// the labels back; the weights and point dimensions as two $NodeData views.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>

#include "psc/errors.h"
#include "psc/mesh_formats.h"
#include "psc/msh_names.h"

namespace delpsc {
namespace {

// The elements of one dimension, grouped by entity tag (id + 1; elements
// without an id go to one unlabelled entity after the others).
struct Groups {
  std::map<int, std::vector<int>> members;
  int unlabelled = -1;  // its tag, or -1
};

template <typename Cells, typename Id>
Groups group(const Cells& cells, Id id) {
  Groups g;
  int top = 0;
  for (const auto& c : cells) top = std::max(top, id(c) + 1);
  for (size_t i = 0; i < cells.size(); ++i) {
    const int tag = id(cells[i]) >= 0 ? id(cells[i]) + 1 : top + 1;
    if (tag == top + 1) g.unlabelled = tag;
    g.members[tag].push_back(static_cast<int>(i));
  }
  return g;
}

struct Writer {
  std::FILE* f;
  const StratifiedMesh& mesh;
  std::array<Groups, 4> groups;

  std::string name(int dim, int tag) const {
    const std::string n = msh_group_name(dim, tag - 1);
    return mesh.labels_trusted ? n : "foreign " + n;
  }
  void physical_names() const;
  void entities() const;
  void nodes() const;
  void elements() const;
  void node_view(const char* view, const std::vector<double>& values) const;
};

void Writer::physical_names() const {
  size_t n = 0;
  for (int d = 0; d < 4; ++d) n += groups[d].members.size() - (groups[d].unlabelled > 0);
  std::fprintf(f, "$PhysicalNames\n%zu\n", n);
  for (int d = 0; d < 4; ++d)
    for (const auto& [tag, members] : groups[d].members)
      if (tag != groups[d].unlabelled) std::fprintf(f, "%d %d \"%s\"\n", d, tag, name(d, tag).c_str());
  std::fprintf(f, "$EndPhysicalNames\n");
}

// The vertices of element `i` of dimension d.
std::vector<int> cell_vertices(const StratifiedMesh& m, int d, int i) {
  switch (d) {
    case 0: return {m.corners[i].vertex};
    case 1: return {m.edges[i].v.begin(), m.edges[i].v.end()};
    case 2: return {m.triangles[i].v.begin(), m.triangles[i].v.end()};
    default: return {m.tets[i].v.begin(), m.tets[i].v.end()};
  }
}

void Writer::entities() const {
  std::fprintf(f, "$Entities\n%zu %zu %zu %zu\n", groups[0].members.size(), groups[1].members.size(),
               groups[2].members.size(), groups[3].members.size());
  for (int d = 0; d < 4; ++d)
    for (const auto& [tag, members] : groups[d].members) {
      Point3 lo{}, hi{};
      lo.fill(std::numeric_limits<double>::infinity());
      hi.fill(-std::numeric_limits<double>::infinity());
      for (int i : members)
        for (int v : cell_vertices(mesh, d, i))
          for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], mesh.points[v][k]), hi[k] = std::max(hi[k], mesh.points[v][k]);
      std::fprintf(f, "%d %.17g %.17g %.17g", tag, lo[0], lo[1], lo[2]);
      if (d > 0) std::fprintf(f, " %.17g %.17g %.17g", hi[0], hi[1], hi[2]);
      if (tag == groups[d].unlabelled) std::fprintf(f, " 0");
      else std::fprintf(f, " 1 %d", tag);
      std::fprintf(f, d > 0 ? " 0\n" : "\n");  // no bounding entities listed
    }
  std::fprintf(f, "$EndEntities\n");
}

// One block, on the highest-dimensional entity: Gmsh needs each node on some
// entity, and delpsc's labels live on the elements.
void Writer::nodes() const {
  int dim = 0, tag = 1;
  for (int d = 3; d >= 0; --d)
    if (!groups[d].members.empty()) {
      dim = d, tag = groups[d].members.begin()->first;
      break;
    }
  const size_t n = mesh.points.size();
  std::fprintf(f, "$Nodes\n1 %zu 1 %zu\n%d %d 0 %zu\n", n, n, dim, tag, n);
  for (size_t i = 1; i <= n; ++i) std::fprintf(f, "%zu\n", i);
  for (const Point3& p : mesh.points) std::fprintf(f, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
  std::fprintf(f, "$EndNodes\n");
}

void Writer::elements() const {
  static const int kType[4] = {15, 1, 2, 4};
  size_t blocks = 0, total = 0;
  for (const Groups& g : groups) {
    blocks += g.members.size();
    for (const auto& [tag, members] : g.members) total += members.size();
  }
  std::fprintf(f, "$Elements\n%zu %zu 1 %zu\n", blocks, total, total);
  size_t next = 1;
  for (int d = 0; d < 4; ++d)
    for (const auto& [tag, members] : groups[d].members) {
      std::fprintf(f, "%d %d %d %zu\n", d, tag, kType[d], members.size());
      for (int i : members) {
        std::fprintf(f, "%zu", next++);
        for (int v : cell_vertices(mesh, d, i)) std::fprintf(f, " %d", v + 1);
        std::fprintf(f, "\n");
      }
    }
  std::fprintf(f, "$EndElements\n");
}

void Writer::node_view(const char* view, const std::vector<double>& values) const {
  std::fprintf(f, "$NodeData\n1\n\"%s\"\n1\n0\n3\n0\n1\n%zu\n", view, values.size());
  for (size_t i = 0; i < values.size(); ++i) std::fprintf(f, "%zu %.17g\n", i + 1, values[i]);
  std::fprintf(f, "$EndNodeData\n");
}

}  // namespace

void write_msh(const StratifiedMesh& mesh, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError("output-writable", path, "cannot open " + path + " for writing");
  Writer w{f, mesh, {}};
  w.groups[0] = group(mesh.corners, [](const auto& c) { return c.corner; });
  w.groups[1] = group(mesh.edges, [](const auto& e) { return e.curve; });
  w.groups[2] = group(mesh.triangles, [](const auto& t) { return t.patch; });
  w.groups[3] = group(mesh.tets, [](const auto& t) { return t.volume; });
  std::fprintf(f, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  w.physical_names();
  w.entities();
  w.nodes();
  w.elements();
  if (mesh.has_weights && mesh.weights.size() == mesh.points.size()) w.node_view(kMshRadiusView, mesh.weights);
  if (mesh.point_dimension.size() == mesh.points.size() &&
      std::any_of(mesh.point_dimension.begin(), mesh.point_dimension.end(), [](int d) { return d >= 0; }))
    w.node_view(kMshDimensionView, std::vector<double>(mesh.point_dimension.begin(), mesh.point_dimension.end()));
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw InputError("output-writable", path, "cannot write " + path);
}

}  // namespace delpsc
