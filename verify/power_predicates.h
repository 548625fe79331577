// Exact predicates on a power diagram given by its weighted sites: which
// bisector a segment leaves a cell through (walks), and whether a Voronoi
// edge meets a triangle. Plain doubles in, signs out; interval arithmetic
// first, exact rationals (GMP through CGAL) when the interval cannot decide.
// No CGAL types here.
#pragma once

#include <array>
#include <vector>

namespace delpsc {

// A weighted site: position and weight (the squared radius, as the power
// diagram uses it).
struct PowerSite {
  double x, y, z, w;
};

// One step of the walk along segment a->b. Precondition: some point of the
// segment lies in cur's (closed) power cell, and `others` holds cur's
// neighbours in the regular triangulation (so the cell is cut out by their
// bisectors). Returns the index into `others` of the site whose bisector
// the segment crosses first on leaving cur's cell, i.e. the cell it enters
// next, or -1 when b lies in cur's cell. Every sign is exact. Ties (the
// segment passes exactly through a Voronoi edge or vertex) go to the lowest
// index and are counted in *ties; b exactly on a bisector counts as inside.
int power_walk_step(const PowerSite& cur, const std::vector<PowerSite>& others, const std::array<double, 3>& a,
                    const std::array<double, 3>& b, int* ties);

// Where the Voronoi edge of sites p, q, r (the points of equal power to the
// three, no farther in power from them than from s0 and, when given, s1:
// the apices of the two Delaunay tetrahedra on triangle pqr; without s1 the
// edge is a ray) meets triangle abc, exactly.
struct EdgeTriangleCrossing {
  enum Kind { Miss, Hit, Boundary } kind = Miss;  // Boundary: on an edge or vertex of abc, or at an end of the edge
  std::array<double, 3> x{};                       // the crossing point, rounded (Hit and Boundary)
};
EdgeTriangleCrossing voronoi_edge_meets_triangle(const PowerSite& p, const PowerSite& q, const PowerSite& r,
                                                 const PowerSite& s0, const PowerSite* s1, const std::array<double, 3>& a,
                                                 const std::array<double, 3>& b, const std::array<double, 3>& c);

// The orthocenter of four sites (the point of equal power to all four),
// rounded from an interval evaluation when the intervals are narrow and from
// exact rationals otherwise. CGAL's robust construction only promises a point
// inside the orthosphere, which on a sliver can be far off: the rounded
// Voronoi edges the exact tests start from must start in the right place.
// Precondition: the four centres are not coplanar.
std::array<double, 3> power_orthocenter(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s);

// The point of the line of equal power to three sites (which holds their
// Voronoi edge; it runs along the normal of the centres' plane) nearest to m.
// Rounded like power_orthocenter. Precondition: the centres are not collinear.
std::array<double, 3> voronoi_line_point(const PowerSite& p, const PowerSite& q, const PowerSite& r,
                                         const std::array<double, 3>& m);

// True when a, b, c are collinear (or coincide), exactly.
bool points_collinear(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c);

}  // namespace delpsc
