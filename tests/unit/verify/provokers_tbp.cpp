// Provokers of the tbp kinds. The restricted-Delaunay comparison and hidden
// vertices: mutations of a DelPSC mesh of the box. The (k, j) and P2
// violations: weighted sites whose diagram is known around a sphere, a
// torus, a flat blob, a helix and two nested blobs (the sites' own
// restricted Delaunay complex is the mesh, so only the diagram is at fault).
#include <algorithm>
#include <cmath>

#include "delpsc_cases.h"
#include "provokers.h"
#include "psc/validate.h"

namespace delpsc::testing {
namespace {

const Case& box() {
  static const Case c = delpsc_case("box", 0.1);
  return c;
}

// Far, slightly irregular sites so that every site set spans space.
const std::vector<Point3> kFar = {{0.1, 0.05, 4.0},  {-0.07, 0.03, -4.1}, {-4.0, 0.08, 0.1},
                                  {4.1, -0.05, 0.07}, {0.05, 4.0, 0.1},   {0.02, -4.2, -0.1}};

VerifyReport tbp_on_sites(const Psc& psc, std::vector<Point3> points, std::vector<double> radii, bool far = true) {
  if (far)
    for (const auto& p : kFar) points.push_back(p), radii.push_back(0);
  Case c;
  c.psc = psc;
  c.mesh = restricted_delaunay_complex(psc, points, radii);
  return judge(c, {"tbp"});
}

Psc sphere() { return make_blob(2, [](double, double, double) { return 1.0; }, {1.0, 1.0, 1.0}); }

// A closed torus around the z axis bounding a solid torus (R, r; nt x nf grid).
Psc solid_torus(double R, double r, int nt, int nf) {
  Psc psc;
  auto vid = [&](int i, int j) { return ((i % nt + nt) % nt) * nf + ((j % nf + nf) % nf); };
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < nf; ++j) {
      const double t = 2 * M_PI * i / nt, f = 2 * M_PI * j / nf;
      psc.vertices.push_back({(R + r * std::cos(f)) * std::cos(t), (R + r * std::cos(f)) * std::sin(t), r * std::sin(f)});
    }
  Patch patch;
  patch.volumes = {-1, 0};
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < nf; ++j) {
      patch.triangles.push_back({vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)});
      patch.triangles.push_back({vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)});
    }
  psc.patches.push_back(patch);
  psc.volumes.push_back({"solid torus"});
  require_valid(psc);
  return psc;
}

// A helix from corner 0 to corner 1 whose radius varies (no screw symmetry).
Psc helix() {
  Psc psc;
  const int n = 400;
  Curve curve;
  for (int i = 0; i <= n; ++i) {
    const double t = 4 * M_PI * i / n;
    const double r = 1 + 0.1 * std::sin(0.7 * t);
    psc.vertices.push_back({r * std::cos(t), r * std::sin(t), 0.15 * t});
    curve.vertices.push_back(i);
  }
  psc.corners = {0, n};
  psc.curves.push_back(curve);
  return psc;
}

// Mutations of the box's DelPSC mesh, judged by tbp alone.
Provoker box_mutation(void (*mutate)(StratifiedMesh&)) {
  return [mutate] {
    Case c = box();
    mutate(c.mesh);
    return judge(c, {"tbp"});
  };
}

}  // namespace

ProvokerTable tbp_provokers() {
  ProvokerTable t;
  t["restricted-edge-missing"] = box_mutation([](StratifiedMesh& m) { m.edges.pop_back(); });
  t["restricted-triangle-missing"] = box_mutation([](StratifiedMesh& m) { m.triangles.pop_back(); });
  t["restricted-tet-missing"] = box_mutation([](StratifiedMesh& m) { m.tets.pop_back(); });
  t["edge-not-restricted"] = box_mutation([](StratifiedMesh& m) {
    // Two corners joined by a curve edge: far apart, never a restricted edge.
    m.edges.push_back({{m.corners[0].vertex, m.corners[1].vertex}, m.edges[0].curve});
  });
  t["triangle-not-restricted"] = box_mutation([](StratifiedMesh& m) {
    m.triangles.push_back({{m.corners[0].vertex, m.corners[1].vertex, m.corners[2].vertex}, 0});
  });
  t["tet-not-restricted"] = box_mutation([](StratifiedMesh& m) {
    m.tets.push_back({{m.corners[0].vertex, m.corners[1].vertex, m.corners[2].vertex, m.corners[3].vertex}, 0});
  });
  t["hidden-vertex"] = box_mutation([](StratifiedMesh& m) {
    // A point inside a corner's protecting ball, weight 0, on a curve edge.
    const int k = m.corners[0].vertex;
    Point3 p = m.points[k];
    const double r = m.weights[k];
    for (double& x : p) x += 0.2 * r;
    m.points.push_back(p);
    m.weights.push_back(0);
    m.point_dimension.push_back(3);
    m.edges.push_back({{k, static_cast<int>(m.points.size()) - 1}, m.edges[0].curve});
  });
  t["degenerate-vertex-set"] = [] {
    Case c = box();
    c.mesh = {};
    c.mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    c.mesh.weights = {0.1, 0.1, 0.1, 0.1};
    c.mesh.point_dimension = {0, 0, 0, 0};
    c.mesh.triangles.push_back({{0, 1, 2}, 0});
    return judge(c, {"tbp"});
  };
  // (1,2) and (3,2): the top of a flat ellipsoid sampled alone; its Voronoi
  // edges run through the top and the bottom.
  t["edge-meets-patch-more-than-once"] = [] {
    const Psc psc = make_blob(3, [](double, double, double) { return 1.0; }, {1.0, 1.0, 0.25});
    std::vector<Point3> top;
    for (int i = 0; i < icosphere_vertices(2); ++i)
      if (psc.vertices[i][2] > 0.02) top.push_back(psc.vertices[i]);
    return tbp_on_sites(psc, top, std::vector<double>(top.size(), 0.0), false);
  };
  // (1,3): three sites whose Voronoi edge runs across a solid torus through its hole.
  t["edge-meets-volume-in-several-pieces"] = [] {
    return tbp_on_sites(solid_torus(1.0, 0.35, 32, 16), {{0.01, 0.02, 1.0}, {-0.02, 0.01, -1.03}, {0.01, 1.0, 0.02}},
                        {0, 0, 0});
  };
  // (2,2) loop: two sites inside a sphere; their facet cuts it in a circle.
  t["facet-meets-patch-in-a-loop"] = [] {
    return tbp_on_sites(sphere(), {{-0.1, 0.01, 0.02}, {0.1, -0.01, 0.01}}, {0, 0});
  };
  // (2,2) arcs, (2,3), (3,2): two sites splitting a solid torus through its axis.
  const Provoker split_torus = [] {
    return tbp_on_sites(solid_torus(1.0, 0.35, 32, 16), {{-0.1, 0.0, 0.0}, {0.1, 0.0, 0.0}}, {0, 0});
  };
  t["facet-meets-patch-in-several-arcs"] = split_torus;
  t["facet-meets-volume-not-in-a-disk"] = split_torus;
  t["cell-meets-patch-not-in-a-disk"] = split_torus;
  // (3,3): a solid torus inside one cell.
  t["cell-meets-volume-not-in-a-ball"] = [] { return tbp_on_sites(solid_torus(1.0, 0.35, 32, 16), {{0.01, 0.02, 0.03}}, {0}); };
  // (3,1) and (2,1): the helix with its two corners, a point on its axis and a far point.
  const Provoker helix_cells = [] {
    const Psc psc = helix();
    return tbp_on_sites(psc, {psc.vertices[0], psc.vertices[400], {0, 0, 0.6}, {0, 5, 0.3}}, {0, 0, 0, 0}, false);
  };
  t["cell-meets-curve-in-several-arcs"] = helix_cells;
  t["facet-meets-curve-more-than-once"] = helix_cells;
  // (3,1) loop: a closed curve (a circle) inside one cell.
  t["cell-meets-curve-in-a-loop"] = [] {
    Psc psc;
    Curve circle;
    circle.closed = true;
    for (int i = 0; i < 24; ++i) {
      const double a = 2 * M_PI * i / 24;
      psc.vertices.push_back({0.5 * std::cos(a), 0.5 * std::sin(a), 0.05 * std::sin(3 * a)});
      circle.vertices.push_back(i);
    }
    psc.curves.push_back(circle);
    return tbp_on_sites(psc, {{0.01, 0.02, 0.03}}, {0});
  };
  // P2: two nested blobs bounding a shell, sampled on the outer one only.
  t["face-meets-non-incident-elements"] = [] {
    const auto r1 = [](double, double, double) { return 1.0; };
    const Psc outer = make_blob(2, r1, {1.0, 0.9, 0.8});
    const Psc inner = make_blob(2, r1, {0.5, 0.45, 0.4});
    Psc psc = outer;
    const int offset = static_cast<int>(psc.vertices.size());
    psc.vertices.insert(psc.vertices.end(), inner.vertices.begin(), inner.vertices.end());
    Patch in = inner.patches[0];
    for (auto& tri : in.triangles)
      for (int& v : tri) v += offset;
    in.volumes = {0, -1};
    psc.patches.push_back(in);
    const std::vector<Point3> pts(outer.vertices.begin(), outer.vertices.begin() + icosphere_vertices(1));
    return tbp_on_sites(psc, pts, std::vector<double>(pts.size(), 0.0), false);
  };
  return t;
}

}  // namespace delpsc::testing
