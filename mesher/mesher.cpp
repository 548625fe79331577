// DelPSC on CGAL's Regular_triangulation_3: Mesh2Complex (restricted
// triangles kept per facet, Disk Condition, size refinement, ball refinement)
// and Mesh3Complex (orthocenters of skinny tets in volumes). The one
// CGAL-heavy translation unit of the mesher.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <queue>
#include <set>
#include <unordered_map>
#if defined(__GLIBC__)
#include <malloc.h>  // malloc_trim
#endif

#include <boost/container/small_vector.hpp>

#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Robust_weighted_circumcenter_filtered_traits_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "mesher/apex_sizing.h"
#include "mesher/ball_topology.h"
#include "mesher/delpsc_mesher.h"
#include "mesher/disk_condition.h"
#include "mesher/domain.h"
#include "mesher/protection.h"
#include "psc/errors.h"
#include "psc/incidence.h"

namespace delpsc {
namespace mesher {
namespace {

using Traits = CGAL::Robust_weighted_circumcenter_filtered_traits_3<K>;
using WP = Traits::Weighted_point_3;
// The vertex: CGAL's Regular_triangulation_vertex_base_3 with the mesher's
// id in the tail padding of the TDS base (after its cell handle and flag),
// 48 bytes instead of 56. The id defaults to -1: CGAL leaves a plain int
// uninitialised (the infinite vertex), which would make runs differ.
template <class DSVb = CGAL::Triangulation_ds_vertex_base_3<>>
class MesherVertex : public DSVb {
 public:
  using typename DSVb::Cell_handle;
  using Geom_traits = Traits;
  using Point = Traits::Weighted_point_3;
  template <class TDS2>
  struct Rebind_TDS {
    using Other = MesherVertex<typename DSVb::template Rebind_TDS<TDS2>::Other>;
  };
  MesherVertex() : DSVb() {}
  explicit MesherVertex(const Point& p) : DSVb(), p_(p) {}
  MesherVertex(const Point& p, Cell_handle c) : DSVb(c), p_(p) {}
  explicit MesherVertex(Cell_handle c) : DSVb(c), p_() {}
  const Point& point() const { return p_; }
  Point& point() { return p_; }
  void set_point(const Point& p) { p_ = p; }
  // v->info().id: read as the Info of a vertex with info.
  MesherVertex& info() { return *this; }
  const MesherVertex& info() const { return *this; }

  int id = -1;  // index into Mesher::records_

 private:
  Point p_;
};
using Vb = MesherVertex<>;
// Hidden points are discarded: an empty container in their place keeps 24
// bytes of std::list out of every cell.
struct NoHiddenPoints {
  using iterator = Traits::Weighted_point_3*;
  using const_iterator = const Traits::Weighted_point_3*;
  iterator begin() { return nullptr; }
  iterator end() { return nullptr; }
  const_iterator begin() const { return nullptr; }
  const_iterator end() const { return nullptr; }
};
using Cb0 = CGAL::Regular_triangulation_cell_base_3<Traits, CGAL::Triangulation_cell_base_3<Traits>,
                                                    CGAL::Discard_hidden_points, NoHiddenPoints>;
// The mesher's data per cell, as members of the cell itself rather than one
// Info struct (Triangulation_cell_base_with_info_3): the two flag bytes and
// the label then fill the tail padding of CGAL's base (4 + 4 handles, the
// TDS's conflict byte, the empty hidden-point container), and a cell takes
// 96 bytes instead of 112. The cells are the mesher's largest structure.
template <class Base>
class MesherCell : public Base {
 public:
  using typename Base::Cell_handle;
  using typename Base::Vertex_handle;
  template <class TDS2>
  struct Rebind_TDS {
    using Other = MesherCell<typename Base::template Rebind_TDS<TDS2>::Other>;
  };
  MesherCell() : Base() {}
  MesherCell(Vertex_handle v0, Vertex_handle v1, Vertex_handle v2, Vertex_handle v3) : Base(v0, v1, v2, v3) {}
  MesherCell(Vertex_handle v0, Vertex_handle v1, Vertex_handle v2, Vertex_handle v3, Cell_handle n0,
             Cell_handle n1, Cell_handle n2, Cell_handle n3)
      : Base(v0, v1, v2, v3, n0, n1, n2, n3) {}
  // c->info().id etc.: the fields read as the Info of a cell with info.
  MesherCell& info() { return *this; }
  const MesherCell& info() const { return *this; }

  // Bit i: the facet opposite vertex i may be restricted (set whenever it
  // becomes so, on both of its cells; never cleared while the cell lives),
  // so only these facets need a look in the table.
  unsigned char maybe_restricted = 0;
  bool has_ortho = false;
  int id = -2;  // the volume label (Mesh3Complex), -1 outside, -2 not yet known
  // The orthocenter is cached per cell, computed from the vertices sorted by
  // id: CGAL's own vertex order inside a cell may differ between runs and
  // move the last bits.
  K::Point_3 ortho;
};
using Cb = MesherCell<Cb0>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
static_assert(sizeof(Tds::Cell) <= 96, "the cell's fields no longer fit CGAL's tail padding");
static_assert(sizeof(Tds::Vertex) <= 48, "the vertex id no longer fits CGAL's tail padding");
using RT = CGAL::Regular_triangulation_3<Traits, Tds>;
using VH = RT::Vertex_handle;
using CH = RT::Cell_handle;
using Facet = RT::Facet;
using Key = std::array<int, 3>;
using Clock = std::chrono::steady_clock;

// Frees a container's storage (`x = {}` would assign an empty initializer
// list: cleared, its capacity kept).
template <class T>
void release(T& x) {
  T().swap(x);
}

// What the refinement freed is scattered through the heap (hash nodes,
// deque blocks, the queues' blocks): no hole fits an output array, which
// would go on top of it. output() gives the free pages back to the system
// before allocating each of them.
void give_back_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

// Where a vertex lives: -1 a far-away box point, 0 corner, 1 curve, 2 patch,
// 3 volume.
// 64 bytes: the Disk Condition's VertexTraits are kept per input element
// (Mesher::traits_of), not per vertex.
struct VertexRecord {
  Point3 p;
  double w = 0;
  double order = 0;  // position along the element, for the output numbering
  int dim = -1;
  int element = -1;
  int ball = -1;     // index into Protection::balls(), for weighted points
  VH vh;
};

// One patch met by a facet's dual: the input triangle met and the point x
// realising size(t, sigma), which is Mesher::hit_size() (not kept: the
// table of restricted facets is, after the cells, the largest structure).
struct Hit {
  int patch;
  int tri;
  Point3 x;
};
// The hits of one facet, by patch. Nearly every restricted facet meets one
// patch: that hit lives inline, two or more live on the heap. 40 bytes (a
// small_vector<Hit, 1> takes 56): a node of the restricted facets' table
// then takes 72 bytes, 80 with malloc's header (was 112).
class Hits {
 public:
  Hits() = default;
  Hits(Hits&& o) noexcept : one_(o.one_), many_(std::move(o.many_)) { o.one_.patch = -1; }
  Hits& operator=(Hits&& o) noexcept {
    one_ = o.one_;
    many_ = std::move(o.many_);
    o.one_.patch = -1;
    return *this;
  }
  Hits(const Hits&) = delete;
  Hits& operator=(const Hits&) = delete;

  size_t size() const { return many_ ? many_->size() : one_.patch >= 0 ? 1 : 0; }
  bool empty() const { return size() == 0; }
  Hit* begin() { return many_ ? many_->data() : &one_; }
  Hit* end() { return begin() + size(); }
  const Hit* begin() const { return many_ ? many_->data() : &one_; }
  const Hit* end() const { return begin() + size(); }
  const Hit& operator[](size_t i) const { return begin()[i]; }
  void push_back(const Hit& h) {  // h.patch >= 0
    if (many_) many_->push_back(h);
    else if (one_.patch < 0) one_ = h;
    else many_ = std::make_unique<std::vector<Hit>>(std::vector<Hit>{one_, h});
  }

 private:
  Hit one_{-1, -1, {0, 0, 0}};  // patch -1: no hit inline
  std::unique_ptr<std::vector<Hit>> many_;
};

bool same_patches(const Hits& a, const Hits& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].patch != b[i].patch) return false;
  return true;
}

class Mesher {
 public:
  Mesher(const Psc& psc, const MeshParameters& params)
      : psc_(psc),
        params_(params),
        start_(Clock::now()),
        inc_(derive_incidences(psc)),
        domain_(psc, inc_),
        ball_topology_(psc) {
    box_ = bounding_box(psc.vertices);
    diag_ = box_.diagonal();
    lambda_ = params.lambda > 0 ? params.lambda : params.lambda_rel * diag_;
    result_.stats.lambda = lambda_;
    // 1e-10: the intervals of well-shaped cells are far narrower; on
    // fandisk about one orthocenter in three then goes exact.
    ortho_tolerance_ = 1e-10;
    mid_ = {0.5 * (box_.min[0] + box_.max[0]), 0.5 * (box_.min[1] + box_.max[1]), 0.5 * (box_.min[2] + box_.max[2])};
    // Voronoi edges near the surface are about lambda long.
    domain_.build_grid(lambda_);
    apexes_ = find_apexes(psc, inc_);
    // The Disk Condition's traits of the points on each element.
    corner_traits_.resize(psc.corners.size());
    for (size_t k = 0; k < psc.corners.size(); ++k) {
      VertexTraits& t = corner_traits_[k];
      t.on_d1 = true;
      t.patches = inc_.corner_patches[k];
      for (int s : t.patches)
        for (int cv : inc_.patch_curves[s])
          if (inc_.curve_corners[cv][0] == static_cast<int>(k) || inc_.curve_corners[cv][1] == static_cast<int>(k)) {
            t.boundary_patches.push_back(s);
            break;
          }
    }
    curve_traits_.resize(psc.curves.size());
    for (size_t c = 0; c < psc.curves.size(); ++c) {
      VertexTraits& t = curve_traits_[c];
      t.on_d1 = true;
      t.patches = inc_.curve_patches[c];
      for (int s : t.patches)
        if (std::binary_search(inc_.patch_curves[s].begin(), inc_.patch_curves[s].end(), static_cast<int>(c)))
          t.boundary_patches.push_back(s);
    }
    patch_traits_.resize(psc.patches.size());
    for (size_t p = 0; p < psc.patches.size(); ++p) patch_traits_[p].patches = {static_cast<int>(p)};
  }

  MeshResult run();

 private:
  // --- budgets and progress
  bool out_of_budget() {
    if (!budget_message_.empty()) return true;
    if (static_cast<long>(records_.size()) >= params_.max_vertices) {
      budget_message_ = "vertex budget of " + std::to_string(params_.max_vertices) + " reached";
      return true;
    }
    if ((++ticks_ & 63) == 0) {
      const double t = seconds();
      if (t > params_.time_limit_s) {
        budget_message_ = "time budget of " + std::to_string(params_.time_limit_s) + " s reached";
        return true;
      }
      if (params_.progress && t - last_progress_ > 0.25) {
        last_progress_ = t;
        params_.progress(MeshProgress{phase_, static_cast<long>(records_.size()), t});
      }
    }
    return false;
  }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // --- the triangulation
  void rebuild(const std::vector<VertexRecord>& keep);
  int add_record(VertexRecord r) {
    r.vh = VH();
    records_.push_back(std::move(r));
    return static_cast<int>(records_.size()) - 1;
  }
  bool is_far(VH v) const { return v->info().id < 0 || records_[v->info().id].dim < 0; }
  // The Disk Condition's view of vertex q: its ball's element's (corner,
  // curve or patch), else its patch's (a surface sample), else none (volume
  // and far-away points).
  const VertexTraits& traits_of(int q) const {
    const VertexRecord& r = records_[q];
    if (r.ball >= 0) {
      const Ball& b = protection_->balls()[r.ball];
      return b.dim == 0 ? corner_traits_[b.element] : b.dim == 1 ? curve_traits_[b.element] : patch_traits_[b.element];
    }
    if (r.dim == 2) return patch_traits_[r.element];
    return no_traits_;
  }
  Key key_of(const Facet& f) const {
    Key k;
    int n = 0;
    for (int j = 0; j < 4; ++j)
      if (j != f.second) k[n++] = f.first->vertex(j)->info().id;
    std::sort(k.begin(), k.end());
    return k;
  }
  bool finite_facet(const Facet& f) const {
    for (int j = 0; j < 4; ++j)
      if (j != f.second && rt_.is_infinite(f.first->vertex(j))) return false;
    return true;
  }
  P3 ortho(CH c) const {
    auto& l = c->info();
    if (!l.has_ortho) {
      std::array<VH, 4> v{c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)};
      std::sort(v.begin(), v.end(), [](VH a, VH b) { return a->info().id < b->info().id; });
      // The robust construction wants positive orientation; otherwise its
      // fast path always fails over to exact arithmetic.
      if (CGAL::orientation(v[0]->point().point(), v[1]->point().point(), v[2]->point().point(),
                            v[3]->point().point()) == CGAL::NEGATIVE)
        std::swap(v[2], v[3]);
      l.ortho = accurate_orthocenter(v[0]->point(), v[1]->point(), v[2]->point(), v[3]->point());
      l.has_ortho = true;
    }
    return l.ortho;
  }
  // The orthocenter to within ortho_tolerance_ (certified by interval
  // arithmetic), exact where the intervals are wider. CGAL's robust
  // construction only promises a point inside the orthosphere: on a sliver
  // (four nearly cocircular surface samples) that can be far from the true
  // orthocenter, on the wrong side of the patch, and the restricted facets
  // come out wrong.
  P3 accurate_orthocenter(const WP& p, const WP& q, const WP& r, const WP& s) const;
  double ortho_tolerance_ = 0;  // relative to diag_ + the distance from mid_
  Point3 mid_{0, 0, 0};         // the centre of the input's bounding box
  mutable long exact_orthocenters_ = 0;
  Hits restrict_facet(const Facet& f) const;
  // size(t, sigma) of a hit of the facet with vertex ids k: the power
  // distance from h.x to the facet's lowest-id vertex (restrict_facet()'s
  // arithmetic, so the same double).
  double hit_size(const Key& k, const Hit& h) const {
    const VertexRecord& r = records_[k[0]];
    const double s2 = CGAL::to_double(CGAL::squared_distance(to_cgal(h.x), to_cgal(r.p))) - r.w * r.w;
    return std::sqrt(std::max(0.0, s2));
  }
  using OldFacets = std::vector<std::pair<Key, Hits>>;
  void store_facet(const Facet& f, OldFacets* old, std::vector<Key>* done);
  void mark_dirty(int v) {
    if (v < 0 || records_[v].dim < 0) return;
    if (!in_dirty_[v]) in_dirty_[v] = true, dirty_.push(v);
  }
  // Inserts an unweighted point whose conflict zone is known.
  VH insert_in_zone(const Point3& x, const VertexRecord& rec, const std::vector<CH>& cells,
                    const Facet& boundary, bool* surface_changed);
  VH insert_point(const Point3& x, const VertexRecord& rec, CH hint, bool* surface_changed);

  // --- Mesh2Complex
  std::vector<UmbrellaTriangle> umbrella(int v, std::vector<std::pair<Key, const Hit*>>* hits) const;
  enum class Outcome { Inserted, BallRefined, Skipped, Failed };
  Outcome try_insert_surface_point(const Hit& h, const Key& facet, CH hint, bool disk);
  bool mesh2();
  bool repairs_cannot_help(int v);
  int seed_empty_patches();
  // --- Mesh3Complex
  void label_cells();
  bool mesh3(bool* surface_changed);
  bool near_protecting_ball(const Point3& x) const;
  // --- output
  void output();

  const Psc& psc_;
  const MeshParameters& params_;
  Clock::time_point start_;  // before the incidences and AABB trees: their building counts
  Incidences inc_;
  Domain domain_;
  BallTopology ball_topology_;
  Box3 box_;
  double diag_ = 1, lambda_ = 1;
  std::vector<Apex> apexes_;  // cone apexes: the size bound shrinks towards them
  double size_bound(const Point3& x) const {
    return apexes_.empty() ? lambda_ : apex_size_bound(apexes_, x, lambda_);
  }
  std::string phase_ = "protection";
  std::string budget_message_;
  long ticks_ = 0;
  double last_progress_ = 0;

  std::unique_ptr<Protection> protection_;
  RT rt_;
  // A deque: it grows by blocks, never to twice its size with the old
  // array still held, as a vector does.
  using Records = std::deque<VertexRecord>;
  Records records_;
  std::vector<VertexTraits> corner_traits_, curve_traits_;
  std::vector<VertexTraits> patch_traits_;  // per patch: {patches = {p}}
  VertexTraits no_traits_;
  // Restricted facets by vertex ids, with a cell holding the facet (a locate
  // hint). Hashed: nothing iterates it in an order that reaches the output
  // (output() sorts what it collects).
  struct Entry {
    Hits hits;
    CH cell;
  };
  // noexcept: the table then keeps no hash code in its nodes.
  struct KeyHash {
    size_t operator()(const Key& k) const noexcept {
      uint64_t h = 1469598103934665603ull;
      for (int x : k) h = (h ^ static_cast<uint32_t>(x)) * 1099511628211ull;
      return static_cast<size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_map<Key, Entry, KeyHash> restricted_;
  void erase_restricted(std::unordered_map<Key, Entry, KeyHash>::iterator it) { restricted_.erase(it); }
  mutable std::vector<CH> umbrella_cells_;  // scratch of umbrella()
  bool surface_changed_ = false;
  // Scratch of the insertions, kept from one to the next: the conflict zone
  // and the restricted facets it removes.
  std::vector<Facet> conflict_boundary_, conflict_internal_;
  std::vector<CH> conflict_cells_;
  OldFacets old_;
  std::vector<CH> star_;
  mutable std::vector<std::pair<P3, int>> points_;  // scratch of restrict_facet()
  std::vector<int> starved_;  // points of D1 with no triangle of a patch they lie on
  std::priority_queue<int, std::vector<int>, std::greater<int>> dirty_;  // lowest id first
  std::vector<char> in_dirty_;
  // Max-size first; ties by key (deterministic).
  using SizeItem = std::pair<double, Key>;
  std::priority_queue<SizeItem> size_queue_;
  // Per protecting ball (index into balls()), whether its neighbourhood
  // passed repairs_cannot_help()'s test: -1 not asked yet, 0 no, 1 yes.
  std::vector<signed char> ball_settled_;
  double ball_grid_cell_ = 1;
  struct CellHash {
    size_t operator()(const std::array<long, 3>& c) const {
      return static_cast<size_t>((c[0] * 73856093L) ^ (c[1] * 19349663L) ^ (c[2] * 83492791L));
    }
  };
  // Looked up only (never iterated): hashed.
  std::unordered_map<std::array<long, 3>, std::vector<int>, CellHash> ball_grid_;
  MeshResult result_;
};

P3 Mesher::accurate_orthocenter(const WP& p, const WP& q, const WP& r, const WP& s) const {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    using I = CGAL::Interval_nt<false>;
    I nx, ny, nz, den;
    CGAL::determinants_for_weighted_circumcenterC3(
        I(p.x()), I(p.y()), I(p.z()), I(p.weight()), I(q.x()), I(q.y()), I(q.z()), I(q.weight()), I(r.x()), I(r.y()),
        I(r.z()), I(r.weight()), I(s.x()), I(s.y()), I(s.z()), I(s.weight()), nx, ny, nz, den);
    if (den.inf() > 0 || den.sup() < 0) {
      const I inv = I(1) / (I(2) * den);
      const I x = I(p.x()) + nx * inv, y = I(p.y()) - ny * inv, z = I(p.z()) + nz * inv;
      // Far from the domain (cells of the far-away box) an error relative to
      // the distance moves the crossings near the domain no more.
      const double far = std::max({std::abs(x.inf() - mid_[0]), std::abs(y.inf() - mid_[1]), std::abs(z.inf() - mid_[2])});
      const double tol = ortho_tolerance_ * (diag_ + far);
      if (x.sup() - x.inf() <= tol && y.sup() - y.inf() <= tol && z.sup() - z.inf() <= tol)
        return P3(0.5 * (x.inf() + x.sup()), 0.5 * (y.inf() + y.sup()), 0.5 * (z.inf() + z.sup()));
    }
  }
  ++exact_orthocenters_;
  return rt_.geom_traits().construct_weighted_circumcenter_3_object()(p, q, r, s, true);
}

Hits Mesher::restrict_facet(const Facet& f) const {
  Hits hits;
  if (!finite_facet(f)) return hits;
  CH c = f.first;
  const int i = f.second;
  CH n = c->neighbor(i);
  VH p = c->vertex((i + 1) & 3);
  for (int j = 0; j < 4; ++j)  // the facet's lowest-id vertex: a fixed choice
    if (j != i && c->vertex(j)->info().id < p->info().id) p = c->vertex(j);
  const P3 pp = p->point().point();
  const double w2 = p->point().weight();
  std::vector<Domain::TriTree::Intersection_and_primitive_id<K::Ray_3>::Type> ray_hits;
  std::vector<std::pair<P3, int>>& points = points_;
  points.clear();
  auto collect = [&](const auto& list) {
    for (const auto& h : list) {
      const int tri = domain_.tri_index(h.second);
      if (const P3* x = boost::get<P3>(&h.first)) {
        points.emplace_back(*x, tri);
      } else if (const K::Segment_3* s = boost::get<K::Segment_3>(&h.first)) {
        points.emplace_back(s->source(), tri);
        points.emplace_back(s->target(), tri);
      }
    }
  };
  if (rt_.is_infinite(c)) std::swap(c, n);
  if (rt_.is_infinite(c)) return hits;
  if (!rt_.is_infinite(n)) {
    P3 a = ortho(c), b = ortho(n);
    if (b < a) std::swap(a, b);  // one direction whatever the cell order
    const K::Segment_3 seg(a, b);
    if (seg.is_degenerate()) return hits;
    domain_.segment_hits(seg, points);
  } else {
    // A hull facet: its dual is a ray leaving the hull.
    const int j = c->index(n);
    std::array<VH, 3> fv{c->vertex((j + 1) & 3), c->vertex((j + 2) & 3), c->vertex((j + 3) & 3)};
    std::sort(fv.begin(), fv.end(), [](VH x, VH y) { return x->info().id < y->info().id; });
    const P3& a = fv[0]->point().point();
    const P3& b = fv[1]->point().point();
    const P3& d = fv[2]->point().point();
    V3 normal = CGAL::cross_product(b - a, d - a);
    if (normal * (c->vertex(j)->point().point() - a) > 0) normal = -normal;
    const K::Ray_3 ray(ortho(c), normal);
    if (!domain_.tree().do_intersect(ray)) return hits;
    domain_.tree().all_intersections(ray, std::back_inserter(ray_hits));
    collect(ray_hits);
  }
  // Per patch, the hit of largest size (ties: the lowest triangle id).
  boost::container::small_vector<std::pair<Hit, double>, 2> best;
  for (const auto& [x, tri] : points) {
    const int patch = domain_.tri_patch(tri);
    const double s2 = CGAL::to_double(CGAL::squared_distance(x, pp)) - w2;
    const double size = std::sqrt(std::max(0.0, s2));
    auto it = std::find_if(best.begin(), best.end(), [&](const auto& b) { return b.first.patch == patch; });
    if (it == best.end()) {
      best.push_back({Hit{patch, tri, from_cgal(x)}, size});
    } else if (size > it->second || (size == it->second && tri < it->first.tri)) {
      *it = {Hit{patch, tri, from_cgal(x)}, size};
    }
  }
  std::sort(best.begin(), best.end(), [](const auto& a, const auto& b) { return a.first.patch < b.first.patch; });
  for (const auto& b : best) hits.push_back(b.first);
  return hits;
}

// Recomputes one facet; compares with its old status (when known) to mark
// the umbrellas that changed.
void Mesher::store_facet(const Facet& f, OldFacets* old, std::vector<Key>* done) {
  if (!finite_facet(f)) return;
  const Key k = key_of(f);
  if (done) {
    if (std::find(done->begin(), done->end(), k) != done->end()) return;
    done->push_back(k);
  }
  Hits h = restrict_facet(f);
  Hits before;
  if (old) {
    for (auto& o : *old)
      if (o.first[0] == k[0] && o.first[1] == k[1] && o.first[2] == k[2] && !o.second.empty()) {
        before = std::move(o.second);
        o.first = Key{-1, -1, -1};  // consumed
        break;
      }
  }
  if (!old || !same_patches(h, before)) {
    for (int v : k) mark_dirty(v);
    if (old) surface_changed_ = true;
  }
  if (h.empty()) return;
  for (const Hit& x : h) {
    const double size = hit_size(k, x);
    if (size > size_bound(x.x)) size_queue_.push({size, k});
  }
  auto it = restricted_.try_emplace(k).first;
  it->second.hits = std::move(h);
  it->second.cell = f.first;
  f.first->info().maybe_restricted |= static_cast<unsigned char>(1u << f.second);
  const CH n = f.first->neighbor(f.second);
  n->info().maybe_restricted |= static_cast<unsigned char>(1u << n->index(f.first));
}

VH Mesher::insert_in_zone(const Point3& x, const VertexRecord& rec, const std::vector<CH>& cells,
                          const Facet& boundary, bool* surface_changed) {
  // Facets of the conflict cells vanish or change: take them out.
  OldFacets& old = old_;
  old.clear();
  for (CH c : cells)
    for (int i = 0; i < 4; ++i) {
      if (!((c->info().maybe_restricted >> i) & 1)) continue;
      const Facet f(c, i);
      if (!finite_facet(f)) continue;
      const Key k = key_of(f);
      auto it = restricted_.find(k);
      if (it != restricted_.end()) {
        old.emplace_back(k, std::move(it->second.hits));
        erase_restricted(it);
      }
    }
  const int id = add_record(rec);
  in_dirty_.push_back(false);
  VH v = rt_.insert_in_hole(WP(to_cgal(x), 0.0), cells.begin(), cells.end(), boundary.first,
                            boundary.second);
  v->info().id = id;
  records_[id].vh = v;
  star_.clear();
  rt_.incident_cells(v, std::back_inserter(star_));
  surface_changed_ = false;
  // Each facet once: a facet through v is shared by two star cells, done
  // from the first visited. The visited mark is the TDS's own per-cell
  // flag (clear between CGAL's operations; cleared again below).
  for (CH c : star_) {
    c->tds_data().mark_processed();
    for (int i = 0; i < 4; ++i)
      if (c->vertex(i) == v || !c->neighbor(i)->tds_data().processed()) store_facet(Facet(c, i), &old, nullptr);
  }
  for (CH c : star_) c->tds_data().clear();
  // Whatever is left in `old` was restricted and is gone.
  for (const auto& [k, h] : old)
    if (k[0] >= 0) {
      surface_changed_ = true;
      for (int u : k) mark_dirty(u);
    }
  if (surface_changed && surface_changed_) *surface_changed = true;
  mark_dirty(id);
  return v;
}

VH Mesher::insert_point(const Point3& x, const VertexRecord& rec, CH hint, bool* surface_changed) {
  const WP wp(to_cgal(x), 0.0);
  RT::Locate_type lt;
  int li, lj;
  CH c = rt_.locate(wp, lt, li, lj, hint);
  if (lt == RT::VERTEX) return VH();
  std::vector<Facet>& bfacets = conflict_boundary_;
  std::vector<CH>& cells = conflict_cells_;
  bfacets.clear();
  cells.clear();
  rt_.find_conflicts(wp, c, std::back_inserter(bfacets), std::back_inserter(cells));
  if (cells.empty() || bfacets.empty()) return VH();
  return insert_in_zone(x, rec, cells, bfacets.front(), surface_changed);
}

void Mesher::rebuild(const std::vector<VertexRecord>& keep) {
  rt_.clear();
  records_.clear();
  restricted_.clear();
  dirty_ = {};
  starved_.clear();
  in_dirty_.clear();
  size_queue_ = {};
  ++result_.stats.rebuilds;
  // Far-away box: every dual near the domain is a segment.
  const Point3& mid = mid_;
  const double half = 5 * std::max(diag_, 1e-300);
  for (int b = 0; b < 8; ++b) {
    VertexRecord r;
    r.p = {mid[0] + ((b & 1) ? half : -half), mid[1] + ((b & 2) ? half : -half),
           mid[2] + ((b & 4) ? half : -half)};
    r.dim = -1;
    add_record(r);
  }
  // Protecting balls, as weighted points.
  const auto& balls = protection_->balls();
  for (size_t i = 0; i < balls.size(); ++i) {
    const Ball& b = balls[i];
    VertexRecord r;
    r.p = b.center;
    r.w = b.radius;
    r.dim = b.dim;
    r.element = b.element;
    r.order = b.s;
    r.ball = static_cast<int>(i);
    add_record(r);
  }
  const int weighted_end = static_cast<int>(records_.size());
  for (const VertexRecord& k : keep) add_record(k);
  // Insert one by one in record order (deterministic), skipping points the
  // new balls now cover.
  VH hint;
  std::vector<VertexRecord> kept;
  for (size_t i = 0; i < records_.size(); ++i) {
    VertexRecord& r = records_[i];
    const WP wp(to_cgal(r.p), r.w * r.w);
    if (static_cast<int>(i) >= weighted_end && rt_.number_of_vertices() > 0) {
      VH q = rt_.nearest_power_vertex(wp.point(), hint == VH() ? CH() : hint->cell());
      if (q != VH()) {
        const double pw = CGAL::to_double(CGAL::squared_distance(wp.point(), q->point().point())) -
                          q->point().weight();
        if (pw <= 1e-12 * diag_ * diag_) {
          r.dim = -2;  // dropped
          ++result_.stats.dropped_points;
          continue;
        }
      }
    }
    VH v = rt_.insert(wp, hint);
    if (v == VH()) {
      r.dim = -2;
      continue;
    }
    v->info().id = static_cast<int>(i);
    r.vh = v;
    hint = v;
  }
  // Renumber without the dropped points.
  Records all;
  all.swap(records_);
  for (auto& r : all)
    if (r.dim != -2 && r.vh != VH()) {
      r.vh->info().id = static_cast<int>(records_.size());
      records_.push_back(r);
    }
  // Hidden weighted points (should not happen: balls of protection never
  // contain each other's centers) lose their handle; drop them too.
  for (auto& r : records_)
    if (r.vh == VH()) r.dim = -1;
  in_dirty_.assign(records_.size(), false);
  ball_settled_.assign(balls.size(), -1);
  for (auto it = rt_.finite_facets_begin(); it != rt_.finite_facets_end(); ++it)
    store_facet(*it, nullptr, nullptr);
  for (size_t i = 0; i < records_.size(); ++i) mark_dirty(static_cast<int>(i));
  // Balls by grid cell, for the B(p, 2r) test of Mesh3Complex.
  ball_grid_.clear();
  double rmax = 0;
  for (const Ball& b : balls) rmax = std::max(rmax, b.radius);
  ball_grid_cell_ = std::max(4 * rmax, 1e-9 * diag_);
  for (size_t i = 0; i < balls.size(); ++i) {
    const Point3& c = balls[i].center;
    ball_grid_[{std::lround(std::floor(c[0] / ball_grid_cell_)), std::lround(std::floor(c[1] / ball_grid_cell_)),
                std::lround(std::floor(c[2] / ball_grid_cell_))}]
        .push_back(static_cast<int>(i));
  }
}

bool Mesher::near_protecting_ball(const Point3& x) const {
  const long gx = std::lround(std::floor(x[0] / ball_grid_cell_));
  const long gy = std::lround(std::floor(x[1] / ball_grid_cell_));
  const long gz = std::lround(std::floor(x[2] / ball_grid_cell_));
  const auto& balls = protection_->balls();
  for (long i = gx - 1; i <= gx + 1; ++i)
    for (long j = gy - 1; j <= gy + 1; ++j)
      for (long k = gz - 1; k <= gz + 1; ++k) {
        auto it = ball_grid_.find({i, j, k});
        if (it == ball_grid_.end()) continue;
        for (int b : it->second)
          if (distance(x, balls[b].center) < 2 * balls[b].radius) return true;
      }
  return false;
}

std::vector<UmbrellaTriangle> Mesher::umbrella(int v, std::vector<std::pair<Key, const Hit*>>* hits) const {
  std::vector<UmbrellaTriangle> umb;
  // The restricted facets through v, found round v in the triangulation
  // (every restricted facet is flagged in both its cells), in key order (a
  // fixed order for the Disk Condition's verdict). The cells round v are
  // walked across the facets through v, marked visited with the TDS's own
  // flag (cleared again at the end); a facet through v is met from both of
  // its cells and taken from the one at the lower address.
  const VH vh = records_[v].vh;
  if (vh == VH()) return umb;
  boost::container::small_vector<std::pair<Key, const Entry*>, 16> facets;
  auto& cells = umbrella_cells_;
  cells.clear();
  cells.push_back(vh->cell());
  vh->cell()->tds_data().mark_processed();
  for (size_t at = 0; at < cells.size(); ++at) {
    const CH c = cells[at];
    const int iv = c->index(vh);
    const unsigned bits = c->info().maybe_restricted;
    for (int i = 0; i < 4; ++i) {
      if (i == iv) continue;
      const CH n = c->neighbor(i);
      if (!n->tds_data().processed()) {
        n->tds_data().mark_processed();
        cells.push_back(n);
      }
      if (!((bits >> i) & 1) || !(&*c < &*n)) continue;
      const Facet f(c, i);
      if (!finite_facet(f)) continue;
      const Key k = key_of(f);
      auto it = restricted_.find(k);
      if (it != restricted_.end()) facets.emplace_back(k, &it->second);
    }
  }
  for (CH c : cells) c->tds_data().clear();
  std::sort(facets.begin(), facets.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [k, entry] : facets) {
    std::array<int, 2> link;
    int n = 0;
    for (int u : k)
      if (u != v) link[n++] = u;
    for (const Hit& h : entry->hits) {
      umb.push_back(UmbrellaTriangle{link, h.patch});
      if (hits) hits->push_back({k, &h});
    }
  }
  return umb;
}

Mesher::Outcome Mesher::try_insert_surface_point(const Hit& h, const Key& facet, CH hint, bool disk) {
  // x lies on the facet's Voronoi edge, so its power distance to every
  // vertex is at least size^2 (reached at the facet's vertices). A size of
  // (nearly) zero means x is on or inside protecting balls, which the
  // protection properties forbid: the balls there are too big, refine them.
  const double size = hit_size(facet, h);
  if (size <= 1e-7 * diag_) {
    int q = -1;
    for (int u : facet)
      if (records_[u].ball >= 0 && (q < 0 || records_[u].w > records_[q].w)) q = u;
    if (q >= 0 && records_[q].w > 0) {
      const VertexRecord& r = records_[q];
      if (std::getenv("DELPSC_DEBUG"))
        std::fprintf(stderr, "ball refinement: point on ball %d (%d:%d r=%g), size %g\n", q, r.dim, r.element, r.w,
                     size);
      ++result_.stats.ball_refinements;
      std::vector<VertexRecord> keep;
      for (const VertexRecord& k : records_)
        if (k.ball < 0 && k.dim >= 2) keep.push_back(k);
      if (!protection_->shrink({r.ball})) {
        budget_message_ = protection_->message();
        return Outcome::Failed;
      }
      rebuild(keep);
      return Outcome::BallRefined;
    }
    return Outcome::Skipped;
  }
  VertexRecord rec;
  rec.p = h.x;
  rec.dim = 2;
  rec.element = h.patch;
  rec.order = static_cast<double>(records_.size());
  if (insert_point(h.x, rec, hint, nullptr) == VH()) return Outcome::Skipped;
  ++(disk ? result_.stats.inserted_disk : result_.stats.inserted_size);
  return Outcome::Inserted;
}

// v, a weighted point, fails the Disk Condition although every triangle of
// its umbrella is smaller than its ball's radius r. Each repair inserts the
// point realising the largest size(t, sigma) at v, so the sizes shrink and
// v's restricted Voronoi cell closes in on its ball: once the sizes are below
// r it lies within about B(v, 2r), the ball of Lemma 5.2(ii) for a weighted
// point (lambda -> 0), and it tends to B_v cut with the domain (unweighted
// points stay out of the balls, and the facet between v and a weighted
// neighbour keeps the lens of their two balls whatever is inserted). From
// then on the geometry inside B(v, 2r) decides whether the condition can
// hold. Lemma 5.2, and with it Theorem 5.1's termination, assumes protection
// property 3(b) there: the curve through v meets the ball in one open arc,
// every incident patch in a disk. When that fails the failure is the ball's
// and further points only crowd its boundary (box-with-holes s204683: a rim
// ball 1.1 times its hole's radius, B(v, 2r) holds the whole rim and an
// annulus of the face; 5000 repairs took the sizes to 1e-3 r, the umbrella
// to 4800 triangles, without a change of verdict): only a smaller ball helps,
// as in the practical DelPSC, which refines a ball when refinement closes in
// on it. When property 3(b) holds the failure is one of resolution and
// repairs go on: two patches at a small angle must be told apart on the
// ball's boundary (wedge-1deg's corner holds after 565 repairs at sizes of
// 0.004 r). Per ball, decided once per rebuild; true means refine the ball.
bool Mesher::repairs_cannot_help(int v) {
  const VertexRecord& r = records_[v];
  signed char& settled = ball_settled_[r.ball];
  if (settled < 0) {
    const double R = 2 * r.w;
    bool ok = r.dim != 1 || ball_topology_.curve_is_arc(r.element, r.p, R);
    for (int s : traits_of(v).patches) ok = ok && ball_topology_.patch_is_disk(s, r.p, R);
    settled = ok ? 1 : 0;
  }
  return settled == 0;
}

bool Mesher::mesh2() {
  phase_ = "surface";
  const auto traits = [this](int q) -> const VertexTraits& { return traits_of(q); };
  const auto adjacent = [this](int a, int b) {
    const int ba = records_[a].ball, bb = records_[b].ball;
    return ba >= 0 && bb >= 0 && protection_->adjacent(ba, bb);
  };
  while (true) {
    if (out_of_budget()) return false;
    if (!dirty_.empty()) {
      const int v = dirty_.top();
      dirty_.pop();
      in_dirty_[v] = false;
      if (records_[v].dim < 0 || records_[v].dim == 3) continue;
      std::vector<std::pair<Key, const Hit*>> hits;
      const auto umb = umbrella(v, &hits);
      const DiskVerdict verdict = disk_condition(v, umb, traits, adjacent);
      if (verdict == DiskVerdict::Holds) continue;
      const Hit* best = nullptr;
      Key best_key{};
      double best_size = 0;
      for (const auto& [k, h] : hits) {
        const double size = hit_size(k, *h);
        if (!best || size > best_size || (size == best_size && k < best_key)) best = h, best_key = k, best_size = size;
      }
      const int ball = records_[v].ball;
      // best is the largest size(t, sigma) at v. Repairs at a weighted point
      // stop helping once they work inside its ball's scale and the ball's
      // own neighbourhood is at fault (repairs_cannot_help), or once they
      // work below the floor radius of ball refinement, the finest scale the
      // run resolves.
      const char* why = "no candidate";
      bool stuck = false;
      if (best && ball >= 0) {
        if (best_size < records_[v].w && repairs_cannot_help(v))
          stuck = true, why = "no progress: protection property 3(b) fails in B(p, 2r)";
        else if (best_size < params_.ball_floor_rel * diag_)
          stuck = true, why = "no progress: sizes below the ball floor";
      }
      if (!best && verdict == DiskVerdict::Empty) {
        // No triangle at all at p yet: it may get some as the surface
        // refines; seed_empty_patches() helps at the end if not.
        starved_.push_back(v);
        continue;
      }
      if ((!best || stuck) && ball >= 0) {
        // Nothing to insert (or repairs make no progress) at a weighted
        // point: the balls around it are too big.
        if (std::getenv("DELPSC_DEBUG"))
          std::fprintf(stderr, "ball refinement at %d (%d:%d r=%g): %s, %s\n", v, records_[v].dim, records_[v].element,
                       records_[v].w, verdict_name(verdict), why);
        ++result_.stats.ball_refinements;
        std::vector<VertexRecord> keep;
        for (const VertexRecord& k : records_)
          if (k.ball < 0 && k.dim >= 2) keep.push_back(k);
        if (!protection_->shrink({ball})) {
          budget_message_ = protection_->message();
          return false;
        }
        rebuild(keep);
        continue;
      }
      if (!best) continue;
      const Hit h = *best;
      const Outcome o = try_insert_surface_point(h, best_key, restricted_[best_key].cell, true);
      if (o == Outcome::Failed) return false;
      continue;
    }
    if (!size_queue_.empty()) {
      const SizeItem item = size_queue_.top();
      size_queue_.pop();
      auto it = restricted_.find(item.second);
      if (it == restricted_.end()) continue;
      const Hit* h = nullptr;
      for (const Hit& x : it->second.hits)
        if (hit_size(item.second, x) == item.first) h = &x;
      if (!h) continue;
      const Hit copy = *h;
      const Outcome o = try_insert_surface_point(copy, item.second, restricted_[item.second].cell, false);
      if (o == Outcome::Failed) return false;
      continue;
    }
    size_queue_ = {};  // empty: give its storage back
    return true;
  }
}

// A patch no Voronoi edge meets yet (a closed surface with only its three
// seed balls, a tiny patch) has no triangles and nothing to refine: insert
// its input vertex farthest (in power distance) from the sample. Returns how
// many points were inserted.
int Mesher::seed_empty_patches() {
  std::vector<char> has(psc_.patches.size(), 0);
  for (const auto& [k, e] : restricted_)
    for (const Hit& h : e.hits) has[h.patch] = 1;
  std::vector<char> on_curve(psc_.vertices.size(), 0);
  for (const Curve& c : psc_.curves)
    for (int v : c.vertices) on_curve[v] = 1;
  for (int v : psc_.corners) on_curve[v] = 1;
  int inserted = 0;
  // A point of D1 still without triangles on a patch containing it: a
  // sample of that patch next to it (outside every ball).
  std::vector<int> starved;
  starved.swap(starved_);
  std::sort(starved.begin(), starved.end());
  starved.erase(std::unique(starved.begin(), starved.end()), starved.end());
  for (int u : starved) {
    if (records_[u].dim < 0 || records_[u].vh == VH()) continue;
    const auto umb = umbrella(u, nullptr);
    for (int sigma : traits_of(u).patches) {
      if (std::any_of(umb.begin(), umb.end(), [sigma](const UmbrellaTriangle& t) { return t.patch == sigma; }))
        continue;
      Point3 best{0, 0, 0};
      double best_d = 1e300;
      CH hint = records_[u].vh->cell();
      for (const auto& t : psc_.patches[sigma].triangles) {
        const Point3& a = psc_.vertices[t[0]];
        const Point3& b = psc_.vertices[t[1]];
        const Point3& c = psc_.vertices[t[2]];
        const Point3 g{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
        const double d = distance(g, records_[u].p);
        if (d >= best_d) continue;
        VH q = rt_.nearest_power_vertex(to_cgal(g), hint);
        if (q == VH()) continue;
        const double pw = CGAL::to_double(CGAL::squared_distance(to_cgal(g), q->point().point())) -
                          q->point().weight();
        if (pw > 1e-6 * lambda_ * lambda_) best = g, best_d = d;
      }
      if (best_d == 1e300) continue;
      VertexRecord rec;
      rec.p = best;
      rec.dim = 2;
      rec.element = sigma;
      rec.order = static_cast<double>(records_.size());
      if (insert_point(best, rec, hint, nullptr) != VH()) {
        ++inserted;
        ++result_.stats.inserted_disk;
      }
    }
  }
  for (size_t p = 0; p < psc_.patches.size(); ++p) {
    if (has[p]) continue;
    int best = -1;
    double best_pw = 1e-12 * diag_ * diag_;
    CH hint;
    for (const auto& t : psc_.patches[p].triangles)
      for (int v : t) {
        if (on_curve[v]) continue;
        const P3 x = to_cgal(psc_.vertices[v]);
        VH q = rt_.nearest_power_vertex(x, hint);
        if (q == VH()) continue;
        hint = q->cell();
        const double pw = CGAL::to_double(CGAL::squared_distance(x, q->point().point())) - q->point().weight();
        if (pw > best_pw || (pw == best_pw && v < best)) best_pw = pw, best = v;
      }
    if (best < 0) continue;
    VertexRecord rec;
    rec.p = psc_.vertices[best];
    rec.dim = 2;
    rec.element = static_cast<int>(p);
    rec.order = static_cast<double>(records_.size());
    if (insert_point(rec.p, rec, hint, nullptr) != VH()) {
      ++inserted;
      ++result_.stats.inserted_disk;
    }
  }
  return inserted;
}

void Mesher::label_cells() {
  for (auto c = rt_.all_cells_begin(); c != rt_.all_cells_end(); ++c) c->info().id = -2;
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) {
    if (c->info().id != -2) continue;
    // The volume of this component, located from one orthocenter; labels
    // change only across restricted facets.
    const int label = domain_.volume_of(ortho(c));
    std::vector<CH> stack{c};
    c->info().id = label;
    while (!stack.empty()) {
      CH a = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        CH b = a->neighbor(i);
        if (rt_.is_infinite(b) || b->info().id != -2) continue;
        if (((a->info().maybe_restricted >> i) & 1) && restricted_.count(key_of(Facet(a, i)))) continue;
        b->info().id = label;
        stack.push_back(b);
      }
    }
  }
}

bool Mesher::mesh3(bool* surface_changed) {
  phase_ = "volume";
  label_cells();
  // The cell handle saves a walk round a vertex (is_cell) per item: the
  // cell is still there when its slot is in use with the same vertices
  // (only points are added here, so a tet once destroyed never returns).
  struct Item {
    double ratio;
    std::array<int, 4> ids;
    CH cell;
  };
  const auto lower = [](const Item& a, const Item& b) { return std::tie(a.ratio, a.ids) < std::tie(b.ratio, b.ids); };
  // On a deque: it grows by blocks, never to twice its size with the old
  // array still held (the same heap operations, so the same order).
  std::priority_queue<Item, std::deque<Item>, decltype(lower)> queue(lower);
  auto consider = [&](CH c) {
    if (rt_.is_infinite(c) || c->info().id < 0) return;
    std::array<int, 4> ids;
    double emin = 1e300;
    for (int i = 0; i < 4; ++i) {
      if (is_far(c->vertex(i))) return;
      ids[i] = c->vertex(i)->info().id;
      for (int j = i + 1; j < 4; ++j)
        emin = std::min(emin, CGAL::to_double(CGAL::squared_distance(c->vertex(i)->point().point(),
                                                                     c->vertex(j)->point().point())));
    }
    const P3 o = ortho(c);
    const double r2 = CGAL::to_double(CGAL::squared_distance(o, c->vertex(0)->point().point())) -
                      c->vertex(0)->point().weight();
    const double ratio = std::sqrt(std::max(0.0, r2) / emin);
    if (ratio <= params_.rho) return;
    std::sort(ids.begin(), ids.end());
    queue.push({ratio, ids, c});
  };
  for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) consider(c);
  std::set<std::array<int, 4>> rejected;
  while (!queue.empty()) {
    if (out_of_budget()) return false;
    const Item item = queue.top();
    queue.pop();
    const auto& id = item.ids;
    CH c = item.cell;
    if (!rt_.tds().cells().is_used(c)) continue;
    std::array<int, 4> now;
    for (int i = 0; i < 4; ++i) now[i] = c->vertex(i)->info().id;
    std::sort(now.begin(), now.end());
    if (now != id) continue;
    if (rejected.count(id)) continue;
    const int label = c->info().id;
    if (label < 0) continue;
    const P3 o = ortho(c);
    const Point3 x = from_cgal(o);
    auto skip = [&] {
      ++result_.stats.skipped_tet;
      rejected.insert(id);
    };
    if (near_protecting_ball(x)) { skip(); continue; }
    const WP wp(o, 0.0);
    RT::Locate_type lt;
    int li, lj;
    CH at = rt_.locate(wp, lt, li, lj, c);
    if (lt == RT::VERTEX) { skip(); continue; }
    std::vector<Facet>& bfacets = conflict_boundary_;
    std::vector<Facet>& ifacets = conflict_internal_;
    std::vector<CH>& cells = conflict_cells_;
    bfacets.clear();
    ifacets.clear();
    cells.clear();
    rt_.find_conflicts(wp, at, std::back_inserter(bfacets), std::back_inserter(cells),
                       std::back_inserter(ifacets));
    if (cells.empty()) { skip(); continue; }
    // Encroachment: a restricted triangle inside the cavity is destroyed;
    // one on its boundary changes when o is in its surface Delaunay ball.
    bool encroach = false;
    for (const Facet& f : ifacets)
      if (((f.first->info().maybe_restricted >> f.second) & 1) && finite_facet(f) && restricted_.count(key_of(f))) {
        encroach = true;
        break;
      }
    for (size_t i = 0; !encroach && i < bfacets.size(); ++i) {
      if (!((bfacets[i].first->info().maybe_restricted >> bfacets[i].second) & 1) || !finite_facet(bfacets[i])) continue;
      const Key k = key_of(bfacets[i]);
      auto it = restricted_.find(k);
      if (it == restricted_.end()) continue;
      for (const Hit& h : it->second.hits)
        if (distance(h.x, x) < hit_size(k, h)) encroach = true;
    }
    for (CH k : cells)
      if (rt_.is_infinite(k) || k->info().id != label) encroach = true;
    if (encroach) { skip(); continue; }
    VertexRecord rec;
    rec.p = x;
    rec.dim = 3;
    rec.element = label;
    rec.order = static_cast<double>(records_.size());
    insert_in_zone(x, rec, cells, bfacets.front(), surface_changed);
    ++result_.stats.inserted_tet;
    // star_: v's cells, as insert_in_zone() found them.
    for (CH s : star_) s->info().id = label;
    for (CH s : star_) consider(s);
  }
  return true;
}

void Mesher::output() {
  StratifiedMesh& m = result_.mesh;
  // The search structures and queues of the refinement are done with: their
  // memory goes to the output (the large arrays below are reserved to their
  // exact sizes, so none of them doubles while the triangulation lives).
  domain_.release_search_structures();
  release(dirty_);
  release(in_dirty_);
  release(ball_settled_);
  release(starved_);
  release(star_);
  release(conflict_boundary_);
  release(conflict_internal_);
  release(conflict_cells_);
  release(old_);
  release(umbrella_cells_);
  release(points_);
  release(size_queue_);
  release(ball_grid_);
  // Fixed numbering: by element dimension, element, position along it.
  std::vector<int> order;
  order.reserve(records_.size());
  for (size_t i = 0; i < records_.size(); ++i)
    if (records_[i].dim >= 0) order.push_back(static_cast<int>(i));
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const VertexRecord &p = records_[a], &q = records_[b];
    return std::tie(p.dim, p.element, p.order, a) < std::tie(q.dim, q.element, q.order, b);
  });
  std::vector<int> index(records_.size(), -1);
  m.points.reserve(order.size());
  m.weights.reserve(order.size());
  m.point_dimension.reserve(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    const VertexRecord& r = records_[order[i]];
    index[order[i]] = static_cast<int>(i);
    m.points.push_back(r.p);
    m.weights.push_back(r.w);
    m.point_dimension.push_back(std::min(r.dim, 3));
  }
  release(order);
  std::vector<int> of_ball(protection_->balls().size(), -1);
  for (size_t i = 0; i < records_.size(); ++i)
    if (records_[i].ball >= 0 && records_[i].dim >= 0) of_ball[records_[i].ball] = index[i];
  // From here on the triangulation's vertex ids go through `index` only.
  release(records_);
  for (size_t k = 0; k < psc_.corners.size(); ++k)
    if (of_ball[k] >= 0) m.corners.push_back({of_ball[k], static_cast<int>(k)});
  const auto& seqs = protection_->curve_sequences();
  for (size_t c = 0; c < seqs.size(); ++c)
    for (size_t i = 0; i + 1 < seqs[c].size(); ++i) {
      const int a = of_ball[seqs[c][i]], b = of_ball[seqs[c][i + 1]];
      if (a >= 0 && b >= 0 && a != b) m.edges.push_back({{a, b}, static_cast<int>(c)});
    }
  release(of_ball);
  give_back_free_memory();
  size_t triangles = 0;
  for (const auto& [k, entry] : restricted_)
    if (index[k[0]] >= 0 && index[k[1]] >= 0 && index[k[2]] >= 0) triangles += entry.hits.size();
  m.triangles.reserve(triangles);
  for (const auto& [k, entry] : restricted_) {
    const Hits& hits = entry.hits;
    std::array<int, 3> v{index[k[0]], index[k[1]], index[k[2]]};
    if (v[0] < 0 || v[1] < 0 || v[2] < 0) continue;
    for (const Hit& h : hits) {
      // Orient like the input triangle the dual met.
      const K::Triangle_3& t = domain_.triangle(h.tri);
      const V3 n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
      const P3 a = to_cgal(m.points[v[0]]), b = to_cgal(m.points[v[1]]), c = to_cgal(m.points[v[2]]);
      std::array<int, 3> w = v;
      if (CGAL::cross_product(b - a, c - a) * n < 0) std::swap(w[1], w[2]);
      m.triangles.push_back({w, h.patch});
    }
  }
  // The refinement's tables are done with: their memory goes to the tets.
  release(restricted_);
  give_back_free_memory();
  std::sort(m.triangles.begin(), m.triangles.end(), [](const auto& a, const auto& b) {
    return std::tie(a.patch, a.v) < std::tie(b.patch, b.v);
  });
  if (!params_.surface_only) {
    // The labelled cells whose vertices are all in the output.
    auto tet_of = [&](CH c, std::array<int, 4>& v) {
      if (c->info().id < 0) return false;
      for (int i = 0; i < 4; ++i) {
        v[i] = index[c->vertex(i)->info().id];
        if (v[i] < 0) return false;
      }
      return true;
    };
    size_t tets = 0;
    std::array<int, 4> v;
    for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) tets += tet_of(c, v);
    m.tets.reserve(tets);
    for (auto c = rt_.finite_cells_begin(); c != rt_.finite_cells_end(); ++c) {
      if (!tet_of(c, v)) continue;
      const P3 p0 = to_cgal(m.points[v[0]]), p1 = to_cgal(m.points[v[1]]), p2 = to_cgal(m.points[v[2]]),
               p3 = to_cgal(m.points[v[3]]);
      if (CGAL::orientation(p0, p1, p2, p3) == CGAL::NEGATIVE) std::swap(v[2], v[3]);
      // A fixed rotation: smallest index first, orientation kept.
      m.tets.push_back({v, c->info().id});
    }
    std::sort(m.tets.begin(), m.tets.end(), [](const auto& a, const auto& b) {
      auto sa = a.v, sb = b.v;
      std::sort(sa.begin(), sa.end());
      std::sort(sb.begin(), sb.end());
      return std::tie(a.volume, sa) < std::tie(b.volume, sb);
    });
    for (auto& t : m.tets) {
      // Even permutation putting the smallest index first.
      auto& v = t.v;
      const int i = static_cast<int>(std::min_element(v.begin(), v.end()) - v.begin());
      static const int perm[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
      const auto w = v;
      for (int j = 0; j < 4; ++j) v[j] = w[perm[i][j]];
    }
  }
  m.has_weights = true;
  m.labels_trusted = true;
}

MeshResult Mesher::run() {
  auto t0 = Clock::now();
  result_.stats.seconds_setup = std::chrono::duration<double>(t0 - start_).count();
  auto lap = [&t0] {
    const auto t = Clock::now();
    const double s = std::chrono::duration<double>(t - t0).count();
    t0 = t;
    return s;
  };
  ProtectionOptions popt;
  popt.cap = params_.ball_cap_factor * lambda_;
  popt.floor = params_.ball_floor_rel * diag_;
  protection_ = std::make_unique<Protection>(psc_, inc_, domain_, popt);
  bool ok = protection_->build();
  if (!ok) budget_message_ = protection_->message();
  rebuild({});
  result_.stats.rebuilds = 0;
  result_.stats.seconds_protection = lap();
  if (ok) {
    ok = mesh2();
    for (int round = 0; ok && round < 1000 && seed_empty_patches() > 0; ++round) ok = mesh2();
    result_.stats.seconds_surface += lap();
    for (int round = 0; ok && !params_.surface_only && round < 4; ++round) {
      bool changed = false;
      ok = mesh3(&changed);
      result_.stats.seconds_volume += lap();
      if (!ok || !changed) break;
      // An orthocenter changed the surface after all: repair it, relabel.
      ok = mesh2();
      result_.stats.seconds_surface += lap();
      if (ok) label_cells();
    }
  }
  phase_ = "output";
  if (!params_.surface_only && !ok) label_cells();
  output();
  result_.stats.seconds_output = lap();
  result_.stats.protecting_balls = static_cast<long>(protection_->balls().size());
  result_.stats.exact_orthocenters = exact_orthocenters_;
  result_.stats.ball_refinements = std::max(result_.stats.ball_refinements, protection_->refinements());
  if (!budget_message_.empty()) {
    result_.status = MeshStatus::BudgetExhausted;
    result_.message = budget_message_;
  }
  return std::move(result_);
}

}  // namespace
}  // namespace mesher

MeshResult mesh_psc(const Psc& psc, const MeshParameters& params) {
  if (!(params.rho > 1) || !std::isfinite(params.rho))
    throw InputError("mesh-parameter", "rho", "rho must be a number greater than 1");
  if (!std::isfinite(params.lambda) || !std::isfinite(params.lambda_rel) ||
      (params.lambda <= 0 && !(params.lambda_rel > 0)))
    throw InputError("mesh-parameter", "lambda", "lambda must be a positive finite number");
  if (psc.vertices.empty())
    throw InputError("mesh-parameter", "file", "the PSC has no vertices");
  mesher::Mesher m(psc, params);
  return m.run();
}

}  // namespace delpsc
