// Small-angle families: the paper's wedge, a cone with a sharp apex, a fan of
// pages around one curve, a thin slab, two curves meeting at a small angle.
// Also the book (evenly spread pages), which shares the page construction.
#include <stdexcept>

#include "generators/builder.h"

namespace delpsc::gen {
namespace {

// The paper's Wedge: a triangular prism whose spine edge has dihedral angle
// `angle_deg`, plus an optional flap (a patch bounding no volume) hanging off
// the spine at `flap_angle_deg` outside the solid: non-manifold, small angles.
Psc make_wedge(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const double a = deg(p.num("angle_deg")), h = p.num("height");
  const int v = b.volume("wedge", {1, 0, 0, 0});
  ExtrudeSpec spec;
  spec.outer = {{0, 0}, {1, 0}, {std::cos(a), std::sin(a)}};
  spec.z1 = h;
  const ExtrudeResult r = extrude(b, spec, v);
  if (p.flag("flap")) {
    const double f = -deg(p.num("flap_angle_deg"));
    const double len = p.num("flap_length");
    const int s0 = r.bottom[0], s1 = r.top[0];
    const int p0 = b.vertex({len * std::cos(f), len * std::sin(f), 0});
    const int p1 = b.vertex({len * std::cos(f), len * std::sin(f), h});
    b.corner(p0);
    b.corner(p1);
    b.curve({s0, p0}, false);
    b.curve({p0, p1}, false);
    b.curve({p1, s1}, false);
    b.disk_patch({Tri{s0, p0, p1}, Tri{s0, p1, s1}}, -1, -1);
  }
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

// A solid cone: apex corner (inside the lateral patch) and a base circle.
Psc make_cone(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const double rho = std::tan(deg(p.num("half_angle_deg")));
  const int nr = p.integer("rings"), m = p.integer("around");
  const double phase = rng.uniform(0, 2 * kPi);
  const int vol = b.volume("cone", {1, 0, 0, 0});
  const int apex = b.vertex({0, 0, 1});
  b.corner(apex);
  std::vector<std::vector<int>> ring(nr + 1);
  for (int k = 1; k <= nr; ++k)
    for (int j = 0; j < m; ++j) {
      const double t = phase + 2 * kPi * j / m, s = static_cast<double>(k) / nr;
      ring[k].push_back(b.vertex({rho * s * std::cos(t), rho * s * std::sin(t), 1 - s}));
    }
  std::vector<Tri> lateral;
  fan(lateral, apex, ring[1], false);
  for (int k = 1; k < nr; ++k) strip(lateral, ring[k], ring[k + 1], false);
  b.curve(ring[nr], true);
  b.disk_patch(std::move(lateral), -1, vol);
  // The base: concentric rings around a centre vertex, facing -z.
  const int center = b.vertex({0, 0, 0});
  std::vector<std::vector<int>> base(nr + 1);
  base[nr] = ring[nr];
  for (int k = 1; k < nr; ++k)
    for (int j = 0; j < m; ++j) {
      const double t = phase + 2 * kPi * j / m, s = static_cast<double>(k) / nr;
      base[k].push_back(b.vertex({rho * s * std::cos(t), rho * s * std::sin(t), 0}));
    }
  std::vector<Tri> disk;
  fan(disk, center, base[1], true);
  for (int k = 1; k < nr; ++k) strip(disk, base[k], base[k + 1], true);
  b.disk_patch(std::move(disk), -1, vol);
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

// Half-disk pages on the spine from (0,0,-1) to (0,0,1); page i lies in the
// half-plane towards angle[i], stretched by scale[i] away from the spine.
// Pages share the spine's vertices, so they meet exactly along it.
void add_pages(Builder& b, const std::vector<double>& angle, const std::vector<double>& scale, int nr, int m) {
  std::vector<int> lo(nr + 1), hi(nr + 1);
  const int c = b.vertex({0, 0, 0});
  for (int k = 1; k <= nr; ++k) {
    lo[k] = b.vertex({0, 0, -static_cast<double>(k) / nr});
    hi[k] = b.vertex({0, 0, static_cast<double>(k) / nr});
  }
  b.corner(lo[nr]);
  b.corner(hi[nr]);
  std::vector<int> spine;
  for (int k = nr; k >= 1; --k) spine.push_back(lo[k]);
  spine.push_back(c);
  for (int k = 1; k <= nr; ++k) spine.push_back(hi[k]);
  b.curve(spine, false);
  for (std::size_t i = 0; i < angle.size(); ++i) {
    const Point3 d{std::cos(angle[i]), std::sin(angle[i]), 0};
    std::vector<std::vector<int>> g(nr + 1);
    for (int k = 1; k <= nr; ++k) {
      const double rho = static_cast<double>(k) / nr;
      g[k].push_back(lo[k]);
      for (int j = 1; j < m; ++j) {
        const double t = kPi * j / m;
        g[k].push_back(b.vertex(rho * (scale[i] * std::sin(t)) * d + Point3{0, 0, -rho * std::cos(t)}));
      }
      g[k].push_back(hi[k]);
    }
    std::vector<Tri> tris;
    fan(tris, c, g[1], false, false);
    for (int k = 1; k < nr; ++k) strip(tris, g[k], g[k + 1], false, false);
    b.curve(g[nr], false);
    b.disk_patch(std::move(tris), -1, -1);
  }
}

Psc make_fan(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int k = p.integer("pages");
  const double gap = deg(p.num("gap_deg"));
  std::vector<double> angle, scale;
  for (int i = 0; i < k; ++i) {
    angle.push_back(i * gap);
    scale.push_back(rng.uniform(0.5, 1.5));
  }
  add_pages(b, angle, scale, p.integer("rings"), p.integer("around"));
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

Psc make_book(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int k = p.integer("pages");
  const double jitter = p.num("jitter");
  std::vector<double> angle, scale;
  for (int i = 0; i < k; ++i) {
    angle.push_back(2 * kPi * (i + jitter * rng.uniform(-1, 1)) / k);
    scale.push_back(rng.uniform(0.5, 1.5));
  }
  add_pages(b, angle, scale, p.integer("rings"), p.integer("around"));
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

Psc make_thin_slab(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const double w = p.num("width");
  const int v = b.volume("slab", {1, 0, 0, 0});
  ExtrudeSpec spec;
  spec.outer = {{0, 0}, {w, 0}, {w, w}, {0, w}};
  spec.z1 = p.num("thickness");
  extrude(b, spec, v);
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

// A sector patch whose two radial boundary curves meet at the apex corner at
// `angle_deg`; `lift` bends it out of the plane (z = lift * (x^2 - y^2)).
Psc make_sharp_corner(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const double a = deg(p.num("angle_deg")), lift = p.num("lift");
  const int nr = p.integer("rings"), m = p.integer("around");
  const int o = b.vertex({0, 0, 0});
  std::vector<std::vector<int>> g(nr + 1);
  for (int k = 1; k <= nr; ++k)
    for (int j = 0; j <= m; ++j) {
      const double rho = static_cast<double>(k) / nr, t = a * j / m;
      const double x = rho * std::cos(t), y = rho * std::sin(t);
      g[k].push_back(b.vertex({x, y, lift * (x * x - y * y)}));
    }
  b.corner(o);
  b.corner(g[nr][0]);
  b.corner(g[nr][m]);
  std::vector<int> ray0{o}, ray1{o};
  for (int k = 1; k <= nr; ++k) {
    ray0.push_back(g[k][0]);
    ray1.push_back(g[k][m]);
  }
  b.curve(ray0, false);
  b.curve(ray1, false);
  b.curve(g[nr], false);
  std::vector<Tri> tris;
  fan(tris, o, g[1], false, false);
  for (int k = 1; k < nr; ++k) strip(tris, g[k], g[k + 1], false, false);
  b.disk_patch(std::move(tris), -1, -1);
  if (p.flag("rotate")) b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

}  // namespace

void register_small_angle_families(std::vector<FamilyEntry>& out) {
  out.push_back({{"wedge", "paper",
                  "the paper's Wedge: a prism with a sharp dihedral spine and a flap hanging off the spine "
                  "(non-manifold, small angles); flap=0 gives the plain wedge solid",
                  {{"angle_deg", 10, 1, 90, false, "dihedral angle of the solid at its spine"},
                   {"flap", 1, 0, 1, true, "1: add the flap patch (bounds no volume) on the spine"},
                   {"flap_angle_deg", 10, 1, 90, false, "angle between the flap and the solid"},
                   {"flap_length", 0.8, 0.1, 2, false, "width of the flap"},
                   {"height", 1, 0.2, 3, false, "length of the spine"},
                   {"rotate", 0, 0, 1, true, "1: apply a random rotation"}}},
                 make_wedge});
  out.push_back({{"cone", "small-angle", "a solid cone with a sharp apex corner and a circular base curve",
                  {{"half_angle_deg", 10, 1, 60, false, "half of the apex angle"},
                   {"rings", 12, 2, 64, true, "rings of vertices from apex to base"},
                   {"around", 32, 8, 128, true, "vertices per ring"},
                   {"rotate", 0, 0, 1, true, "1: apply a random rotation"}}},
                 make_cone});
  out.push_back({{"fan", "small-angle", "k half-disk pages on one spine curve, consecutive pages gap_deg apart",
                  {{"pages", 4, 2, 12, true, "number of pages"},
                   {"gap_deg", 5, 1, 30, false, "angle between consecutive pages"},
                   {"rings", 4, 1, 32, true, "rings of vertices per page"},
                   {"around", 8, 2, 64, true, "segments of each page's arc"},
                   {"rotate", 0, 0, 1, true, "1: apply a random rotation"}}},
                 make_fan});
  out.push_back({{"thin-slab", "small-angle", "a square slab of small thickness",
                  {{"thickness", 0.02, 0.001, 0.2, false, "slab thickness"},
                   {"width", 1, 0.2, 4, false, "side of the square"},
                   {"rotate", 1, 0, 1, true, "1: apply a random rotation"}}},
                 make_thin_slab});
  out.push_back({{"sharp-corner", "small-angle",
                  "a sector patch whose two boundary curves meet at a corner at a small angle",
                  {{"angle_deg", 5, 1, 60, false, "angle between the two curves at the corner"},
                   {"lift", 0.3, 0, 1, false, "out-of-plane bending"},
                   {"rings", 8, 1, 32, true, "rings of vertices"},
                   {"around", 4, 1, 32, true, "segments across the sector"},
                   {"rotate", 0, 0, 1, true, "1: apply a random rotation"}}},
                 make_sharp_corner});
  out.push_back({{"book", "non-manifold", "a book of k half-disk pages spread around one spine curve",
                  {{"pages", 3, 1, 12, true, "number of pages"},
                   {"jitter", 0.2, 0, 0.4, false, "random shift of each page's angle, in page spacings"},
                   {"rings", 4, 1, 32, true, "rings of vertices per page"},
                   {"around", 8, 2, 64, true, "segments of each page's arc"},
                   {"rotate", 0, 0, 1, true, "1: apply a random rotation"}}},
                 make_book});
}

}  // namespace delpsc::gen
