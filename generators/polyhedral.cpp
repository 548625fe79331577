// Polyhedral families: boxes, prisms over random polygons, boxes with holes,
// random convex polytopes, and the paper's "part".
#include <algorithm>
#include <stdexcept>

#include "generators/builder.h"

namespace delpsc::gen {
namespace {

// Places `count` disjoint circles inside [x0,x1]x[y0,y1] with clearance gap,
// radii in [0.5, 1] * max_radius; shrinks the radius when placement is hard.
std::vector<std::pair<P2, double>> place_circles(Rng& rng, int count, double x0, double x1, double y0, double y1,
                                                 double max_radius, double gap) {
  std::vector<std::pair<P2, double>> out;
  int failures = 0;
  while (static_cast<int>(out.size()) < count) {
    const double r = rng.uniform(0.5, 1.0) * max_radius;
    const P2 c{rng.uniform(x0 + r + gap, x1 - r - gap), rng.uniform(y0 + r + gap, y1 - r - gap)};
    bool ok = x1 - x0 > 2 * (r + gap) && y1 - y0 > 2 * (r + gap);
    for (const auto& [c2, r2] : out)
      ok = ok && std::hypot(c[0] - c2[0], c[1] - c2[1]) > r + r2 + gap;
    if (ok) {
      out.push_back({c, r});
    } else if (++failures % 200 == 0) {
      max_radius *= 0.85;
    }
  }
  return out;
}

Psc make_box(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const double j = p.num("jitter");
  const double sx = p.num("sx") * (1 + j * rng.uniform(-1, 1));
  const double sy = p.num("sy") * (1 + j * rng.uniform(-1, 1));
  const double sz = p.num("sz") * (1 + j * rng.uniform(-1, 1));
  const int v = b.volume("box", {1, 0, 0, 0});
  ExtrudeSpec spec;
  spec.outer = {{0, 0}, {sx, 0}, {sx, sy}, {0, sy}};
  spec.z0 = 0;
  spec.z1 = sz;
  extrude(b, spec, v);
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

Psc make_box_with_holes(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const double w = p.num("width"), d = p.num("depth");
  const int holes = p.integer("holes");
  const int v = b.volume("block", {1, holes, 0, 0});
  ExtrudeSpec spec;
  spec.outer = {{0, 0}, {w, 0}, {w, d}, {0, d}};
  spec.z1 = p.num("height");
  for (const auto& [c, r] : place_circles(rng, holes, 0, w, 0, d, p.num("max_radius"), 0.05 * std::min(w, d)))
    spec.holes.push_back(circle_polygon(c, r, p.integer("segments"), rng.uniform(0, 2 * kPi)));
  extrude(b, spec, v);
  b.complex_betti({1, holes, 0, 0});
  return b.finish();
}

Psc make_extruded_polygon(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int n = p.integer("sides");
  const double rough = p.num("roughness");
  // Angular gaps from weights in [0.6, 1]: every gap stays below pi, so the
  // polygon is star-shaped about the origin, hence simple and CCW.
  std::vector<double> w(n);
  double total = 0;
  for (double& x : w) total += (x = rng.uniform(0.6, 1.0));
  ExtrudeSpec spec;
  double angle = rng.uniform(0, 2 * kPi);
  for (int i = 0; i < n; ++i) {
    const double r = rng.uniform(1 - rough, 1.0);
    spec.outer.push_back({r * std::cos(angle), r * std::sin(angle)});
    angle += 2 * kPi * w[i] / total;
  }
  spec.z1 = p.num("height");
  const int v = b.volume("prism", {1, 0, 0, 0});
  extrude(b, spec, v);
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

// Intersection of half-spaces n.x <= d: four tetrahedral planes (so it is
// bounded) plus random ones. Rejects draws with near-degenerate vertices.
Psc make_convex_polytope(Rng& rng, const Params& p, const std::string& name) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const Rotation rot = Rotation::random(rng);
    std::vector<Point3> normal;
    std::vector<double> dist;
    const double s = 1 / std::sqrt(3.0);
    for (const Point3& t : {Point3{s, s, s}, Point3{s, -s, -s}, Point3{-s, s, -s}, Point3{-s, -s, s}}) {
      normal.push_back(rot.apply(t));
      dist.push_back(rng.uniform(0.8, 1.0));
    }
    for (int i = 0; i < p.integer("planes"); ++i) {
      const double z = rng.uniform(-1, 1), phi = rng.uniform(0, 2 * kPi), r = std::sqrt(1 - z * z);
      normal.push_back({r * std::cos(phi), r * std::sin(phi), z});
      dist.push_back(rng.uniform(0.7, 1.0) * 0.577);  // inside the tetrahedron's inscribed region
    }
    const int m = static_cast<int>(normal.size());
    const double eps = 1e-7;
    std::vector<Point3> verts;
    std::vector<std::array<int, 3>> vert_planes;
    bool degenerate = false;
    for (int a = 0; a < m && !degenerate; ++a)
      for (int bb = a + 1; bb < m && !degenerate; ++bb)
        for (int c = bb + 1; c < m && !degenerate; ++c) {
          const Point3 &na = normal[a], &nb = normal[bb], &nc = normal[c];
          const double det = dot(na, cross(nb, nc));
          if (std::fabs(det) < 1e-9) continue;
          const Point3 x = (1 / det) * (dist[a] * cross(nb, nc) + dist[bb] * cross(nc, na) + dist[c] * cross(na, nb));
          bool inside = true;
          int tight = 0;
          for (int q = 0; q < m; ++q) {
            const double slack = dist[q] - dot(normal[q], x);
            if (slack < -eps) inside = false;
            if (std::fabs(slack) <= eps) ++tight;
          }
          if (!inside) continue;
          if (tight != 3) degenerate = true;
          verts.push_back(x);
          vert_planes.push_back({a, bb, c});
        }
    if (degenerate) continue;
    // Short edges make needless tiny features: reject them.
    for (std::size_t i = 0; i < verts.size() && !degenerate; ++i)
      for (std::size_t j = i + 1; j < verts.size(); ++j)
        if (norm(verts[i] - verts[j]) < 1e-3) degenerate = true;
    if (degenerate) continue;
    Builder b(name);
    for (const Point3& x : verts) b.vertex(x);
    const int vol = b.volume("polytope", {1, 0, 0, 0});
    std::vector<ConvexFace> faces;
    for (int q = 0; q < m; ++q) {
      std::vector<int> on;
      for (std::size_t i = 0; i < vert_planes.size(); ++i)
        if (std::count(vert_planes[i].begin(), vert_planes[i].end(), q)) on.push_back(static_cast<int>(i));
      if (on.size() < 3) continue;  // a redundant plane
      Point3 c{0, 0, 0};
      for (int i : on) c = c + (1.0 / on.size()) * verts[i];
      const Point3 u = normalized(verts[on[0]] - c), w = cross(normal[q], u);
      std::sort(on.begin(), on.end(), [&](int i, int j) {
        return std::atan2(dot(verts[i] - c, w), dot(verts[i] - c, u)) <
               std::atan2(dot(verts[j] - c, w), dot(verts[j] - c, u));
      });
      // CCW about the outward normal: front is outside.
      faces.push_back({on, -1, vol});
    }
    add_convex_faces(b, faces);
    b.complex_betti({1, 0, 0, 0});
    return b.finish();
  }
  throw std::logic_error("convex-polytope: no non-degenerate draw in 100 attempts");
}

// The paper's Part (manifold PSC): an L-shaped plate with cylindrical holes.
Psc make_part(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int holes = p.integer("holes");
  const double r = p.num("hole_radius");
  ExtrudeSpec spec;
  spec.outer = {{0, 0}, {2, 0}, {2, 0.8}, {0.8, 0.8}, {0.8, 2}, {0, 2}};
  spec.z1 = p.num("thickness");
  const std::vector<P2> centers = {{1.4, 0.4}, {0.4, 1.4}};
  for (int i = 0; i < holes; ++i) {
    const P2 c{centers[i][0] + rng.uniform(-0.04, 0.04), centers[i][1] + rng.uniform(-0.04, 0.04)};
    spec.holes.push_back(circle_polygon(c, r, p.integer("segments")));
  }
  const int v = b.volume("part", {1, holes, 0, 0});
  extrude(b, spec, v);
  b.complex_betti({1, holes, 0, 0});
  return b.finish();
}

}  // namespace

void register_polyhedral_families(std::vector<FamilyEntry>& out) {
  out.push_back({{"box", "polyhedral", "an axis box (optionally rotated): 8 corners, 12 curves, 6 patches, 1 volume",
                  {{"sx", 1, 0.2, 5, false, "size along x"},
                   {"sy", 1, 0.2, 5, false, "size along y"},
                   {"sz", 1, 0.2, 5, false, "size along z"},
                   {"jitter", 0.1, 0, 0.5, false, "random relative change of each size"},
                   {"rotate", 0, 0, 1, true, "1: apply a random rotation"}}},
                 make_box});
  out.push_back({{"box-with-holes", "polyhedral",
                  "a block with random cylindrical through-holes (a handlebody of genus = holes)",
                  {{"holes", 2, 0, 6, true, "number of through-holes"},
                   {"width", 2, 0.5, 4, false, "size along x"},
                   {"depth", 2, 0.5, 4, false, "size along y"},
                   {"height", 0.5, 0.05, 2, false, "size along z"},
                   {"max_radius", 0.3, 0.02, 0.5, false, "largest hole radius (shrunk when holes do not fit)"},
                   {"segments", 24, 6, 64, true, "polygon sides of each hole"}}},
                 make_box_with_holes});
  out.push_back({{"extruded-polygon", "polyhedral", "a prism over a random star-shaped (often non-convex) polygon",
                  {{"sides", 8, 3, 24, true, "polygon corners"},
                   {"height", 1, 0.05, 3, false, "extrusion height"},
                   {"roughness", 0.5, 0, 0.9, false, "corner radii drawn from [1 - roughness, 1]"}}},
                 make_extruded_polygon});
  out.push_back({{"convex-polytope", "polyhedral", "a random convex polytope: the intersection of random half-spaces",
                  {{"planes", 8, 0, 24, true, "half-spaces added to a random tetrahedron"}}},
                 make_convex_polytope});
  out.push_back({{"part", "paper",
                  "the paper's Part (manifold PSC): an L-shaped plate with cylindrical holes",
                  {{"holes", 2, 0, 2, true, "cylindrical holes"},
                   {"hole_radius", 0.2, 0.05, 0.3, false, "hole radius"},
                   {"thickness", 0.5, 0.1, 2, false, "plate thickness"},
                   {"segments", 32, 8, 64, true, "polygon sides of each hole"}}},
                 make_part});
}

}  // namespace delpsc::gen
