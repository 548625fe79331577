// Check `topology`: for every element and for the whole complex, the Z/2
// Betti numbers and Euler characteristic of the mesh equal the input's
// (`expected` when the file gives it, else computed from the input geometry
// by the same code); surfaces also compare orientability and boundary loops
// per component; and the incidences read off the mesh equal the PSC's.
#include <algorithm>
#include <map>
#include <numeric>

#include "verify/context.h"
#include "verify/homology.h"
#include "verify/mesh_predicates.h"
#include "verify/simplices.h"
#include "verify/surface_topology.h"

namespace delpsc {
namespace {

std::string betti_text(const std::vector<int>& b) { return simplex_text(b); }

// Pads with zeros so (1,0) and (1,0,0) compare equal.
std::vector<int> padded(std::vector<int> b, size_t n) {
  b.resize(std::max(b.size(), n), 0);
  return b;
}

bool same_betti(const std::vector<int>& a, const std::vector<int>& b) {
  const size_t n = std::max(a.size(), b.size());
  return padded(a, n) == padded(b, n);
}

// Input volume's Betti numbers from its boundary surfaces, by duality in R^3:
// each outer boundary component starts a component, each other one is a
// cavity (b2), and b1 is the total genus.
std::vector<int> volume_betti_from_boundary(const Psc& psc, const Incidences& inc, int vol) {
  std::vector<std::array<int, 3>> tris;
  for (int p : inc.volume_patches[vol]) {
    const auto& sides = psc.patches[p].volumes;
    if (sides[0] == sides[1]) continue;
    for (auto t : psc.patches[p].triangles) {
      // Orient away from the volume: the front side is where the normal points.
      if (sides[0] == vol) std::swap(t[1], t[2]);
      tris.push_back(t);
    }
  }
  const auto comps = analyze_surface(tris);
  // Signed volume per component (exact sign), to tell outer boundaries from cavities.
  std::vector<std::pair<std::array<int, 1>, int>> vuses;
  for (size_t i = 0; i < tris.size(); ++i)
    for (int v : tris[i]) vuses.push_back({{v}, static_cast<int>(i)});
  const auto vg = group_keys(vuses);
  UnionFind uf(static_cast<int>(tris.size()));
  for (const auto& o : vg.owners)
    for (size_t i = 1; i < o.size(); ++i) uf.unite(o[0], o[i]);
  std::map<int, std::vector<std::array<int, 3>>> per_root;
  for (size_t i = 0; i < tris.size(); ++i) per_root[uf.find(static_cast<int>(i))].push_back(tris[i]);
  int outer = 0;
  for (const auto& [root, component] : per_root) outer += enclosed_volume_sign(psc.vertices, component) > 0;
  int genus = 0;
  for (const auto& c : comps) genus += (2 - c.euler) / 2;
  const int k = static_cast<int>(comps.size());
  return {outer, genus, k - outer, 0};
}

struct SurfaceSummary {
  std::vector<std::array<int, 3>> per_component;  // (euler, orientable, boundary loops), sorted
  bool orientable = true;
  int loops = 0;
};

SurfaceSummary summarize(const std::vector<SurfaceComponent>& comps) {
  SurfaceSummary s;
  for (const auto& c : comps) {
    s.per_component.push_back({c.euler, c.orientable && c.manifold ? 1 : 0, c.boundary_loops});
    s.orientable = s.orientable && c.orientable && c.manifold;
    s.loops += c.boundary_loops;
  }
  std::sort(s.per_component.begin(), s.per_component.end());
  return s;
}

nlohmann::json betti_json(const std::vector<int>& b) { return nlohmann::json(b); }

}  // namespace

CheckResult check_topology(const VerifyContext& ctx) {
  CheckResult r;
  const auto& psc = ctx.psc;
  const auto& m = ctx.mesh;
  const Expected* expected = psc.expected ? &*psc.expected : nullptr;
  auto mismatch = [&](const std::string& kind, const std::string& element, const std::string& what,
                      const std::string& mesh_value, const std::string& input_value) {
    add_finding(r, ctx, kind, element, {},
                "the mesh of " + element + " has " + what + " " + mesh_value + ", the input " + input_value);
  };
  nlohmann::json table = nlohmann::json::array();
  int elements_failing = 0;

  // Curves.
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    const std::string name = curve_name(static_cast<int>(c));
    const int before = r.total_findings;
    std::vector<std::array<int, 2>> s;
    for (int e : ctx.curve_edges[c])
      if (m.edges[e].v[0] != m.edges[e].v[1]) s.push_back(m.edges[e].v);
    const auto mb = closure({}, std::move(s), {}, {}).z2_betti_numbers();
    const auto cc = ctx.inc.curve_corners[c];
    bool closed = psc.curves[c].closed || cc[0] == cc[1];
    if (expected && c < expected->curves.size() && expected->curves[c].closed) closed = *expected->curves[c].closed;
    std::vector<int> ib = closed ? std::vector<int>{1, 1} : std::vector<int>{1, 0};
    if (expected && c < expected->curves.size() && expected->curves[c].betti) ib = *expected->curves[c].betti;
    if (!same_betti(mb, ib)) mismatch("betti-mismatch", name, "Betti numbers", betti_text(mb), betti_text(ib));
    table.push_back({{"element", name}, {"mesh_betti", betti_json(mb)}, {"input_betti", betti_json(ib)}});
    if (r.total_findings > before) ++elements_failing;
  }

  // Patches.
  for (size_t p = 0; p < psc.patches.size(); ++p) {
    const std::string name = patch_name(static_cast<int>(p));
    const int before = r.total_findings;
    std::vector<std::array<int, 3>> tris;
    for (int t : ctx.patch_triangles[p]) tris.push_back(sorted_key(m.triangles[t].v));
    std::sort(tris.begin(), tris.end());
    tris.erase(std::unique(tris.begin(), tris.end()), tris.end());
    std::vector<std::array<int, 3>> oriented;  // the mesh's own orientation, for orientability
    for (int t : ctx.patch_triangles[p]) oriented.push_back(m.triangles[t].v);
    // One copy of each triangle, in the mesh's own orientation (for orientability).
    std::vector<std::pair<std::array<int, 3>, int>> keyed;
    for (size_t i = 0; i < oriented.size(); ++i) keyed.push_back({sorted_key(oriented[i]), static_cast<int>(i)});
    const auto kg = group_keys(keyed);
    std::vector<std::array<int, 3>> unique_oriented;
    for (const auto& owners : kg.owners) unique_oriented.push_back(oriented[owners[0]]);
    const SimplicialComplex mesh_complex = closure({}, {}, tris, {});
    const auto mb = mesh_complex.z2_betti_numbers();
    const long long mchi = mesh_complex.euler_characteristic();
    const auto ms = summarize(analyze_surface(unique_oriented));

    const auto& in_tris = psc.patches[p].triangles;
    const SimplicialComplex input_complex = closure({}, {}, in_tris, {});
    std::vector<int> ib = input_complex.z2_betti_numbers();
    long long ichi = input_complex.euler_characteristic();
    const auto is = summarize(analyze_surface(in_tris));
    bool iorient = is.orientable;
    int iloops = is.loops;
    const ExpectedElement* ex = expected && p < expected->patches.size() ? &expected->patches[p] : nullptr;
    if (ex && ex->betti) {
      ib = *ex->betti;
      ichi = 0;
      for (size_t i = 0; i < ib.size(); ++i) ichi += (i % 2 ? -1 : 1) * ib[i];
    }
    if (ex && ex->orientable) iorient = *ex->orientable;
    if (ex && ex->boundary_loops) iloops = *ex->boundary_loops;
    if (!same_betti(mb, ib)) mismatch("betti-mismatch", name, "Betti numbers", betti_text(mb), betti_text(ib));
    if (mchi != ichi) mismatch("euler-mismatch", name, "Euler characteristic", std::to_string(mchi), std::to_string(ichi));
    if (ms.orientable != iorient)
      mismatch("orientability-mismatch", name, "orientable =", ms.orientable ? "true" : "false", iorient ? "true" : "false");
    if (ms.loops != iloops)
      mismatch("boundary-loops-mismatch", name, "boundary loops", std::to_string(ms.loops), std::to_string(iloops));
    // Per component, when the input's components are known from its geometry.
    // Per component, also when `expected` gives the totals: the input's components are its triangles'.
    if (same_betti(mb, ib) && ms.per_component != is.per_component)
      mismatch("component-mismatch", name, "components (euler, orientable, loops) differing from", "the input's", "");
    table.push_back({{"element", name}, {"mesh_betti", betti_json(mb)}, {"input_betti", betti_json(ib)},
                     {"mesh_euler", mchi}, {"input_euler", ichi}, {"mesh_orientable", ms.orientable},
                     {"input_orientable", iorient}, {"mesh_boundary_loops", ms.loops}, {"input_boundary_loops", iloops}});
    if (r.total_findings > before) ++elements_failing;
  }

  // Volumes (kept: the whole complex is often one of them, whose Betti numbers are then known).
  std::vector<std::pair<SimplicialComplex, std::vector<int>>> volume_homology;
  for (size_t v = 0; v < psc.volumes.size(); ++v) {
    const std::string name = volume_name(static_cast<int>(v));
    const int before = r.total_findings;
    std::vector<std::array<int, 4>> s;
    for (int t : ctx.volume_tets[v]) {
      const auto k = sorted_key(m.tets[t].v);
      if (std::adjacent_find(k.begin(), k.end()) == k.end()) s.push_back(k);
    }
    SimplicialComplex vc = closure({}, {}, {}, std::move(s));
    const auto mb = vc.z2_betti_numbers();
    volume_homology.push_back({std::move(vc), mb});
    std::vector<int> ib = volume_betti_from_boundary(psc, ctx.inc, static_cast<int>(v));
    if (expected && v < expected->volumes.size() && expected->volumes[v].betti) ib = *expected->volumes[v].betti;
    if (!same_betti(mb, ib)) mismatch("betti-mismatch", name, "Betti numbers", betti_text(mb), betti_text(ib));
    table.push_back({{"element", name}, {"mesh_betti", betti_json(mb)}, {"input_betti", betti_json(ib)}});
    if (r.total_findings > before) ++elements_failing;
  }

  // The whole complex |D|.
  {
    std::vector<std::array<int, 1>> s0;
    std::vector<std::array<int, 2>> s1;
    std::vector<std::array<int, 3>> s2;
    std::vector<std::array<int, 4>> s3;
    for (const auto& c : m.corners) s0.push_back({c.vertex});
    for (const auto& e : m.edges)
      if (e.curve >= 0 && e.v[0] != e.v[1]) s1.push_back(e.v);
    for (const auto& t : m.triangles) {
      const auto k = sorted_key(t.v);
      if (t.patch >= 0 && k[0] != k[1] && k[1] != k[2]) s2.push_back(k);
    }
    for (const auto& t : m.tets) {
      const auto k = sorted_key(t.v);
      if (t.volume >= 0 && std::adjacent_find(k.begin(), k.end()) == k.end()) s3.push_back(k);
    }
    const SimplicialComplex whole = closure(std::move(s0), std::move(s1), std::move(s2), std::move(s3));
    const auto same = std::find_if(volume_homology.begin(), volume_homology.end(),
                                   [&](const auto& vh) { return vh.first == whole; });
    const auto mb = same != volume_homology.end() ? same->second : whole.z2_betti_numbers();
    const long long mchi = whole.euler_characteristic();
    volume_homology.clear();
    // Input: its corners, curves and patches; a volume adds its interior,
    // which changes chi by -chi(V) = -chi(bd V)/2 and joins its boundary's components.
    std::vector<std::vector<int>> in;
    for (int k : psc.corners) in.push_back({k});
    for (const auto& c : psc.curves) {
      const int n = static_cast<int>(c.vertices.size());
      for (int i = 0; i < c.edge_count(); ++i) in.push_back({c.vertices[i], c.vertices[(i + 1) % n]});
      if (n == 1) in.push_back({c.vertices[0]});
    }
    for (const auto& p : psc.patches)
      for (const auto& t : p.triangles) in.push_back({t[0], t[1], t[2]});
    const SimplicialComplex input_whole = closure(in);
    std::vector<int> ib = input_whole.z2_betti_numbers();
    long long ichi = input_whole.euler_characteristic();
    for (size_t v = 0; v < psc.volumes.size(); ++v) {
      const auto vb = volume_betti_from_boundary(psc, ctx.inc, static_cast<int>(v));
      // chi(V) = chi(bd V)/2, so filling V adds chi(V) - chi(bd V) = -chi(V).
      ichi -= vb[0] - vb[1] + vb[2];
    }
    bool full_betti = psc.volumes.empty();
    if (expected && expected->complex_betti) {
      ib = *expected->complex_betti;
      ichi = 0;
      for (size_t i = 0; i < ib.size(); ++i) ichi += (i % 2 ? -1 : 1) * ib[i];
      full_betti = true;
    }
    if (full_betti) {
      if (!same_betti(mb, ib)) mismatch("betti-mismatch", "complex", "Betti numbers", betti_text(mb), betti_text(ib));
    } else {
      // b0 of |D|: a volume joins the surfaces that bound it.
      UnionFind uf(static_cast<int>(psc.vertices.size()));
      std::vector<char> used(psc.vertices.size(), 0);
      for (const auto& simplex : in) {
        for (int v : simplex) used[v] = 1;
        for (size_t i = 1; i < simplex.size(); ++i) uf.unite(simplex[0], simplex[i]);
      }
      for (size_t v = 0; v < psc.volumes.size(); ++v) {
        int first = -1;
        for (int p : ctx.inc.volume_patches[v])
          for (const auto& t : psc.patches[p].triangles) {
            if (first < 0) first = t[0];
            uf.unite(first, t[0]);
            break;
          }
      }
      int components = 0;
      for (size_t v = 0; v < psc.vertices.size(); ++v) components += used[v] && uf.find(static_cast<int>(v)) == static_cast<int>(v);
      if (!ib.empty()) ib[0] = components;
      const int mb0 = mb.empty() ? 0 : mb[0], ib0 = ib.empty() ? 0 : ib[0];
      if (mb0 != ib0) mismatch("betti-mismatch", "complex", "b0", std::to_string(mb0), std::to_string(ib0));
      r.notes.push_back("whole complex: only b0 and the Euler characteristic are compared (the input's volumes are not "
                        "tetrahedralized and the file gives no expected complex_betti)");
    }
    if (mchi != ichi) mismatch("euler-mismatch", "complex", "Euler characteristic", std::to_string(mchi), std::to_string(ichi));
    table.push_back({{"element", "complex"}, {"mesh_betti", betti_json(mb)}, {"input_betti", betti_json(ib)},
                     {"mesh_euler", mchi}, {"input_euler", ichi}});
  }

  // Incidences read off the mesh.
  int incidence_mismatches = 0;
  auto incidence = [&](const std::string& element, const std::string& what, std::vector<int> mesh_side,
                       std::vector<int> input_side) {
    std::sort(mesh_side.begin(), mesh_side.end());
    mesh_side.erase(std::unique(mesh_side.begin(), mesh_side.end()), mesh_side.end());
    std::sort(input_side.begin(), input_side.end());
    input_side.erase(std::unique(input_side.begin(), input_side.end()), input_side.end());
    if (mesh_side != input_side) {
      ++incidence_mismatches;
      add_finding(r, ctx, "incidence-mismatch", element, {},
                  "in the mesh " + element + " has the " + what + " " + simplex_text(mesh_side) + ", in the input " +
                      simplex_text(input_side));
    }
  };
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    std::vector<int> mesh_corners, input_corners;
    std::vector<int> verts;
    for (int e : ctx.curve_edges[c]) verts.insert(verts.end(), m.edges[e].v.begin(), m.edges[e].v.end());
    std::sort(verts.begin(), verts.end());
    for (size_t k = 0; k < psc.corners.size(); ++k)
      if (ctx.corner_vertex[k] >= 0 && std::binary_search(verts.begin(), verts.end(), ctx.corner_vertex[k]))
        mesh_corners.push_back(static_cast<int>(k));
    for (int k : ctx.inc.curve_corners[c])
      if (k >= 0) input_corners.push_back(k);
    incidence(curve_name(static_cast<int>(c)), "corners", mesh_corners, input_corners);
  }
  for (size_t p = 0; p < psc.patches.size(); ++p) {
    // Curves whose mesh edges lie on the patch mesh's boundary.
    std::vector<std::array<int, 2>> faces;
    std::vector<std::array<int, 3>> tris;
    for (int t : ctx.patch_triangles[p]) tris.push_back(sorted_key(m.triangles[t].v));
    std::sort(tris.begin(), tris.end());
    tris.erase(std::unique(tris.begin(), tris.end()), tris.end());
    for (const auto& t : tris)
      for (int j = 0; j < 3; ++j) faces.push_back(edge_key(t[j], t[(j + 1) % 3]));
    std::sort(faces.begin(), faces.end());
    std::vector<std::array<int, 2>> bd;
    for (size_t a = 0; a < faces.size();) {
      size_t b = a;
      while (b < faces.size() && faces[b] == faces[a]) ++b;
      if ((b - a) % 2) bd.push_back(faces[a]);
      a = b;
    }
    std::vector<int> mesh_curves;
    for (size_t c = 0; c < psc.curves.size(); ++c)
      for (int e : ctx.curve_edges[c])
        if (std::binary_search(bd.begin(), bd.end(), edge_key(m.edges[e].v[0], m.edges[e].v[1]))) {
          mesh_curves.push_back(static_cast<int>(c));
          break;
        }
    incidence(patch_name(static_cast<int>(p)), "curves", mesh_curves, ctx.inc.patch_curves[p]);
    // Corners of the patch must be vertices of its mesh.
    std::vector<int> verts;
    for (const auto& t : tris) verts.insert(verts.end(), t.begin(), t.end());
    std::sort(verts.begin(), verts.end());
    std::vector<int> mesh_corners;
    for (size_t k = 0; k < psc.corners.size(); ++k)
      if (ctx.corner_vertex[k] >= 0 && std::binary_search(verts.begin(), verts.end(), ctx.corner_vertex[k]))
        mesh_corners.push_back(static_cast<int>(k));
    incidence(patch_name(static_cast<int>(p)), "corners", mesh_corners, ctx.inc.patch_corners[p]);
  }
  for (size_t v = 0; v < psc.volumes.size(); ++v) {
    std::vector<std::array<int, 3>> faces;
    std::vector<std::array<int, 4>> tets;
    for (int t : ctx.volume_tets[v]) tets.push_back(sorted_key(m.tets[t].v));
    std::sort(tets.begin(), tets.end());
    tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
    for (const auto& k : tets)
      for (int j = 0; j < 4; ++j) faces.push_back(sorted_key(std::array<int, 3>{k[(j + 1) % 4], k[(j + 2) % 4], k[(j + 3) % 4]}));
    std::sort(faces.begin(), faces.end());
    std::vector<std::array<int, 3>> bd;
    for (size_t a = 0; a < faces.size();) {
      size_t b = a;
      while (b < faces.size() && faces[b] == faces[a]) ++b;
      if ((b - a) % 2) bd.push_back(faces[a]);
      a = b;
    }
    std::vector<int> mesh_patches, input_patches;
    for (size_t p = 0; p < psc.patches.size(); ++p)
      for (int t : ctx.patch_triangles[p])
        if (std::binary_search(bd.begin(), bd.end(), sorted_key(m.triangles[t].v))) {
          mesh_patches.push_back(static_cast<int>(p));
          break;
        }
    for (int p : ctx.inc.volume_patches[v])
      if (psc.patches[p].volumes[0] != psc.patches[p].volumes[1]) input_patches.push_back(p);
    incidence(volume_name(static_cast<int>(v)), "patches", mesh_patches, input_patches);
  }

  r.figures = {{"elements_failing", static_cast<double>(elements_failing)},
               {"incidence_mismatches", static_cast<double>(incidence_mismatches)}};
  r.details["elements"] = table;
  return r;
}

}  // namespace delpsc
