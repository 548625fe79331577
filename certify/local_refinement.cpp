#include "certify/local_refinement.h"

#include <algorithm>
#include <string>

#include "mesher/polyline.h"
#include "mesher/size_zones.h"

namespace delpsc {
namespace {

using mesher::distance;
using mesher::zone_lambda;

// The input points of an element named "patch:3" (corner, curve, patch,
// volume: the patches bounding it); none for another name.
std::vector<Point3> element_points(const Psc& psc, const std::string& element) {
  const size_t colon = element.find(':');
  if (colon == std::string::npos) return {};
  const std::string kind = element.substr(0, colon);
  int id = -1;
  try {
    id = std::stoi(element.substr(colon + 1));
  } catch (const std::exception&) {
    return {};
  }
  std::vector<int> ids;
  auto add_patch = [&](const Patch& p) {
    for (const auto& t : p.triangles) ids.insert(ids.end(), t.begin(), t.end());
  };
  if (kind == "corner" && id >= 0 && id < static_cast<int>(psc.corners.size())) ids.push_back(psc.corners[id]);
  if (kind == "curve" && id >= 0 && id < static_cast<int>(psc.curves.size())) ids = psc.curves[id].vertices;
  if (kind == "patch" && id >= 0 && id < static_cast<int>(psc.patches.size())) add_patch(psc.patches[id]);
  if (kind == "volume")
    for (const Patch& p : psc.patches)
      if (p.volumes[0] == id || p.volumes[1] == id) add_patch(p);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<Point3> out;
  for (int v : ids) out.push_back(psc.vertices[v]);
  return out;
}

// The zone covering `points` and kZoneReach local lambdas around them, at
// half the smallest local lambda among them.
SizeZone zone_over(const std::vector<Point3>& points, double lambda, const std::vector<SizeZone>& zones) {
  Point3 lo = points[0], hi = lo;
  double local = lambda;
  for (const Point3& p : points) {
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
    local = std::min(local, zone_lambda(zones, p, lambda));
  }
  SizeZone z;
  z.centre = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  z.radius = 0.5 * distance(lo, hi) + kZoneReach * local;
  z.lambda = 0.5 * local;
  return z;
}

// a lies in b and refines no further than b.
bool covered(const SizeZone& a, const SizeZone& b) {
  return b.lambda <= a.lambda && distance(a.centre, b.centre) + a.radius <= b.radius;
}

}  // namespace

std::vector<SizeZone> zones_around_failures(const Psc& psc, const VerifyReport& report, const StratifiedMesh& mesh,
                                            double lambda, const std::vector<SizeZone>& zones) {
  std::vector<SizeZone> out;
  auto add = [&](const SizeZone& z) {
    for (const SizeZone& y : out)
      if (covered(z, y)) return;
    out.push_back(z);
  };
  // A volume's homology follows its boundary's mesh: a volume finding with
  // no simplex waits while anything else is refined.
  std::vector<const Finding*> volume_findings;
  const int n = static_cast<int>(mesh.points.size());
  for (const CheckResult& check : report.checks) {
    if (check.status == CheckStatus::Pass || check.status == CheckStatus::NotApplicable) continue;
    for (const Finding& f : check.findings) {
      std::vector<Point3> points;
      for (int v : f.simplex)
        if (v >= 0 && v < n) points.push_back(mesh.points[v]);
      if (points.empty() && f.element.rfind("volume:", 0) == 0) {
        volume_findings.push_back(&f);
        continue;
      }
      if (points.empty()) points = element_points(psc, f.element);
      if (!points.empty()) add(zone_over(points, lambda, zones));
    }
  }
  if (out.empty())
    for (const Finding* f : volume_findings)
      if (const auto points = element_points(psc, f->element); !points.empty()) add(zone_over(points, lambda, zones));
  return out;
}

}  // namespace delpsc
