#include "delpsc_cases.h"

#include <stdexcept>

#include "mesher/delpsc_mesher.h"
#include "psc/psc_json.h"

namespace delpsc::testing {

Case delpsc_case(const std::string& name, double lambda_rel) {
  Case c;
  c.psc = read_psc_json(std::string(DELPSC_FIXTURES) + "/generated/" + name + ".psc.json");
  MeshParameters params;
  params.criteria.lambda_rel = lambda_rel;
  auto result = mesh_psc(c.psc, params);
  if (result.status != MeshStatus::Ok) throw std::runtime_error(name + ": " + result.message);
  c.mesh = std::move(result.mesh);
  return c;
}

int vertex_of_dimension(const StratifiedMesh& m, int d) {
  auto used = [&](int v) {
    if (d == 1)
      for (const auto& e : m.edges)
        for (int w : e.v) if (w == v) return true;
    if (d == 2)
      for (const auto& t : m.triangles)
        for (int w : t.v) if (w == v) return true;
    if (d == 3)
      for (const auto& t : m.tets)
        for (int w : t.v) if (w == v) return true;
    return d == 0;
  };
  for (size_t v = 0; v < m.points.size(); ++v)
    if (m.point_dimension[v] == d && used(static_cast<int>(v))) return static_cast<int>(v);
  return -1;
}

}  // namespace delpsc::testing
