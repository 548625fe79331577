// Smooth families: tori, ellipsoids, higher-genus surfaces and metaballs
// (implicit, by marching tetrahedra), and smooth surfaces nested in a box.
// Closed smooth surfaces carry no curves or corners: one patch each.
#include <stdexcept>

#include "generators/builder.h"

namespace delpsc::gen {
namespace {

// Parametric torus in the xy-plane, outward-facing triangles.
SurfaceMesh torus_mesh(double big_r, double small_r, int nu, int nv, double phase_u, double phase_v) {
  SurfaceMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = phase_u + 2 * kPi * i / nu, v = phase_v + 2 * kPi * j / nv;
      const double w = big_r + small_r * std::cos(v);
      m.points.push_back({w * std::cos(u), w * std::sin(u), small_r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
  // d/du x d/dv points outward, so (i,j) -> (i+1,j) -> (i+1,j+1) faces out.
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// An ellipsoid: the octahedron with each face split n x n, projected to the
// unit sphere, scaled by the semi-axes. Lattice points are keyed by their
// integer coordinates, so faces share their edge vertices exactly.
SurfaceMesh ellipsoid_mesh(int n, const Point3& axes) {
  SurfaceMesh m;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](const std::array<int, 3>& q) {
    auto it = index.find(q);
    if (it != index.end()) return it->second;
    const Point3 s = normalized(Point3{double(q[0]), double(q[1]), double(q[2])});
    m.points.push_back({axes[0] * s[0], axes[1] * s[1], axes[2] * s[2]});
    return index[q] = static_cast<int>(m.points.size()) - 1;
  };
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) {
        std::array<int, 3> A{sx, 0, 0}, B{0, sy, 0}, C{0, 0, sz};
        if (sx * sy * sz < 0) std::swap(B, C);  // keep (A, B, C) counter-clockwise from outside
        auto P = [&](int i, int j) {
          std::array<int, 3> q{};
          for (int k = 0; k < 3; ++k) q[k] = i * B[k] + j * C[k] + (n - i - j) * A[k];
          return vertex(q);
        };
        for (int i = 0; i < n; ++i)
          for (int j = 0; i + j < n; ++j) {
            m.triangles.push_back({P(i, j), P(i + 1, j), P(i, j + 1)});
            if (i + j + 2 <= n) m.triangles.push_back({P(i + 1, j), P(i + 1, j + 1), P(i, j + 1)});
          }
      }
  return m;
}

Psc make_torus(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const double j = p.num("jitter");
  const double big_r = p.num("major_radius") * (1 + j * rng.uniform(-1, 1));
  const double small_r = big_r * p.num("ratio") * (1 + j * rng.uniform(-1, 0));
  // Draws in named steps: two draws as arguments of one call come in an order
  // C++ leaves open (gcc takes the last first, clang the first: the clang
  // sanitizer tree generated another torus). This is gcc's order, the fixtures'.
  const double v_phase = rng.uniform(0, 2 * kPi);
  const double u_phase = rng.uniform(0, 2 * kPi);
  const SurfaceMesh mesh = torus_mesh(big_r, small_r, p.integer("nu"), p.integer("nv"), u_phase, v_phase);
  const bool solid = p.flag("solid");
  const int vol = solid ? b.volume("solid-torus", {1, 1, 0, 0}) : -1;
  b.patch(add_surface(b, mesh), -1, vol, {1, 2, 1}, 0);
  const Point3 shift{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
  const Rotation rotation = Rotation::random(rng);
  b.transform(rotation, shift);
  b.complex_betti(solid ? std::vector<int>{1, 1, 0, 0} : std::vector<int>{1, 2, 1, 0});
  return b.finish();
}

Psc make_ellipsoid(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const double e = p.num("eccentricity");
  const Point3 axes{1.0, rng.uniform(1 - e, 1), rng.uniform(1 - e, 1)};
  const int vol = b.volume("ellipsoid", {1, 0, 0, 0});
  b.patch(add_surface(b, ellipsoid_mesh(p.integer("subdivision"), axes)), -1, vol, {1, 0, 1}, 0);
  b.transform(Rotation::random(rng));
  b.complex_betti({1, 0, 0, 0});
  return b.finish();
}

// A genus-g surface: g solid tori in a row, each tangent to the next, joined
// by a smooth minimum. Tangency keeps every hole open (a point of one hole is
// farther than R + r from the next torus's centre) and the tubes overlap.
Psc make_genus(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int g = p.integer("genus");
  std::vector<double> cx, big, small;
  double x = 0;
  for (int i = 0; i < g; ++i) {
    const double R = rng.uniform(0.8, 1.2);
    if (i > 0) x += big.back() + R;
    cx.push_back(x);
    big.push_back(R);
    small.push_back(R * p.num("ratio") * rng.uniform(0.85, 1.0));
  }
  const double r_min = *std::min_element(small.begin(), small.end());
  const double k = 0.3 * r_min;  // blend width of the smooth minimum
  auto f = [&](const Point3& q) {
    double d = 1e300;
    for (int i = 0; i < g; ++i) {
      const double a = std::hypot(std::hypot(q[0] - cx[i], q[1]) - big[i], q[2]) - small[i];
      const double h = std::max(k - std::fabs(a - d), 0.0) / k;
      d = std::min(a, d) - h * h * k / 4;
    }
    return -d;
  };
  const double pad = 1.5 * r_min + 0.1;
  const Point3 lo{-big.front() - small.front() - pad, -1.2 - 0.42 - pad, -0.42 - pad};
  const Point3 hi{cx.back() + big.back() + small.back() + pad, 1.2 + 0.42 + pad, 0.42 + pad};
  const SurfaceMesh mesh = marching_tetrahedra(f, lo, hi, r_min / p.num("cells_per_tube"));
  const MeshTopology topo = mesh_topology(mesh.triangles);
  if (topo.components != 1 || topo.euler != 2 - 2 * g)
    throw std::logic_error("genus: marching tetrahedra did not give a genus-" + std::to_string(g) + " surface");
  const int vol = b.volume("handlebody", {1, g, 0, 0});
  b.patch(add_surface(b, mesh), -1, vol, {1, 2 * g, 1}, 0);
  b.transform(Rotation::random(rng));
  b.complex_betti({1, g, 0, 0});
  return b.finish();
}

// The paper's Metaball (smooth): the level set sum r_i^2/|x - c_i|^2 = 1.
// Each ball is placed overlapping an earlier one; draws whose surface is not a
// single sphere (a handle or a second component) are rejected, so the truth
// is a sphere bounding a ball by construction.
Psc make_metaball(Rng& rng, const Params& p, const std::string& name) {
  const int k = p.integer("balls");
  for (int attempt = 0; attempt < 50; ++attempt) {
    std::vector<Point3> c;
    std::vector<double> r;
    for (int i = 0; i < k; ++i) {
      const double ri = rng.uniform(0.35, 0.6);
      Point3 ci{0, 0, 0};
      if (i > 0) {
        const int parent = rng.uniform_int(0, i - 1);
        const double z = rng.uniform(-1, 1), phi = rng.uniform(0, 2 * kPi), s = std::sqrt(1 - z * z);
        const double dist = p.num("spread") * (r[parent] + ri);
        ci = c[parent] + dist * Point3{s * std::cos(phi), s * std::sin(phi), z};
      }
      c.push_back(ci);
      r.push_back(ri);
    }
    double sum_r2 = 0;
    Point3 lo = c[0], hi = c[0];
    for (int i = 0; i < k; ++i) {
      sum_r2 += r[i] * r[i];
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], c[i][a]);
        hi[a] = std::max(hi[a], c[i][a]);
      }
    }
    // Beyond sqrt(sum r^2) from every centre the field is below 1.
    const double reach = 1.1 * std::sqrt(sum_r2);
    for (int a = 0; a < 3; ++a) {
      lo[a] -= reach;
      hi[a] += reach;
    }
    auto f = [&](const Point3& q) {
      double s = 0;
      for (int i = 0; i < k; ++i) {
        const Point3 d = q - c[i];
        s += r[i] * r[i] / std::max(dot(d, d), 1e-300);
      }
      return s - 1;
    };
    const double h = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) / p.integer("cells");
    const SurfaceMesh mesh = marching_tetrahedra(f, lo, hi, h);
    const MeshTopology topo = mesh_topology(mesh.triangles);
    if (topo.components != 1 || topo.euler != 2) continue;
    Builder b(name);
    const int vol = b.volume("blob", {1, 0, 0, 0});
    b.patch(add_surface(b, mesh), -1, vol, {1, 0, 1}, 0);
    b.complex_betti({1, 0, 0, 0});
    return b.finish();
  }
  throw std::logic_error("metaball: no draw gave a single sphere in 50 attempts");
}

// A box with a sphere or torus inside: the box's volume has a cavity (b2 = 1);
// the cavity is a second volume (multi-material) or empty.
Psc make_nested(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const bool torus = p.integer("inner") == 1, filled = p.flag("inner_volume");
  const int outer = b.volume("outer", torus ? std::vector<int>{1, 1, 1, 0} : std::vector<int>{1, 0, 1, 0});
  const int inner = filled ? b.volume("inner", torus ? std::vector<int>{1, 1, 0, 0} : std::vector<int>{1, 0, 0, 0}) : -1;
  ExtrudeSpec spec;
  spec.outer = {{-1.5, -1.5}, {1.5, -1.5}, {1.5, 1.5}, {-1.5, 1.5}};
  spec.z0 = -1.5;
  spec.z1 = 1.5;
  extrude(b, spec, outer);
  SurfaceMesh mesh = torus ? torus_mesh(0.8, rng.uniform(0.2, 0.4), 40, 16, 0, 0)
                           : ellipsoid_mesh(6, {1.0, rng.uniform(0.5, 1), rng.uniform(0.5, 1)});
  const Rotation rot = Rotation::random(rng);
  for (Point3& q : mesh.points) q = rot.apply(q);
  // Outward from the inner solid: front is the box's volume.
  b.patch(add_surface(b, mesh), outer, inner, torus ? std::vector<int>{1, 2, 1} : std::vector<int>{1, 0, 1}, 0);
  if (filled) b.complex_betti({1, 0, 0, 0});
  else b.complex_betti(torus ? std::vector<int>{1, 1, 1, 0} : std::vector<int>{1, 0, 1, 0});
  return b.finish();
}

// A band around a circle with k half-twists, bounding no volume: k odd gives
// a non-orientable Moebius band with one boundary curve (knotted for k = 3),
// k even an orientable annulus with two.
Psc make_band(Rng& rng, const Params& p, const std::string& name) {
  Builder b(name);
  const int k = p.integer("half_twists"), nu = p.integer("nu"), nv = p.integer("nv");
  const double w = p.num("width");
  std::vector<std::vector<int>> g(nu, std::vector<int>(nv + 1));
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const double u = 2 * kPi * i / nu, v = w * (2.0 * j / nv - 1);
      const double r = 1 + v * std::cos(k * u / 2);
      g[i][j] = b.vertex({r * std::cos(u), r * std::sin(u), v * std::sin(k * u / 2)});
    }
  // Column after i; past the seam an odd twist flips the band across.
  auto next = [&](int i, int j) { return i + 1 < nu ? g[i + 1][j] : g[0][k % 2 ? nv - j : j]; };
  std::vector<Tri> tris;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      tris.push_back({g[i][j], next(i, j), next(i, j + 1)});
      tris.push_back({g[i][j], next(i, j + 1), g[i][j + 1]});
    }
  std::vector<int> edge0, edge1;
  for (int i = 0; i < nu; ++i) {
    edge0.push_back(g[i][0]);
    edge1.push_back(g[i][nv]);
  }
  if (k % 2) {
    edge0.insert(edge0.end(), edge1.begin(), edge1.end());
    b.curve(edge0, true);
  } else {
    b.curve(edge0, true);
    b.curve(edge1, true);
  }
  b.patch(std::move(tris), -1, -1, {1, 1, 0}, k % 2 ? 1 : 2, k % 2 == 0);
  b.transform(Rotation::random(rng));
  b.complex_betti({1, 1, 0, 0});
  return b.finish();
}

}  // namespace

void register_smooth_families(std::vector<FamilyEntry>& out) {
  out.push_back({{"metaball", "paper",
                  "the paper's Metaball (smooth): a blobby sphere from k overlapping metaballs",
                  {{"balls", 5, 1, 8, true, "number of metaballs"},
                   {"spread", 0.8, 0.2, 1.0, false, "centre distance to the parent ball, in sums of radii"},
                   {"cells", 40, 12, 96, true, "grid cells across the longest side (triangulation fineness)"}}},
                 make_metaball});
  out.push_back({{"torus", "smooth", "a parametric torus (surface only, or bounding a solid torus)",
                  {{"major_radius", 1, 0.3, 3, false, "distance from the centre to the tube's axis"},
                   {"ratio", 0.35, 0.1, 0.8, false, "tube radius over major radius"},
                   {"jitter", 0.2, 0, 0.5, false, "random relative change of the radii"},
                   {"nu", 48, 8, 128, true, "segments around the major circle"},
                   {"nv", 24, 6, 64, true, "segments around the tube"},
                   {"solid", 1, 0, 1, true, "1: the torus bounds a volume"}}},
                 make_torus});
  out.push_back({{"ellipsoid", "smooth", "a random ellipsoid bounding a volume",
                  {{"eccentricity", 0.4, 0, 0.8, false, "semi-axes drawn from [1 - eccentricity, 1]"},
                   {"subdivision", 8, 1, 32, true, "splits per octahedron edge"}}},
                 make_ellipsoid});
  out.push_back({{"genus", "smooth", "a smooth closed surface of genus g (blended tori) bounding a handlebody",
                  {{"genus", 2, 1, 5, true, "genus"},
                   {"ratio", 0.3, 0.15, 0.35, false, "tube radius over major radius"},
                   {"cells_per_tube", 3, 2, 8, true, "grid cells per tube radius (triangulation fineness)"}}},
                 make_genus});
  out.push_back({{"band", "smooth",
                  "a band with k half-twists bounding no volume: odd k a non-orientable Moebius band",
                  {{"half_twists", 1, 0, 3, true, "half-twists (odd: non-orientable, one boundary curve)"},
                   {"width", 0.3, 0.05, 0.6, false, "half-width of the band (the core circle has radius 1)"},
                   {"nu", 64, 12, 192, true, "segments around"},
                   {"nv", 4, 1, 16, true, "segments across"}}},
                 make_band});
  out.push_back({{"nested", "non-manifold", "a box with a sphere or torus inside (cavity, or a second volume)",
                  {{"inner", 0, 0, 1, true, "0: ellipsoid, 1: torus"},
                   {"inner_volume", 1, 0, 1, true, "1: the inner solid is a volume of its own"}}},
                 make_nested});
}

}  // namespace delpsc::gen
