#include "psc/incidence.h"

#include <algorithm>
#include <map>
#include <set>

#include "psc/edge_key.h"

namespace delpsc {
namespace {

std::vector<int> sorted_unique(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

Incidences derive_incidences(const Psc& psc) {
  const int nc = static_cast<int>(psc.curves.size());
  const int np = static_cast<int>(psc.patches.size());
  const int nv = static_cast<int>(psc.volumes.size());
  const int nk = static_cast<int>(psc.corners.size());
  Incidences inc;
  inc.curve_corners.assign(nc, {-1, -1});
  inc.patch_curves.resize(np);
  inc.patch_touching_curves.resize(np);
  inc.patch_corners.resize(np);
  inc.volume_patches.resize(nv);
  inc.corner_curves.resize(nk);
  inc.corner_patches.resize(nk);
  inc.corner_volumes.resize(nk);
  inc.curve_patches.resize(nc);

  std::map<int, int> corner_of_vertex;
  for (int k = 0; k < nk; ++k) corner_of_vertex.emplace(psc.corners[k], k);

  std::map<std::uint64_t, int> curve_of_edge;
  for (int c = 0; c < nc; ++c) {
    const Curve& curve = psc.curves[c];
    const int n = static_cast<int>(curve.vertices.size());
    for (int i = 0; i < curve.edge_count(); ++i)
      curve_of_edge.emplace(edge_key(curve.vertices[i], curve.vertices[(i + 1) % n]), c);
    if (!curve.closed && n > 0) {
      for (int end = 0; end < 2; ++end) {
        auto it = corner_of_vertex.find(end == 0 ? curve.vertices.front() : curve.vertices.back());
        if (it == corner_of_vertex.end()) continue;
        inc.curve_corners[c][end] = it->second;
        inc.corner_curves[it->second].push_back(c);
      }
    }
  }

  for (int p = 0; p < np; ++p) {
    const Patch& patch = psc.patches[p];
    std::map<std::uint64_t, int> uses;
    std::set<int> vertices;
    for (const auto& t : patch.triangles)
      for (int i = 0; i < 3; ++i) {
        ++uses[edge_key(t[i], t[(i + 1) % 3])];
        vertices.insert(t[i]);
      }
    for (const auto& [key, count] : uses) {
      auto it = curve_of_edge.find(key);
      if (it == curve_of_edge.end()) continue;
      inc.patch_touching_curves[p].push_back(it->second);
      inc.curve_patches[it->second].push_back(p);
      if (count == 1) inc.patch_curves[p].push_back(it->second);
    }
    for (int v : vertices) {
      auto it = corner_of_vertex.find(v);
      if (it == corner_of_vertex.end()) continue;
      inc.patch_corners[p].push_back(it->second);
      inc.corner_patches[it->second].push_back(p);
      for (int vol : patch.volumes)
        if (vol >= 0) inc.corner_volumes[it->second].push_back(vol);
    }
    for (int vol : patch.volumes)
      if (vol >= 0 && vol < nv) inc.volume_patches[vol].push_back(p);
  }

  for (auto* lists : {&inc.patch_curves, &inc.patch_touching_curves, &inc.patch_corners,
                      &inc.volume_patches, &inc.corner_curves, &inc.corner_patches,
                      &inc.corner_volumes, &inc.curve_patches})
    for (auto& l : *lists) l = sorted_unique(std::move(l));
  return inc;
}

}  // namespace delpsc
