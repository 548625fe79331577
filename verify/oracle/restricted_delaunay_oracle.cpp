// The oracle by brute force: every finite simplex of the weighted Delaunay
// triangulation against every input piece (curve segment, patch triangle,
// volume) whose box its dual's box overlaps, each pair decided in exact
// integers (exact.h). Nothing here is shared with verify/check_tbp.cpp.
#include "verify/oracle/restricted_delaunay_oracle.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>

#include "psc/errors.h"
#include "verify/oracle/box_index.h"
#include "verify/oracle/exact.h"
#include "verify/oracle/weighted_delaunay.h"

namespace delpsc {
namespace {

using namespace oracle;

Scale common_scale(const Psc& psc, const std::vector<Point3>& points, const std::vector<double>& radii) {
  Scale s;
  for (const auto& p : psc.vertices)
    for (double v : p) s.cover_coordinate(v);
  for (const auto& p : points)
    for (double v : p) s.cover_coordinate(v);
  for (double r : radii) s.cover_squared(r * r);
  return s;
}

// The input in scaled integers, with boxes (in input units) to prefilter by.
struct ExactInput {
  struct Segment { HPoint a, b; int curve; };
  std::vector<ZVec> vertices;
  std::vector<Segment> segments;
  std::vector<std::array<int, 3>> triangles;  // vertex indices
  std::vector<int> triangle_patch;
  std::vector<Box> segment_boxes, triangle_boxes;
  std::vector<Box> volume_boxes;  // of the patches naming each volume
  std::array<ZVec, 8> domain_corners;  // of the box of every input vertex
  mutable std::vector<std::optional<Piece>> pieces;  // triangles as pieces, made when first needed

  const Piece& piece(int t) const {
    if (!pieces[t]) pieces[t] = triangle_piece(vertices[triangles[t][0]], vertices[triangles[t][1]], vertices[triangles[t][2]]);
    return *pieces[t];
  }
};

ExactInput exact_input(const Psc& psc, const Scale& scale) {
  ExactInput in;
  Box domain;
  for (const auto& p : psc.vertices) in.vertices.push_back(scale.point(p)), domain.add(p);
  for (size_t c = 0; c < psc.curves.size(); ++c) {
    const auto& cv = psc.curves[c].vertices;
    for (int i = 0; i < psc.curves[c].edge_count(); ++i) {
      const int a = cv[i], b = cv[(i + 1) % cv.size()];
      in.segments.push_back({at(in.vertices[a]), at(in.vertices[b]), static_cast<int>(c)});
      Box box;
      box.add(psc.vertices[a]), box.add(psc.vertices[b]);
      in.segment_boxes.push_back(box);
    }
  }
  in.volume_boxes.resize(psc.volumes.size());
  for (size_t p = 0; p < psc.patches.size(); ++p)
    for (const auto& t : psc.patches[p].triangles) {
      in.triangles.push_back(t);
      in.triangle_patch.push_back(static_cast<int>(p));
      Box box;
      for (int k : t) box.add(psc.vertices[k]);
      in.triangle_boxes.push_back(box);
      for (int vol : psc.patches[p].volumes)
        if (vol >= 0) in.volume_boxes[vol].add(box);
    }
  in.pieces.resize(in.triangles.size());
  for (int i = 0; i < 8; ++i)
    in.domain_corners[i] = scale.point({i & 1 ? domain.hi[0] : domain.lo[0], i & 2 ? domain.hi[1] : domain.lo[1],
                                        i & 4 ? domain.hi[2] : domain.lo[2]});
  return in;
}

// A point of the ray o + T d (T >= 0) past which the ray leaves every input
// piece behind: its projection on d passes every domain corner's. With
// o = x / w and T = t / w: t >= w max(0, max_c (c - o).d) / |d|^2 + w.
HPoint far_point(const HPoint& o, const ZVec& d, const ExactInput& in) {
  Z m = 0;
  for (const auto& c : in.domain_corners) m = std::max(m, Z(dot(o.w * c - o.x, d)));
  Z t;
  mpz_cdiv_q(t.get_mpz_t(), m.get_mpz_t(), Z(dot(d, d)).get_mpz_t());
  t += o.w;
  return {o.x + t * d, o.w};
}

// The triangulation's combinatorics: which cells share each facet and edge.
struct Combinatorics {
  std::map<std::array<int, 3>, std::vector<int>> facet_cells;  // finite facets -> their two cells
  std::map<std::array<int, 2>, std::vector<int>> edge_cells;   // finite edges -> the cells around them
  std::vector<std::vector<int>> neighbours;                    // per point, its Delaunay neighbours
};

Combinatorics combinatorics(const WeightedDelaunay& dt, size_t npoints) {
  Combinatorics cb;
  cb.neighbours.resize(npoints);
  for (size_t c = 0; c < dt.cells.size(); ++c) {
    const auto& v = dt.cells[c];
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      for (int k = 0, j = 0; k < 4; ++k)
        if (k != skip) f[j++] = v[k];
      std::sort(f.begin(), f.end());
      if (f[0] >= 0) cb.facet_cells[f].push_back(static_cast<int>(c));
    }
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (v[i] >= 0 && v[j] >= 0) cb.edge_cells[{std::min(v[i], v[j]), std::max(v[i], v[j])}].push_back(static_cast<int>(c));
  }
  for (const auto& [e, cells] : cb.edge_cells) {
    cb.neighbours[e[0]].push_back(e[1]);
    cb.neighbours[e[1]].push_back(e[0]);
  }
  return cb;
}

bool finite_cell(const std::array<int, 4>& c) { return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[3] >= 0; }

// The Voronoi edge of a finite facet: the segment between its cells'
// orthocenters or, on the hull, the ray from the finite cell's orthocenter
// away from that cell's fourth point, cut at the far point.
struct VoronoiEdge {
  HPoint p, q;
  ZVec direction;  // rays only (zero otherwise)
  Box box;
};

// Yes wins over Touch, Touch over No: a pair is undecided only when no input
// piece of the element is met transversally.
void merge(std::map<int, Meet>& per_element, int element, Meet m) {
  Meet& agg = per_element.try_emplace(element, Meet::No).first->second;
  if (m == Meet::Yes || (m == Meet::Touch && agg == Meet::No)) agg = m;
}

struct Oracle {
  const Psc& psc;
  Scale scale;
  std::vector<Site> sites;
  ExactInput in;
  BoxIndex segment_index, triangle_index;
  WeightedDelaunay dt;
  Combinatorics cb;
  std::vector<HPoint> ortho;  // per cell (finite ones only)
  std::vector<Box> ortho_box;
  std::map<std::array<int, 3>, VoronoiEdge> voronoi_edges;
  OracleComplex out;

  Oracle(const Psc& psc_, const std::vector<Point3>& points, const std::vector<double>& radii)
      : psc(psc_), scale(common_scale(psc_, points, radii)), in(exact_input(psc_, scale)),
        segment_index(in.segment_boxes), triangle_index(in.triangle_boxes), dt(weighted_delaunay(points, radii)) {
    for (size_t i = 0; i < points.size(); ++i) sites.push_back({scale.point(points[i]), scale.squared(radii[i] * radii[i])});
  }

  void undecided(std::vector<int> simplex, Stratum s, int id, std::string reason) {
    out.undecided.push_back({std::move(simplex), element_name(s, id), std::move(reason)});
  }

  void build_voronoi_edges();
  void judge_edges();
  void judge_triangles();
  void judge_tets();
  Box facet_box(const std::vector<int>& cells) const;
  Piece voronoi_facet(const std::array<int, 2>& e) const;
  Meet point_in_volume(const HPoint& o, const Box& ob, int volume);
};

void Oracle::build_voronoi_edges() {
  ortho.resize(dt.cells.size());
  ortho_box.resize(dt.cells.size());
  for (size_t c = 0; c < dt.cells.size(); ++c) {
    const auto& v = dt.cells[c];
    if (!finite_cell(v)) continue;
    ortho[c] = orthocenter(sites[v[0]], sites[v[1]], sites[v[2]], sites[v[3]]);
    ortho_box[c].add(ortho[c], scale.exponent());
  }
  for (const auto& [f, cells] : cb.facet_cells) {
    VoronoiEdge ve;
    const int c0 = cells.at(0), c1 = cells.at(1);
    if (finite_cell(dt.cells[c0]) && finite_cell(dt.cells[c1])) {
      ve.p = ortho[c0], ve.q = ortho[c1];
    } else {
      const int c = finite_cell(dt.cells[c0]) ? c0 : c1;
      int apex = -1;
      for (int k : dt.cells[c])
        if (k != f[0] && k != f[1] && k != f[2]) apex = k;
      const ZVec& a = sites[f[0]].p;
      ZVec n = cross(sites[f[1]].p - a, sites[f[2]].p - a);
      if (sgn(dot(n, sites[apex].p - a)) > 0) n = Z(-1) * n;
      ve.direction = n;
      ve.p = ortho[c];
      ve.q = far_point(ve.p, n, in);
    }
    ve.box.add(ve.p, scale.exponent()), ve.box.add(ve.q, scale.exponent());
    voronoi_edges[f] = ve;
  }
}

// A triangle is restricted to a patch when its Voronoi edge meets the patch.
void Oracle::judge_triangles() {
  for (const auto& [f, ve] : voronoi_edges) {
    ++out.delaunay_triangles;
    std::map<int, Meet> per_patch;
    triangle_index.visit(ve.box, [&, &ve = ve](int i) {
      ++out.exact_tests;
      merge(per_patch, in.triangle_patch[i], segment_meets_piece(ve.p, ve.q, in.piece(i)));
    });
    for (const auto& [patch, m] : per_patch) {
      if (m == Meet::Yes) out.patch_triangles[patch].insert(f);
      if (m == Meet::Touch)
        undecided({f[0], f[1], f[2]}, Stratum::Patch, patch,
                  "its Voronoi edge touches the patch only at a degenerate position (an end on it, a crossing on a "
                  "triangle's edge or vertex, or lying in a triangle's plane)");
    }
  }
}

// The Voronoi facet of edge {p, q}: the plane power_p = power_q, cut by
// power_r >= power_p for every other neighbour r of p or q (a regular
// triangulation's neighbours bound a cell).
Piece Oracle::voronoi_facet(const std::array<int, 2>& e) const {
  Piece facet{power_difference(sites[e[0]], sites[e[1]]), {}};
  for (int k : {0, 1})
    for (int r : cb.neighbours[e[k]])
      if (r != e[0] && r != e[1]) facet.sides.push_back(power_difference(sites[r], sites[e[0]]));
  return facet;
}

// A Voronoi facet's box: its vertices' boxes, open to infinity along its rays
// (the facet is their hull plus the cone of the ray directions).
Box Oracle::facet_box(const std::vector<int>& cells) const {
  Box box;
  for (int c : cells) {
    const auto& v = dt.cells[c];
    if (finite_cell(v)) {
      box.add(ortho_box[c]);
      continue;
    }
    std::array<int, 3> f;  // the hull facet of an infinite cell
    for (int k = 0, j = 0; k < 4; ++k)
      if (v[k] >= 0) f[j++] = v[k];
    std::sort(f.begin(), f.end());
    const ZVec& d = voronoi_edges.at(f).direction;
    for (int k = 0; k < 3; ++k) {
      if (sgn(d[k]) > 0) box.hi[k] = std::numeric_limits<double>::infinity();
      if (sgn(d[k]) < 0) box.lo[k] = -std::numeric_limits<double>::infinity();
    }
  }
  return box;
}

// An edge is restricted to a curve when its Voronoi facet meets the curve.
void Oracle::judge_edges() {
  for (const auto& [e, cells] : cb.edge_cells) {
    ++out.delaunay_edges;
    std::optional<Piece> facet;
    std::map<int, Meet> per_curve;
    segment_index.visit(facet_box(cells), [&, &e = e](int i) {
      ++out.exact_tests;
      if (!facet) facet = voronoi_facet(e);
      merge(per_curve, in.segments[i].curve, segment_meets_piece(in.segments[i].a, in.segments[i].b, *facet));
    });
    for (const auto& [curve, m] : per_curve) {
      if (m == Meet::Yes) out.curve_edges[curve].insert(e);
      if (m == Meet::Touch)
        undecided({e[0], e[1]}, Stratum::Curve, curve,
                  "its Voronoi facet touches the curve only at a degenerate position (a curve vertex on it, a "
                  "crossing on its boundary, or the curve lying in its plane)");
    }
  }
}

// Rays for the parity test: off every axis and every plane a CAD model
// likes, mostly along z or y so that their boxes stay thin in x (the sweep's axis).
const std::vector<ZVec>& parity_directions() {
  static const std::vector<ZVec> d = {{Z(3), Z(7), Z(1009)},   {Z(-5), Z(1013), Z(11)},  {Z(13), Z(-17), Z(-997)},
                                      {Z(-19), Z(-991), Z(-23)}, {Z(983), Z(29), Z(31)}, {Z(-977), Z(-37), Z(41)}};
  return d;
}

// Whether o lies in the (open) volume: on its boundary is Touch; otherwise the
// parity of the crossings of a ray with the patches that have the volume on
// exactly one side, by the first ray in parity_directions() that crosses no
// triangle at an edge, a vertex or in its plane.
Meet Oracle::point_in_volume(const HPoint& o, const Box& ob, int volume) {
  if (!ob.overlaps(in.volume_boxes[volume])) return Meet::No;
  auto sides = [&](int i) {
    const auto& vols = psc.patches[in.triangle_patch[i]].volumes;
    return (vols[0] == volume) + (vols[1] == volume);
  };
  bool on = false;
  triangle_index.visit(ob, [&](int i) { on = on || (sides(i) > 0 && on_piece(o, in.piece(i))); });
  if (on) return Meet::Touch;
  for (const ZVec& d : parity_directions()) {
    const HPoint f = far_point(o, d, in);
    Box sb;
    sb.add(ob), sb.add(f, scale.exponent());
    bool clean = true;
    int crossings = 0;
    triangle_index.visit(sb, [&](int i) {
      if (!clean || sides(i) != 1) return;
      ++out.exact_tests;
      const Meet m = segment_meets_piece(o, f, in.piece(i));
      if (m == Meet::Touch) clean = false;
      if (m == Meet::Yes) ++crossings;
    });
    if (clean) return crossings % 2 ? Meet::Yes : Meet::No;
  }
  return Meet::Touch;
}

// A tetrahedron is restricted to a volume when its Voronoi vertex lies in it.
void Oracle::judge_tets() {
  for (size_t c = 0; c < dt.cells.size(); ++c) {
    auto v = dt.cells[c];
    if (!finite_cell(v)) continue;
    ++out.delaunay_tets;
    std::sort(v.begin(), v.end());
    for (size_t vol = 0; vol < psc.volumes.size(); ++vol) {
      const Meet m = point_in_volume(ortho[c], ortho_box[c], static_cast<int>(vol));
      if (m == Meet::Yes) out.volume_tets[vol].insert(v);
      if (m == Meet::Touch)
        undecided({v[0], v[1], v[2], v[3]}, Stratum::Volume, static_cast<int>(vol),
                  "its Voronoi vertex lies on the volume's boundary, or every parity ray met a patch at an edge, a "
                  "vertex or in its plane");
    }
  }
}

}  // namespace

OracleComplex restricted_delaunay_oracle(const Psc& psc, const std::vector<Point3>& points,
                                         const std::vector<double>& radii) {
  if (points.size() != radii.size())
    throw InputError("mesh-weights", "points", "restricted_delaunay_oracle: " + std::to_string(points.size()) +
                                                   " points but " + std::to_string(radii.size()) + " radii");
  const auto t0 = std::chrono::steady_clock::now();
  Oracle o(psc, points, radii);
  o.out.curve_edges.resize(psc.curves.size());
  o.out.patch_triangles.resize(psc.patches.size());
  o.out.volume_tets.resize(psc.volumes.size());
  o.out.dimension = o.dt.dimension;
  o.out.hidden_points = o.dt.hidden;
  if (o.dt.dimension == 3) {
    o.cb = combinatorics(o.dt, points.size());
    o.build_voronoi_edges();
    o.judge_edges();
    o.judge_triangles();
    o.judge_tets();
  }
  o.out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return std::move(o.out);
}

}  // namespace delpsc
