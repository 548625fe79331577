// The DelPSC run on CGAL's Regular_triangulation_3: one class whose stages
// live in their own files, in the seed's order:
//   triangulation.cpp       the vertex records, rebuilds, insertions, orthocenters
//   restricted_surface.cpp  restricted facets, their hits and the umbrellas
//   mesh2.cpp               Mesh2Complex (Disk Condition, size, ball refinement)
//   mesh3.cpp               Mesh3Complex (labels, orthocenters of skinny tets)
//   surface_slivers.cpp     surface points that unfold slivers flat on the surface
//   sliver_relocation.cpp   moves of volume points that keep the restricted facets
//   sliver_steiner.cpp      volume points inserted in slivers, keeping the restricted facets
//   sliver_exudation.cpp    weight pumping that keeps the restricted facets
//   output.cpp              the stratified mesh
//   mesher.cpp              construction, budgets and the pipeline (run)
// Private header of mesher/*.cpp.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesher/apex_sizing.h"
#include "mesher/ball_topology.h"
#include "mesher/delpsc_mesher.h"
#include "mesher/detail/restricted_table.h"
#include "mesher/detail/sliver_queue.h"
#include "mesher/detail/triangulation.h"
#include "mesher/disk_condition.h"
#include "mesher/domain.h"
#include "mesher/protection.h"
#include "mesher/size_zones.h"
#include "psc/incidence.h"

namespace delpsc::mesher {

class Mesher {
 public:
  Mesher(const Psc& psc, const MeshParameters& params);
  MeshResult run();

 private:
  // A restricted facet's hits, with a cell holding it (restricted_).
  struct Entry {
    Hits hits;
    CH cell;
  };

  // Restricted facets taken out of the table while their cells change.
  using OldFacets = std::vector<std::pair<Key, Hits>>;

  // --- budgets and progress (mesher.cpp)
  bool out_of_budget();
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  void build_vertex_traits();
  template <class Lap>
  bool volume(Lap& lap);  // Mesh3Complex, with the surface repaired where it changed

  // --- the triangulation (triangulation.cpp)
  void rebuild(const std::vector<VertexRecord>& keep);
  void build_ball_grid();
  int add_record(VertexRecord r) {
    r.vh = VH();
    records_.push_back(std::move(r));
    return static_cast<int>(records_.size()) - 1;
  }
  // The record of a refinement point (unweighted) on element `element` of
  // dimension dim, numbered after the points so far.
  VertexRecord refinement_record(const Point3& x, int dim, int element) const;
  bool is_far(VH v) const { return v->info().id < 0 || records_[v->info().id].dim < 0; }
  // The Disk Condition's view of vertex q: its ball's element's (corner,
  // curve or patch), else its patch's (a surface sample), else none (volume
  // and far-away points).
  const VertexTraits& traits_of(int q) const;
  Key key_of(const Facet& f) const;
  bool finite_facet(const Facet& f) const;
  P3 ortho(CH c) const;  // cached in the cell
  // The orthocenter of four weighted points given with their vertex ids,
  // computed in id order: the same double whatever the order given.
  using IdPoints = std::array<std::pair<int, const WP*>, 4>;
  P3 ortho_of(IdPoints v) const;
  // The orthocenter to within ortho_tolerance_ (certified by interval
  // arithmetic); where the intervals are wider, what CGAL's exact
  // construction gives: the intervals' midpoints while they are within a
  // relative 1e-5, else exact. CGAL's robust construction only promises a
  // point inside the orthosphere: on a sliver (four nearly cocircular
  // surface samples) that can be far from the true orthocenter, on the
  // wrong side of the patch, and the restricted facets come out wrong.
  P3 accurate_orthocenter(const WP& p, const WP& q, const WP& r, const WP& s) const;
  // Inserts an unweighted point whose conflict zone is known.
  VH insert_in_zone(const Point3& x, const VertexRecord& rec, const std::vector<CH>& cells,
                    const Facet& boundary, bool* surface_changed);
  VH insert_point(const Point3& x, const VertexRecord& rec, CH hint, bool* surface_changed);
  // Moves the restricted facets of c (those in the table) to `old`.
  void take_restricted(CH c, OldFacets& old);
  void take_facet(CH c, int i, OldFacets& old);
  // Moves the restricted facets inside a conflict zone to `old`.
  void take_zone_restricted(const std::vector<CH>& cells, OldFacets& old);
  // Stores the facets of `cells` against `old`, the restricted facets they
  // replace: surface_changed_ says whether one is new or changed.
  void store_cells_facets(const std::vector<CH>& cells, OldFacets& old);
  // The keys left in `old` after store_cells_facets(): restricted before, gone now.
  static std::vector<Key> gone(const OldFacets& old);
  bool near_protecting_ball(const Point3& x) const;

  // --- the restricted surface (restricted_surface.cpp)
  Hits restrict_facet(const Facet& f) const;
  // The hits of the dual segment ab of a facet whose lowest-id vertex is
  // `lowest`.
  Hits segment_hits(P3 a, P3 b, const WP& lowest) const;
  Hits ray_hits(CH c, int j, const WP& lowest) const;
  Hits best_hits(const WP& lowest) const;
  // size(t, sigma) of a hit of the facet with vertex ids k: the power
  // distance from h.x to the facet's lowest-id vertex (restrict_facet()'s
  // arithmetic, so the same double).
  double hit_size(const Key& k, const Hit& h) const;
  // --facet-angle: a restricted triangle of unweighted vertices with an
  // angle below the bound (and a size above the ball floor).
  bool poorly_shaped(const Key& k, double size) const;
  void store_facet(const Facet& f, OldFacets* old, std::vector<Key>* done);
  void mark_dirty(int v) {
    if (v < 0 || records_[v].dim < 0) return;
    if (!in_dirty_[v]) in_dirty_[v] = true, dirty_.push(v);
  }
  std::vector<UmbrellaTriangle> umbrella(int v, std::vector<std::pair<Key, const Hit*>>* hits) const;

  // --- Mesh2Complex (mesh2.cpp)
  enum class Outcome { Inserted, BallRefined, Skipped, Failed };
  Outcome try_insert_surface_point(const Hit& h, const Key& facet, CH hint, bool disk);
  // Ball refinement: shrinks the ball and rebuilds the triangulation with
  // the surface samples kept. False when the ball reached its floor.
  bool refine_ball(int ball);
  bool mesh2();
  void repair_disk(int v);
  bool repairs_cannot_help(int v);
  int seed_empty_patches();
  int seed_starved_points();
  bool insert_seed(const Point3& x, int patch, CH hint);

  // --- Mesh3Complex (mesh3.cpp)
  // Every cell's volume label from scratch: before the first Mesh3Complex
  // (and after a rebuild), then once more after the sliver phases. In
  // between each insertion, pump and move labels the cells it makes
  // (label_star(), or Mesh3Complex its own label).
  void label_cells();
  bool mesh3(bool* surface_changed);
  // The restricted facet an orthocenter encroaches: the largest hit offered
  // (ties: the lowest key).
  struct Encroached {
    const Hit* hit = nullptr;
    Key key{};
    double size = 0;
    void offer(const Key& k, const Hit& h, double s) {
      if (!hit || s > size || (s == size && k < key)) hit = &h, key = k, size = s;
    }
  };
  // Inserts the encroached facet's surface point; false when it lies within
  // 2r of a protecting ball (the tetrahedron is then given up).
  bool refine_encroached(const Encroached& enc, CH hint, bool* surface_changed);

  // --- relocation of volume points (sliver_relocation.cpp)
  struct MoveOutcome {
    double old_quality = 180;   // smallest dihedral angle of the labelled cells replaced
    double new_quality = 180;   // and of the labelled cells made
    bool surface_checked = false;  // only when the quality rose
    bool surface_kept = false;  // every restricted facet as it was, no new one
    bool better() const { return surface_checked && surface_kept && new_quality > old_quality; }
  };
  struct Relocation {
    double quality;  // the star's smallest dihedral angle there, its cells kept
    int v;
    Point3 x;
  };
  struct MoveBudget {
    unsigned char moves = 0, tries = 0;
  };
  void relocate_slivers();
  // `changed`: the cells made by the moves tried (made or undone).
  bool relocate_sliver(const SliverItem& item, std::vector<MoveBudget>& budget, std::vector<CH>& changed);
  bool relocatable(int v) const;
  bool may_move_to(int v, const Point3& x);
  std::vector<Point3> relocation_candidates(int v, const std::array<int, 4>& ids) const;
  double labelled_quality(const std::vector<CH>& cells) const;
  double star_quality_at(int v, const Point3& x) const;  // star_: v's cells
  // Whether v's star, with v at x, is still the regular triangulation (no
  // cell turns over, every facet locally regular): the move then changes
  // no cell, and move_in_place() judges it exactly before making it.
  bool star_stays(int v, const Point3& x);  // star_: v's cells
  bool move_in_place(int v, const Point3& x);
  // move_point.cpp: a move, and its undo (the same cells come back, and
  // their restricted facets from `saved` unless the move stored new ones).
  MoveOutcome try_move(int v, const Point3& x, OldFacets& saved);
  void move_back(int v, const Point3& x, OldFacets& saved, bool recompute);
  std::vector<CH> shift_point(int v, const Point3& x, OldFacets& old, double* old_quality);
  void mark_kept_facets(const std::vector<CH>& cells, const OldFacets& saved);
  void restore_facets(const std::vector<CH>& cells, OldFacets& saved, OldFacets& taken);

  // --- Steiner volume points in slivers (sliver_steiner.cpp)
  void insert_steiner_points();
  bool steiner_for(const SliverItem& item);
  std::vector<Point3> steiner_candidates(CH c) const;
  bool steiner_allowed(const Point3& x, int volume, CH hint);

  // --- sliver exudation (sliver_exudation.cpp)
  std::array<int, 4> sorted_ids(CH c) const;
  bool holds(const SliverItem& item) const;  // the item's cell is still its tetrahedron
  // Queues c when it is a labelled finite cell below the queue's bound;
  // fill_sliver_queue() offers every finite cell and returns the count.
  void consider_sliver(SliverQueue& queue, CH c) const;
  long fill_sliver_queue(SliverQueue& queue) const;
  struct PumpZone {
    std::vector<CH> cells;        // in conflict with the pumped point: v's star and more
    std::vector<Facet> boundary;  // the zone's boundary facets, seen from inside
    std::vector<unsigned> mark;   // per vertex id: == stamp when on the boundary
    unsigned stamp = 0;
  };
  struct PumpMove {
    int v = -1;
    double radius = 0;
    double quality = 0;  // smallest dihedral angle of the labelled new cells
  };
  using FacetPatches = std::vector<std::pair<Key, std::vector<int>>>;
  void exude_slivers();
  double cell_dihedral(CH c) const;
  bool pumpable(int v) const;
  double pumping_radius_bound(int v);
  double clearance_from_balls(const Point3& x) const;
  void find_pump_zone(int v, const WP& wp, PumpZone& zone);
  bool hides_vertex(const std::vector<CH>& cells, const std::vector<Facet>& boundary, VH moved,
                    PumpZone& scratch) const;
  double cone_quality(const Point3& x, const Facet& f) const;
  double zone_quality(const Point3& x, PumpZone& zone, double& old_quality) const;
  void zone_restricted(const PumpZone& zone, FacetPatches& out) const;
  bool pump_keeps_surface(int v, const WP& wp, const PumpZone& zone);
  std::vector<double> pump_radii(int v, double r0, double rmax);
  std::vector<double> pump_qualities(int v, const std::vector<double>& radii);
  bool best_pump(int v, PumpMove& move);
  void pump(int v, double radius, const PumpZone& zone);
  void label_star();  // star_

  // --- slivers flat on the surface (surface_slivers.cpp)
  using CellFacets = std::vector<std::pair<int, const Entry*>>;  // (facet index, entry)
  CellFacets restricted_facets_of(CH c) const;
  // Inserts the surface Delaunay ball centres of restricted facets of the
  // tets below `bound` degrees that two facets of one patch fold over, and
  // of those across a slab (surface_slivers.cpp). Returns how many points
  // were inserted.
  int refine_surface_slivers(double bound);
  struct FlatTet {
    double angle;
    std::array<int, 4> ids;
    CH cell;
    bool across;  // a slab's (no facet of its own), not a fold's
  };
  std::vector<FlatTet> flat_tets(double bound) const;
  std::optional<Hit> largest_hit(const std::vector<CH>& cells, double* size) const;
  double surface_sliver_floor(CH c, const Point3& x) const;
  bool unweighted_samples(CH c) const;

  // --- output (output.cpp)
  void output();
  void release_refinement();
  std::vector<int> output_points();
  void output_triangles(const std::vector<int>& index);
  void output_tets(const std::vector<int>& index);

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
    const double lambda = zone_lambda(params_.criteria.zones, x, lambda_);
    return apexes_.empty() ? lambda : apex_size_bound(apexes_, x, lambda);
  }
  std::string phase_ = "protection";
  std::string budget_message_;
  long ticks_ = 0;
  double last_progress_ = 0;
  double ortho_tolerance_ = 0;  // relative to diag_ + the distance from mid_
  Point3 mid_{0, 0, 0};         // the centre of the input's bounding box
  mutable long exact_orthocenters_ = 0;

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
  // hint), and each vertex's until the sliver phases.
  RestrictedTable<Entry> restricted_;
  bool surface_changed_ = false;
  // Scratch of the insertions, kept from one to the next: the conflict zone
  // and the restricted facets it removes.
  std::vector<Facet> conflict_boundary_, conflict_internal_;
  std::vector<CH> conflict_cells_;
  OldFacets old_;
  std::vector<CH> star_;
  PumpZone zone_;  // scratch of the exudation
  // label_cells() ran since the last rebuild(): every insertion labels the
  // cells it makes from then on.
  bool labels_kept_ = false;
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

}  // namespace delpsc::mesher
