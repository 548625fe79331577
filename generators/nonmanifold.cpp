// Non-manifold families: fins hanging inside a volume, several volumes sharing
// patches, boxes touching along an edge, stacked open sheets. (The book lives
// with the fan in small_angle.cpp: they share the page construction.)
#include <stdexcept>

#include "generators/builder.h"

namespace delpsc::gen {
namespace {

// Six outward faces of the axis box [lo, hi] (see add_convex_faces); vertices
// are shared through `vertex_of`, keyed by exact coordinates.
std::vector<ConvexFace> box_faces(Builder& b, std::map<Point3, int>& vertex_of, const Point3& lo, const Point3& hi,
                                  int volume) {
  auto v = [&](int i, int j, int k) {
    const Point3 p{i ? hi[0] : lo[0], j ? hi[1] : lo[1], k ? hi[2] : lo[2]};
    auto it = vertex_of.find(p);
    if (it != vertex_of.end()) return it->second;
    return vertex_of[p] = b.vertex(p);
  };
  // Each loop is counter-clockwise seen from outside.
  return {{{v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1)}, -1, volume},
          {{v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(1, 1, 0)}, -1, volume},
          {{v(0, 0, 0), v(0, 1, 0), v(1, 1, 0), v(1, 0, 0)}, -1, volume},
          {{v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)}, -1, volume},
          {{v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0)}, -1, volume},
          {{v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1)}, -1, volume}};
}

// A cube [-1,1]^3 with fins inside its volume (patches with the cube's volume
// on both sides): k disks floating inside, each with a closed boundary curve,
// and `standing` rectangles standing on the bottom face along a curve drawn
// inside that face.
Psc make_fin(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int vol = b.volume("cube", {1, 0, 0, 0});
  ExtrudeSpec spec;
  spec.outer = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  spec.z0 = -1;
  spec.z1 = 1;
  const int standing = p.integer("standing");
  std::vector<std::array<int, 4>> stand;  // base a, base b, top b, top a
  for (int i = 0; i < standing; ++i) {
    const double y = standing == 1 ? rng.uniform(-0.3, 0.3) : -0.5 + i + rng.uniform(-0.2, 0.2);
    const double x0 = rng.uniform(-0.8, -0.3), x1 = rng.uniform(0.3, 0.8), top = -1 + rng.uniform(0.2, 0.35);
    stand.push_back({b.vertex({x0, y, -1}), b.vertex({x1, y, -1}), b.vertex({x1, y, top}), b.vertex({x0, y, top})});
    spec.bottom_segments.push_back({stand.back()[0], stand.back()[1]});
  }
  extrude(b, spec, vol);
  for (const auto& q : stand) {
    for (int c : q) b.corner(c);
    for (int e = 0; e < 4; ++e) b.curve({q[e], q[(e + 1) % 4]}, false);
    b.disk_patch({Tri{q[0], q[1], q[2]}, Tri{q[0], q[2], q[3]}}, vol, vol);
  }
  const int k = p.integer("fins"), nr = p.integer("rings"), m = p.integer("around");
  const double r = p.num("radius");
  // Floating fins stay above the standing ones (which reach z = -0.65).
  const double lo = standing > 0 ? -0.4 : -0.8;
  const double spacing = (0.8 - lo) / std::max(k, 1);
  const double max_tilt = std::asin(std::min(1.0, 0.8 * spacing / 2 / r));
  for (int i = 0; i < k; ++i) {
    const Point3 c{rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), lo + spacing * (i + 0.5)};
    const double tilt = rng.uniform(0, max_tilt), az = rng.uniform(0, 2 * kPi);
    // Disk axes: e1 horizontal, e2 tilted out of the xy-plane.
    const Point3 e1{std::cos(az), std::sin(az), 0};
    const Point3 e2 = std::cos(tilt) * Point3{-std::sin(az), std::cos(az), 0} + Point3{0, 0, std::sin(tilt)};
    const int center = b.vertex(c);
    std::vector<std::vector<int>> ring(nr + 1);
    for (int q = 1; q <= nr; ++q)
      for (int j = 0; j < m; ++j) {
        const double t = 2 * kPi * j / m, rho = r * q / nr;
        ring[q].push_back(b.vertex(c + (rho * std::cos(t)) * e1 + (rho * std::sin(t)) * e2));
      }
    std::vector<Tri> tris;
    fan(tris, center, ring[1], false);
    for (int q = 1; q < nr; ++q) strip(tris, ring[q], ring[q + 1], false);
    b.curve(ring[nr], true);
    b.disk_patch(std::move(tris), vol, vol);
  }
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

// k boxes in a row along x; consecutive boxes share a wall patch (front: the
// box at larger x), so every wall edge is a curve of three patches.
Psc make_multi_volume(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int k = p.integer("volumes");
  std::vector<double> x{0};
  for (int i = 0; i < k; ++i) x.push_back(x.back() + rng.uniform(0.5, 1.5));
  std::vector<std::array<int, 4>> wall(k + 1);
  for (int i = 0; i <= k; ++i)
    for (int c = 0; c < 4; ++c) wall[i][c] = b.vertex({x[i], static_cast<double>(c & 1), static_cast<double>(c >> 1)});
  std::vector<int> vol;
  for (int i = 0; i < k; ++i) vol.push_back(b.volume("material" + std::to_string(i), {1, 0, 0, 0}));
  auto v = [&](int i, int y, int z) { return wall[i][y + 2 * z]; };
  std::vector<ConvexFace> faces;
  for (int i = 0; i < k; ++i) {
    faces.push_back({{v(i, 0, 0), v(i + 1, 0, 0), v(i + 1, 0, 1), v(i, 0, 1)}, -1, vol[i]});  // y = 0
    faces.push_back({{v(i, 1, 0), v(i, 1, 1), v(i + 1, 1, 1), v(i + 1, 1, 0)}, -1, vol[i]});  // y = 1
    faces.push_back({{v(i, 0, 0), v(i, 1, 0), v(i + 1, 1, 0), v(i + 1, 0, 0)}, -1, vol[i]});  // z = 0
    faces.push_back({{v(i, 0, 1), v(i + 1, 0, 1), v(i + 1, 1, 1), v(i, 1, 1)}, -1, vol[i]});  // z = 1
  }
  for (int i = 0; i <= k; ++i)  // walls, normal +x
    faces.push_back({{v(i, 0, 0), v(i, 1, 0), v(i, 1, 1), v(i, 0, 1)}, i < k ? vol[i] : -1, i > 0 ? vol[i - 1] : -1});
  add_convex_faces(b, faces);
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

// A chain of boxes, each touching the next along one vertical edge only.
Psc make_touching(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int k = p.integer("boxes");
  const double h = rng.uniform(0.5, 1.5);
  std::vector<double> x{0}, y{0};
  for (int i = 0; i < k; ++i) {
    x.push_back(x.back() + rng.uniform(0.5, 1.5));
    y.push_back(y.back() + rng.uniform(0.5, 1.5));
  }
  std::map<Point3, int> vertex_of;
  std::vector<ConvexFace> faces;
  for (int i = 0; i < k; ++i) {
    const int vol = b.volume("box" + std::to_string(i), {1, 0, 0, 0});
    for (ConvexFace& f : box_faces(b, vertex_of, {x[i], y[i], 0}, {x[i + 1], y[i + 1], h}, vol)) faces.push_back(f);
  }
  add_convex_faces(b, faces);
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

// k wavy square sheets stacked along z, bounding no volume.
Psc make_sheets(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int k = p.integer("sheets"), n = p.integer("grid");
  const double amp = p.num("amplitude");
  for (int s = 0; s < k; ++s) {
    const double fx = rng.uniform(0.5, 1.5), fy = rng.uniform(0.5, 1.5);
    const double px = rng.uniform(0, 1), py = rng.uniform(0, 1);
    std::vector<std::vector<int>> g(n + 1, std::vector<int>(n + 1));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double u = static_cast<double>(i) / n, w = static_cast<double>(j) / n;
        const double z = 0.5 * s + amp * std::sin(2 * kPi * (fx * u + px)) * std::cos(2 * kPi * (fy * w + py));
        g[i][j] = b.vertex({u, w, z});
      }
    std::vector<int> c0, c1, c2, c3;
    for (int t = 0; t <= n; ++t) {
      c0.push_back(g[t][0]);
      c1.push_back(g[n][t]);
      c2.push_back(g[n - t][n]);
      c3.push_back(g[0][n - t]);
    }
    for (int q : {g[0][0], g[n][0], g[n][n], g[0][n]}) b.corner(q);
    for (auto* c : {&c0, &c1, &c2, &c3}) b.curve(*c, false);
    std::vector<Tri> tris;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        tris.push_back({g[i][j], g[i + 1][j], g[i + 1][j + 1]});
        tris.push_back({g[i][j], g[i + 1][j + 1], g[i][j + 1]});
      }
    b.disk_patch(std::move(tris), -1, -1);
  }
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({k, 0, 0, 0});
  return b.finish();
}

}  // namespace

void register_nonmanifold_families(std::vector<FamilyEntry>& out) {
  out.push_back({{"fin", "non-manifold", "a cube with fins inside its volume: floating disks and rectangles standing on its floor",
                  {{"fins", 1, 0, 3, true, "number of disks floating inside"},
                   {"standing", 1, 0, 2, true, "number of rectangles standing on the bottom face"},
                   {"radius", 0.6, 0.1, 0.7, false, "fin radius"},
                   {"rings", 3, 1, 16, true, "rings of vertices per fin"},
                   {"around", 16, 6, 64, true, "segments of each fin's boundary circle"}}},
                 make_fin});
  out.push_back({{"multi-volume", "non-manifold", "k boxes in a row, consecutive ones sharing a wall patch",
                  {{"volumes", 2, 2, 6, true, "number of volumes"},
                   {"rotate", 0, 0, 1, true, "1: apply a random rotation"}}},
                 make_multi_volume});
  out.push_back({{"touching", "non-manifold", "a chain of k boxes, each touching the next along one edge",
                  {{"boxes", 2, 2, 4, true, "number of boxes (one volume each)"},
                   {"rotate", 0, 0, 1, true, "1: apply a random rotation"}}},
                 make_touching});
  out.push_back({{"sheets", "non-manifold", "k stacked wavy square sheets bounding no volume",
                  {{"sheets", 2, 1, 4, true, "number of sheets"},
                   {"amplitude", 0.1, 0, 0.2, false, "wave height (sheets are 0.5 apart)"},
                   {"grid", 8, 1, 32, true, "grid cells per side"},
                   {"rotate", 0, 0, 1, true, "1: apply a random rotation"}}},
                 make_sheets});
}

}  // namespace delpsc::gen
