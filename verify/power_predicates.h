// Exact predicates on a power diagram given by its weighted sites: which side
// of a bisector a point is on, which bisector a segment leaves a cell
// through (walks), whether a Voronoi edge meets a triangle and in which order
// it meets two. Plain doubles in, signs out; interval arithmetic first, exact
// rationals (GMP through CGAL) when the interval cannot decide. No CGAL types
// here.
//
// Degenerate positions are decided by one symbolic perturbation: every input
// point (segment ends, triangle corners, located points) is translated by
// delta = (e, e^2, e^3), e -> 0+, while the sites stay. Each predicate below is
// affine in delta, so a sign that is zero at e = 0 is the sign of the first
// nonzero coefficient of delta's x, y, z. The answers are those of one real
// configuration (the input moved by a tiny generic vector), hence consistent
// with each other; in it no Voronoi vertex lies on an input triangle, edge or
// vertex, no Voronoi edge meets an input edge or vertex, no input vertex lies
// on a bisector. `perturbed` counts the decisions the perturbation took.
#pragma once

#include <array>
#include <vector>

namespace delpsc {

// A weighted site: position and weight (the squared radius, as the power
// diagram uses it).
struct PowerSite {
  double x, y, z, w;
};

// Decisions the perturbation took, and residual ties it cannot break (sites
// whose bisectors are parallel and coincide: never in a regular triangulation).
struct PredicateStats {
  long perturbed = 0;
  long ties = 0;
};

// Sign of pow(x, u) - pow(x, c) at the perturbed x: negative when x is in
// u's side of their bisector. Zero only when u and c have the same centre.
int power_side(const PowerSite& u, const PowerSite& c, const std::array<double, 3>& x, PredicateStats* stats);

// One step of the walk along segment a->b. Precondition: some point of the
// segment lies in cur's (closed) power cell, and `others` holds cur's
// neighbours in the regular triangulation (so the cell is cut out by their
// bisectors). Returns the index into `others` of the site whose bisector
// the segment crosses first on leaving cur's cell, i.e. the cell it enters
// next, or -1 when b lies in cur's cell. Exact and perturbed; a residual tie
// goes to the lowest index and is counted.
int power_walk_step(const PowerSite& cur, const std::vector<PowerSite>& others, const std::array<double, 3>& a,
                    const std::array<double, 3>& b, PredicateStats* stats);

// Where the Voronoi edge of sites p, q, r (the points of equal power to the
// three, no farther in power from them than from s0 and, when given, s1:
// the apices of the two Delaunay tetrahedra on triangle pqr; without s1 the
// edge is a ray) meets triangle abc, exactly and perturbed: Hit (in the
// triangle's interior, between the edge's ends) or Miss. Boundary is left
// for a residual zero, which the perturbation excludes for proper triangles.
struct EdgeTriangleCrossing {
  enum Kind { Miss, Hit, Boundary } kind = Miss;
  bool perturbed = false;     // some sign was zero before the perturbation
  std::array<double, 3> x{};  // the crossing point, rounded (Hit and Boundary)
};
EdgeTriangleCrossing voronoi_edge_meets_triangle(const PowerSite& p, const PowerSite& q, const PowerSite& r,
                                                 const PowerSite& s0, const PowerSite* s1, const std::array<double, 3>& a,
                                                 const std::array<double, 3>& b, const std::array<double, 3>& c);

// The order along the Voronoi edge of p, q, r, from its end at the apex s0
// towards the other, of its crossings with the planes of triangles t and u
// (perturbed): negative when t's comes first. Zero only when both triangles
// lie in one plane (they cannot both be hit then).
int compare_along_voronoi_edge(const PowerSite& p, const PowerSite& q, const PowerSite& r, const PowerSite& s0,
                               const std::array<std::array<double, 3>, 3>& t,
                               const std::array<std::array<double, 3>, 3>& u, PredicateStats* stats);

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
// A box certain to hold that exact point (lo <= x <= hi per coordinate).
struct PointBounds {
  std::array<double, 3> lo{}, hi{};
};
PointBounds voronoi_line_point_bounds(const PowerSite& p, const PowerSite& q, const PowerSite& r,
                                      const std::array<double, 3>& m);

// True when a, b, c are collinear (or coincide), exactly.
bool points_collinear(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c);

}  // namespace delpsc
