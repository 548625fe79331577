#include "psc/validate.h"

#include "psc/geometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "psc/crossings.h"
#include "psc/edge_key.h"
#include "psc/errors.h"

namespace delpsc {
namespace {

std::string vname(int v) { return "vertex " + std::to_string(v); }
std::string curve_name(int c) { return element_name(Stratum::Curve, c); }
std::string patch_name(int p) { return element_name(Stratum::Patch, p); }
std::string volume_name(int v) { return element_name(Stratum::Volume, v); }
std::string edge_text(std::uint64_t key) {
  return "edge (" + std::to_string(edge_key_first(key)) + ", " + std::to_string(edge_key_second(key)) + ")";
}

class Collector {
 public:
  Collector(const ValidationOptions& o, ValidationResult& r) : options_(o), result_(r) {}
  void add(const std::string& rule, const std::string& element, const std::string& message) {
    ++result_.total;
    if (static_cast<int>(result_.violations.size()) < options_.max_violations)
      result_.violations.push_back({rule, element, element + ": " + message + " [" + rule + "]"});
  }

 private:
  const ValidationOptions& options_;
  ValidationResult& result_;
};

// Indices in range everywhere; returns false when any is not, so that the
// geometric rules (which read coordinates by index) are skipped.
bool check_indices(const Psc& psc, Collector& out) {
  const int n = static_cast<int>(psc.vertices.size());
  bool ok = true;
  auto in_range = [&](int v) { return v >= 0 && v < n; };
  const std::string of_n = ", but there are " + std::to_string(n) + " vertices";
  for (size_t k = 0; k < psc.corners.size(); ++k)
    if (!in_range(psc.corners[k])) {
      out.add("index-range", element_name(Stratum::Corner, k), "uses vertex " + std::to_string(psc.corners[k]) + of_n);
      ok = false;
    }
  for (size_t c = 0; c < psc.curves.size(); ++c)
    for (size_t i = 0; i < psc.curves[c].vertices.size(); ++i)
      if (!in_range(psc.curves[c].vertices[i])) {
        out.add("index-range", curve_name(c),
                "position " + std::to_string(i) + " uses vertex " + std::to_string(psc.curves[c].vertices[i]) + of_n);
        ok = false;
      }
  const int nvol = static_cast<int>(psc.volumes.size());
  for (size_t p = 0; p < psc.patches.size(); ++p) {
    const Patch& patch = psc.patches[p];
    for (size_t t = 0; t < patch.triangles.size(); ++t)
      for (int v : patch.triangles[t])
        if (!in_range(v)) {
          out.add("index-range", patch_name(p), "triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) + of_n);
          ok = false;
        }
    for (int side = 0; side < 2; ++side)
      if (patch.volumes[side] < -1 || patch.volumes[side] >= nvol) {
        out.add("patch-volume-index", patch_name(p),
                std::string(side ? "back" : "front") + " volume " + std::to_string(patch.volumes[side]) +
                    " does not exist (there are " + std::to_string(nvol) + " volumes; -1 means none)");
        ok = false;
      }
  }
  return ok;
}

// Returns false when some coordinate is not finite (the geometric rules are
// then skipped: they would only repeat the same problem as noise).
bool check_vertices(const Psc& psc, Collector& out) {
  bool ok = true;
  for (size_t i = 0; i < psc.vertices.size(); ++i) {
    const Point3& p = psc.vertices[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      std::ostringstream s;
      s << "has a non-finite coordinate (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
      out.add("vertex-finite", "vertex:" + std::to_string(i), s.str());
      ok = false;
    }
  }
  return ok;
}

void check_corners_and_curves(const Psc& psc, Collector& out) {
  std::map<int, int> corner_of_vertex;
  for (size_t k = 0; k < psc.corners.size(); ++k) {
    auto [it, fresh] = corner_of_vertex.emplace(psc.corners[k], static_cast<int>(k));
    if (!fresh)
      out.add("corner-duplicate", element_name(Stratum::Corner, k),
              "is " + vname(psc.corners[k]) + ", already corner:" + std::to_string(it->second));
  }
  // Which curves pass through each vertex (as interior or endpoint) and each edge.
  std::map<int, std::set<int>> curves_at_vertex;
  std::map<std::uint64_t, int> curve_of_edge;
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    const Curve& curve = psc.curves[c];
    const auto& vs = curve.vertices;
    const int n = static_cast<int>(vs.size());
    const std::string name = curve_name(c);
    if ((!curve.closed && n < 2) || (curve.closed && n < 3)) {
      out.add("curve-too-short", name,
              std::string(curve.closed ? "a closed curve needs at least 3 vertices" : "an open curve needs at least 2 vertices") +
                  ", it has " + std::to_string(n));
      continue;
    }
    const bool loop_through_corner = !curve.closed && vs.front() == vs.back();
    std::map<int, int> seen;
    for (int i = 0; i < n; ++i) {
      if (loop_through_corner && i == n - 1) break;
      auto [it, fresh] = seen.emplace(vs[i], i);
      if (!fresh)
        out.add("curve-repeated-vertex", name,
                "passes " + vname(vs[i]) + " twice (positions " + std::to_string(it->second) + " and " + std::to_string(i) + ")");
    }
    if (!curve.closed) {
      for (int end : {0, n - 1})
        if (!corner_of_vertex.count(vs[end]))
          out.add("curve-endpoint-corner", name,
                  std::string(end == 0 ? "starts" : "ends") + " at " + vname(vs[end]) + ", which is not a corner");
    }
    for (int i = 0; i < n; ++i) {
      const bool endpoint = !curve.closed && (i == 0 || i == n - 1);
      if (!endpoint && corner_of_vertex.count(vs[i]))
        out.add(curve.closed ? "curve-closed-corner" : "curve-interior-corner", name,
                "holds corner:" + std::to_string(corner_of_vertex[vs[i]]) + " (" + vname(vs[i]) + ") at position " +
                    std::to_string(i) + (curve.closed ? "; a closed curve holds no corner" : "; corners may only end a curve"));
      curves_at_vertex[vs[i]].insert(static_cast<int>(c));
    }
    for (int i = 0; i < curve.edge_count(); ++i) {
      const int a = vs[i], b = vs[(i + 1) % n];
      if (a == b || psc.vertices[a] == psc.vertices[b])
        out.add("curve-degenerate-edge", name, "edge " + std::to_string(i) + " joins " + vname(a) + " and " + vname(b) + " at the same point");
      auto [it, fresh] = curve_of_edge.emplace(edge_key(a, b), static_cast<int>(c));
      if (!fresh && it->second != static_cast<int>(c))
        out.add("curves-overlap", name, "shares " + edge_text(edge_key(a, b)) + " with " + curve_name(it->second));
    }
  }
  for (const auto& [v, curves] : curves_at_vertex)
    if (curves.size() > 1 && !corner_of_vertex.count(v)) {
      const int a = *curves.begin(), b = *std::next(curves.begin());
      out.add("curves-meet-at-corners", curve_name(a),
              "meets " + curve_name(b) + " at " + vname(v) + ", which is not a corner");
    }
}

void check_patches(const Psc& psc, const ValidationOptions& options, Collector& out) {
  const double diag = bounding_box(psc.vertices).diagonal();
  const double min_area = options.degenerate_area_rel * diag * diag;

  std::set<std::uint64_t> curve_edges;
  std::set<int> curve_or_corner_vertices(psc.corners.begin(), psc.corners.end());
  for (const Curve& c : psc.curves) {
    const int n = static_cast<int>(c.vertices.size());
    for (int i = 0; i < c.edge_count() && n >= 2; ++i)
      curve_edges.insert(edge_key(c.vertices[i], c.vertices[(i + 1) % n]));
    curve_or_corner_vertices.insert(c.vertices.begin(), c.vertices.end());
  }

  std::map<std::array<int, 3>, std::pair<int, int>> first_use;  // sorted triangle -> (patch, tri)
  std::map<std::uint64_t, std::set<int>> patches_at_edge;
  std::map<std::uint64_t, int> uses_overall;
  std::map<int, std::set<int>> patches_at_vertex;

  for (size_t p = 0; p < psc.patches.size(); ++p) {
    const Patch& patch = psc.patches[p];
    const std::string name = patch_name(p);
    if (patch.triangles.empty()) out.add("patch-empty", name, "has no triangles");
    // Directed uses of each edge within this patch: +1 for a->b with a<b, -1 else.
    std::map<std::uint64_t, std::pair<int, int>> uses;  // key -> (count, signed sum)
    for (size_t t = 0; t < patch.triangles.size(); ++t) {
      const auto& tri = patch.triangles[t];
      const std::string tname = "triangle " + std::to_string(t);
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
        out.add("triangle-distinct-vertices", name, tname + " repeats a vertex: (" + std::to_string(tri[0]) + ", " +
                                                      std::to_string(tri[1]) + ", " + std::to_string(tri[2]) + ")");
        continue;
      }
      const double area = triangle_area(psc.vertices[tri[0]], psc.vertices[tri[1]], psc.vertices[tri[2]]);
      if (!(area > min_area)) {
        std::ostringstream s;
        s << tname << " (" << tri[0] << ", " << tri[1] << ", " << tri[2] << ") is degenerate: area " << area;
        out.add("triangle-degenerate", name, s.str());
      }
      std::array<int, 3> sorted = tri;
      std::sort(sorted.begin(), sorted.end());
      auto [it, fresh] = first_use.emplace(sorted, std::make_pair(static_cast<int>(p), static_cast<int>(t)));
      if (!fresh)
        out.add("triangle-repeated", name, tname + " repeats triangle " + std::to_string(it->second.second) + " of " +
                                               patch_name(it->second.first));
      for (int i = 0; i < 3; ++i) {
        const int a = tri[i], b = tri[(i + 1) % 3];
        auto& u = uses[edge_key(a, b)];
        ++u.first;
        u.second += a < b ? 1 : -1;
        patches_at_edge[edge_key(a, b)].insert(static_cast<int>(p));
        ++uses_overall[edge_key(a, b)];
        patches_at_vertex[a].insert(static_cast<int>(p));
      }
    }
    const bool bounds_volume = patch.volumes[0] >= 0 || patch.volumes[1] >= 0;
    int reported_orientation = 0;
    for (const auto& [key, u] : uses) {
      if (u.first == 1 && !curve_edges.count(key))
        out.add("patch-boundary-on-curve", name, "boundary " + edge_text(key) + " is used by one triangle and lies on no curve");
      if (u.first > 2 && !curve_edges.count(key))
        out.add("patch-manifold", name, edge_text(key) + " is used by " + std::to_string(u.first) +
                                            " of its triangles; a patch is a 2-manifold (make it a curve and split the patch)");
      if (bounds_volume && u.first == 2 && u.second != 0 && reported_orientation++ == 0)
        out.add("patch-orientation", name, "bounds a volume but its triangles are not consistently oriented (at " +
                                               edge_text(key) + ")");
    }
  }

  for (const auto& [key, count] : uses_overall) {
    if (count > 2 && !curve_edges.count(key))
      out.add("nonmanifold-edge-on-curve", "edge", edge_text(key) + " is used by " + std::to_string(count) +
                                                       " triangles but lies on no curve");
    const auto& ps = patches_at_edge[key];
    if (ps.size() > 1 && !curve_edges.count(key))
      out.add("patches-meet-on-curves", patch_name(*ps.begin()),
              "shares " + edge_text(key) + " with " + patch_name(*std::next(ps.begin())) + ", but the edge lies on no curve");
  }
  for (const auto& [v, ps] : patches_at_vertex)
    if (ps.size() > 1 && !curve_or_corner_vertices.count(v))
      out.add("patches-meet-on-curves", patch_name(*ps.begin()),
              "shares " + vname(v) + " with " + patch_name(*std::next(ps.begin())) + ", but the vertex lies on no curve or corner");
}

void check_volumes(const Psc& psc, Collector& out) {
  const int nvol = static_cast<int>(psc.volumes.size());
  // Oriented so that normals point out of the volume: a patch whose back is
  // the volume keeps its orientation, one whose front is the volume flips.
  // Closed means every directed edge is cancelled by its reverse.
  std::vector<std::map<std::uint64_t, int>> balance(nvol);
  std::vector<int> patch_count(nvol, 0);
  for (const Patch& patch : psc.patches) {
    for (int side = 0; side < 2; ++side) {
      const int vol = patch.volumes[side];
      if (vol < 0) continue;
      ++patch_count[vol];
      const int sign = side == 1 ? 1 : -1;
      for (const auto& tri : patch.triangles)
        for (int i = 0; i < 3; ++i) {
          const int a = tri[i], b = tri[(i + 1) % 3];
          balance[vol][edge_key(a, b)] += (a < b ? 1 : -1) * sign;
        }
    }
  }
  for (int v = 0; v < nvol; ++v) {
    if (patch_count[v] == 0) {
      out.add("volume-boundary", volume_name(v), "is named by no patch, so it has no boundary");
      continue;
    }
    int open = 0;
    std::uint64_t first = 0;
    for (const auto& [key, b] : balance[v])
      if (b != 0 && open++ == 0) first = key;
    if (open > 0)
      out.add("volume-boundary-closed", volume_name(v),
              "boundary is not closed: " + std::to_string(open) + " edges are not matched by an opposite one (first: " +
                  edge_text(first) + "); check the patches' [front, back] sides and orientation");
  }
}

void check_crossings(const Psc& psc, const ValidationOptions& options, Collector& out) {
  for (const auto& [a, b] : find_crossing_triangles(psc, options.max_violations))
    out.add("patches-cross", patch_name(a.patch),
            "triangle " + std::to_string(a.triangle) + " crosses triangle " + std::to_string(b.triangle) + " of " +
                patch_name(b.patch));
}

}  // namespace

ValidationResult validate(const Psc& psc, const ValidationOptions& options) {
  ValidationResult result;
  Collector out(options, result);
  if (psc.vertices.empty()) out.add("vertices-present", "file", "the PSC has no vertices");
  if (psc.corners.empty() && psc.curves.empty() && psc.patches.empty())
    out.add("elements-present", "file", "the PSC has no corners, curves or patches");
  const bool finite = check_vertices(psc, out);
  if (!check_indices(psc, out) || !finite) return result;
  check_corners_and_curves(psc, out);
  check_patches(psc, options, out);
  check_volumes(psc, out);
  if (options.check_crossings && result.total == 0) check_crossings(psc, options, out);
  return result;
}

void require_valid(const Psc& psc, const ValidationOptions& options) {
  const ValidationResult r = validate(psc, options);
  if (r.ok()) return;
  std::string message = "invalid PSC" + (psc.name.empty() ? std::string() : " '" + psc.name + "'") + ": " +
                        std::to_string(r.total) + " rule violation" + (r.total > 1 ? "s" : "");
  const size_t shown = std::min<size_t>(r.violations.size(), 10);
  for (size_t i = 0; i < shown; ++i) message += "\n  " + r.violations[i].message;
  if (static_cast<size_t>(r.total) > shown) message += "\n  ... and " + std::to_string(r.total - shown) + " more";
  throw InputError(r.violations.front().rule, r.violations.front().element, message);
}

}  // namespace delpsc
