// tbp at degenerate positions, each decided by the perturbation of
// power_predicates.h: the input translated by delta = (e, e^2, e^3), e -> 0+,
// so a flat patch in z = 0 sits at z = e^3, just above. Every verdict below
// is worked out by hand for that translated input.
//
// Sites of the first two fixtures: p1 = (0,0,1), p2 = (0,0,-1), p3 = (1,0,0),
// p4 = (0,1,0), weights 0. Their one Voronoi vertex is the origin (all four at
// distance 1), exactly on the patch z = 0. Its four rays: dual to (p1,p3,p4)
// along (1,1,1), up through the patch; dual to (p2,p3,p4) along (1,1,-1),
// down; dual to (p1,p2,p4) along (-1,0,0) and to (p1,p2,p3) along (0,-1,0),
// both lying in the patch's plane, as does the Voronoi facet of (p1, p2)
// (the plane z = 0). In the plane z = h > 0 the cells are p1: x < h, y < h;
// p3: x > h, x > y; p4: y > h, y > x (p2's cell is z < 0). So the restricted
// Delaunay complex of the moved patch is the triangle (p1,p3,p4) alone, and
// each curve runs through two cells.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "verify/verify.h"

namespace delpsc {
namespace {

using testing::describe;

const std::vector<Point3> kTetSites = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}};

// A flat patch in z = 0 with the given corners (polygon vertices, counter-
// clockwise, each a corner) plus extra vertices, and triangles; one curve per side.
Psc flat_patch(const std::vector<Point3>& vertices, const std::vector<int>& corner_ids,
               const std::vector<std::array<int, 3>>& triangles) {
  Psc psc;
  psc.vertices = vertices;
  psc.corners = corner_ids;
  for (size_t k = 0; k < corner_ids.size(); ++k) {
    Curve c;
    c.vertices = {corner_ids[k], corner_ids[(k + 1) % corner_ids.size()]};
    psc.curves.push_back(c);
  }
  Patch p;
  p.triangles = triangles;
  psc.patches.push_back(p);
  return psc;
}

// The mesh of exactly the given simplices (the worked-out complex).
StratifiedMesh hand_mesh(const std::vector<Point3>& sites, const std::vector<std::pair<std::array<int, 2>, int>>& edges,
                         const std::vector<std::array<int, 3>>& triangles) {
  StratifiedMesh m;
  m.points = sites;
  m.weights.assign(sites.size(), 0.0);
  m.has_weights = true;
  m.point_dimension.assign(sites.size(), -1);
  for (const auto& [e, curve] : edges) m.edges.push_back({e, curve});
  for (const auto& t : triangles) m.triangles.push_back({t, 0});
  return m;
}

const CheckResult& tbp_of(const VerifyReport& r) { return r.checks.at(0); }

VerifyReport run_tbp_check(const Psc& psc, const StratifiedMesh& m) {
  VerifyOptions o;
  o.checks = {"tbp"};
  o.max_findings = 100;
  return verify_mesh(psc, m, o);
}

void expect_decided(const CheckResult& t) {
  EXPECT_TRUE(t.undecided_reasons.empty()) << describe(t);
  for (const char* f : {"walk_ties", "boundary_crossings", "volume_label_conflicts", "undecided_k2_j2", "undecided_k2_j3",
                        "undecided_k3_j2", "undecided_k3_j3"})
    EXPECT_EQ(t.figure(f), 0.0) << f << "\n" << describe(t);
  EXPECT_GT(t.figure("perturbed_decisions"), 0.0) << describe(t);
}

// A Voronoi vertex inside an input triangle, and two Voronoi edges and a
// Voronoi facet in the patch's plane. Corners A = (-2,-1.5) (cell p1: also
// on the bisector of p1 and p2, a located tie), B = (3,-1) (p3), C = (-1,3)
// (p4). AB runs p1 -> p3, BC p3 -> p4 (at (1,1)), CA p4 -> p1: the restricted
// complex is the triangle (p1,p3,p4) and the edges (p1,p3), (p3,p4), (p1,p4);
// every cell meets the patch in a disk and one corner: tbp passes.
TEST(TbpDegenerate, VoronoiVertexOnAPatchAndEdgesInItsPlane) {
  const Psc psc = flat_patch({{-2, -1.5, 0}, {3, -1, 0}, {-1, 3, 0}}, {0, 1, 2}, {{0, 1, 2}});
  const auto rdc = restricted_delaunay_complex(psc, kTetSites, {0, 0, 0, 0});
  ASSERT_EQ(rdc.triangles.size(), 1u);
  EXPECT_EQ(rdc.triangles[0].v, (std::array<int, 3>{0, 2, 3}));
  const auto mesh = hand_mesh(kTetSites, {{{0, 2}, 0}, {{2, 3}, 1}, {{0, 3}, 2}}, {{0, 2, 3}});
  const auto r = run_tbp_check(psc, mesh);
  const auto& t = tbp_of(r);
  EXPECT_EQ(t.status, CheckStatus::Pass) << describe(t);
  expect_decided(t);
}

// A Voronoi vertex on an input edge: the same sites, the patch A B M C split
// along A M, which runs through the origin (A = (-2,-1), M = (1.5,0.75) on
// the curve from B to C). The ray along (1,1,1) meets the moved plane at
// (h,h,h), which is (-e, -e^2) + O(e^3) from the origin in the input's own
// frame: left of A -> M, in triangle A M C only. Walking A M, the cells are
// p1 then p3 (the moved edge passes the triple point on p3's side). Same
// complex as above, with BC's curve B M C.
TEST(TbpDegenerate, VoronoiEdgeThroughAnInputEdge) {
  const Psc base = flat_patch({{-2, -1, 0}, {3, -1, 0}, {-1, 3, 0}, {1.5, 0.75, 0}}, {0, 1, 2}, {{0, 1, 3}, {0, 3, 2}});
  Psc psc = base;
  psc.curves[1].vertices = {1, 3, 2};
  const auto rdc = restricted_delaunay_complex(psc, kTetSites, {0, 0, 0, 0});
  ASSERT_EQ(rdc.triangles.size(), 1u);
  EXPECT_EQ(rdc.triangles[0].v, (std::array<int, 3>{0, 2, 3}));
  const auto mesh = hand_mesh(kTetSites, {{{0, 2}, 0}, {{2, 3}, 1}, {{0, 3}, 2}}, {{0, 2, 3}});
  const auto r = run_tbp_check(psc, mesh);
  const auto& t = tbp_of(r);
  EXPECT_EQ(t.status, CheckStatus::Pass) << describe(t);
  expect_decided(t);
  // (p1,p3) on ABM and on AMC (the moved AM crosses x = h at y = -e/2), (p3,p4) and (p1,p4) on AMC.
  EXPECT_EQ(t.figure("facet_triangle_segments"), 4.0) << describe(t);
}

// Four cocircular samples a = (1,0,0), b = (0,1,0), c = (-1,0,0),
// d = (0,-1,0) on the flat face z = 0, with apices (0,0,2) and (0,0,-3): each
// apex is cospherical with the four, and CGAL's perturbation picks one
// diagonal of abcd for both pyramids. The two Voronoi edges of that
// diagonal's triangles both run along the z axis between the two
// orthocenters and cross the face at the origin (inside one triangle of the
// fan around (0.5,0.25)); the diagonal's own Voronoi facet has no area. The
// face is a square with corners (3,1), (-1,3), (-3,-1), (1,-3), one in each
// of a, b, c, d's cells. Restricted: the two triangles of the diagonal and
// the square's four sides ab, bc, cd, da; tbp passes.
TEST(TbpDegenerate, FourCocircularSamplesOnAFlatFace) {
  const Psc psc = flat_patch({{3, 1, 0}, {-1, 3, 0}, {-3, -1, 0}, {1, -3, 0}, {0.5, 0.25, 0}}, {0, 1, 2, 3},
                             {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}});
  const std::vector<Point3> sites = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 2}, {0, 0, -3}};
  const auto rdc = restricted_delaunay_complex(psc, sites, std::vector<double>(6, 0.0));
  ASSERT_EQ(rdc.triangles.size(), 2u) << describe(*verify_mesh(psc, rdc).find("tbp"));
  std::set<int> used;
  for (const auto& tr : rdc.triangles)
    for (int v : tr.v) used.insert(v);
  EXPECT_EQ(used, (std::set<int>{0, 1, 2, 3}));  // the square, split by a diagonal
  ASSERT_EQ(rdc.edges.size(), 4u);
  std::set<std::array<int, 2>> sides;
  for (const auto& e : rdc.edges) sides.insert(e.v);
  EXPECT_EQ(sides, (std::set<std::array<int, 2>>{{0, 1}, {1, 2}, {2, 3}, {0, 3}}));
  std::vector<std::array<int, 3>> tris;
  for (const auto& tr : rdc.triangles) tris.push_back(tr.v);
  const auto mesh = hand_mesh(sites, {{{0, 1}, 0}, {{1, 2}, 1}, {{2, 3}, 2}, {{0, 3}, 3}}, tris);
  const auto r = run_tbp_check(psc, mesh);
  const auto& t = tbp_of(r);
  EXPECT_EQ(t.status, CheckStatus::Pass) << describe(t);
  for (const char* f : {"walk_ties", "boundary_crossings", "undecided_k2_j2", "undecided_k3_j2"})
    EXPECT_EQ(t.figure(f), 0.0) << f << "\n" << describe(t);
}

}  // namespace
}  // namespace delpsc
