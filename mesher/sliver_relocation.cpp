// Relocation of volume points (after CGAL's sliver perturber): a volume
// point of a tetrahedron below the sliver bound moves a short way, away from
// the plane of its opposite face or towards the ideal apex above that face.
// A move stays only if the smallest dihedral angle of the labelled cells it
// replaces goes up and every restricted facet keeps its patches (and no new
// one appears); otherwise the point is moved back, which gives back the same
// cells and facets (the regular triangulation of a point set is unique). The
// output is then still the restricted Delaunay complex of its weighted
// points, with the Disk Condition read off the same facets. Only unweighted
// volume points move, never within 2r of a protecting ball (Mesh3Complex's
// rule for volume points) and never out of their volume; their cells then
// never meet a curve (D1 lies in the balls, where some ball's power is
// negative and theirs is not). The work is bounded by counts, not by time.
// Most tries used to be undone: a move that changes no cell (v's star stays
// regular) is now judged exactly before it is made, and one that changes
// cells is first judged on a local regular triangulation around v.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include "mesher/detail/mesher.h"
#include "mesher/tet_quality.h"

namespace delpsc::mesher {
namespace {

// Moves per point: each must raise the local minimum. Moves tried per point
// (made or undone) and per sliver, the best-looking candidates first: the
// caps bound the work.
constexpr unsigned char kMaxMoves = 4;
constexpr unsigned char kMaxTriesPerPoint = 12;
constexpr size_t kTries = 4;
// Candidate steps: along the opposite face's normal, in mean edge lengths
// of that face, and towards the ideal apex, as fractions of the way.
constexpr double kNormalSteps[] = {0.05, 0.1, 0.2, 0.3};
constexpr double kApexSteps[] = {0.15, 0.3, 0.5};

using LocalRT = CGAL::Regular_triangulation_3<Traits>;

// The regular triangulation of the vertices of v's star and of the cells
// around it, without v (built once for all of v's candidates): moving v to
// x there makes the cone from x over the boundary of x's conflict zone, and
// the cells of v's hole (those in conflict with v) that x's zone leaves.
// guess(x) is the smallest dihedral angle of those cells and of the cells
// they replace (v's star and the rest of x's zone): the move's worth when no
// farther vertex matters, cheaper than the move and its undo; nullopt when
// x's cells reach that set's hull or x would be hidden.
class LocalStar {
 public:
  struct Guess {
    double made, replaced;
  };

  LocalStar(const RT& rt, VH vh, const std::vector<CH>& star, double star_quality) : star_quality_(star_quality) {
    std::vector<std::pair<int, VH>> near;
    for (CH c : star)
      for (int i = 0; i < 4; ++i) {
        const CH n = c->neighbor(i);
        for (int j = 0; j < 4; ++j) {
          const VH u = n->vertex(j);
          if (u != vh && !rt.is_infinite(u)) near.emplace_back(u->info().id, u);
        }
      }
    std::sort(near.begin(), near.end());  // by id: a fixed insertion order
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (const auto& [id, u] : near) base_.insert(u->point());
    const std::vector<LocalRT::Cell_handle> hole = conflicts(vh->point(), nullptr);
    for (LocalRT::Cell_handle c : hole) hole_.emplace_back(c, base_.is_infinite(c) ? -1.0 : dihedral(c));
    std::sort(hole_.begin(), hole_.end());
  }

  std::optional<Guess> guess(const Point3& x) {
    const WP wp(to_cgal(x), 0.0);
    boundary_.clear();
    std::vector<LocalRT::Cell_handle> zone = conflicts(wp, &boundary_);
    if (zone.empty()) return std::nullopt;  // x would be hidden, or on a vertex
    Guess g{180, star_quality_};
    for (const LocalRT::Facet& f : boundary_) {
      std::array<Point3, 3> p;
      for (int j = 1; j < 4; ++j) {
        const auto u = f.first->vertex((f.second + j) & 3);
        if (base_.is_infinite(u)) return std::nullopt;
        p[j - 1] = from_cgal(u->point().point());
      }
      g.made = std::min(g.made, min_dihedral_deg(x, p[0], p[1], p[2]));
    }
    std::sort(zone.begin(), zone.end());
    for (const auto& [c, q] : hole_)
      if (!std::binary_search(zone.begin(), zone.end(), c)) {
        if (q < 0) return std::nullopt;
        g.made = std::min(g.made, q);
      }
    for (LocalRT::Cell_handle c : zone) {
      if (base_.is_infinite(c)) return std::nullopt;
      const auto in_hole = std::lower_bound(hole_.begin(), hole_.end(), std::make_pair(c, -2.0));
      if (in_hole == hole_.end() || in_hole->first != c) g.replaced = std::min(g.replaced, dihedral(c));
    }
    return g;
  }

 private:
  // The cells of base_ in conflict with wp (empty when it would be hidden
  // or falls on a vertex), and their boundary facets into `boundary`.
  std::vector<LocalRT::Cell_handle> conflicts(const WP& wp, std::vector<LocalRT::Facet>* boundary) const {
    std::vector<LocalRT::Cell_handle> cells;
    LocalRT::Locate_type lt;
    int li, lj;
    const LocalRT::Cell_handle c = base_.locate(wp, lt, li, lj);
    if (lt == LocalRT::VERTEX) return cells;
    if (boundary)
      base_.find_conflicts(wp, c, std::back_inserter(*boundary), std::back_inserter(cells));
    else
      base_.find_conflicts(wp, c, CGAL::Emptyset_iterator(), std::back_inserter(cells));
    return cells;
  }
  double dihedral(LocalRT::Cell_handle c) const {
    const auto p = [&](int i) { return from_cgal(c->vertex(i)->point().point()); };
    return min_dihedral_deg(p(0), p(1), p(2), p(3));
  }

  const double star_quality_;
  LocalRT base_;
  std::vector<std::pair<LocalRT::Cell_handle, double>> hole_;  // sorted; -1: infinite
  std::vector<LocalRT::Facet> boundary_;
};

using V3d = std::array<double, 3>;
V3d sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point3 along(const Point3& p, const V3d& d, double t) { return {p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2]}; }

}  // namespace

bool Mesher::relocatable(int v) const {
  const VertexRecord& r = records_[v];
  return r.dim == 3 && r.ball < 0 && r.radius == 0 && r.vh != VH();
}

// Where v may go: away from the protecting balls, at least twice a pumped
// neighbour's radius from it (exudation's bound on pumped radii still holds
// then), inside its own volume, on no other vertex.
bool Mesher::may_move_to(int v, const Point3& x) {
  if (near_protecting_ball(x)) return false;
  std::vector<VH> around;
  rt_.adjacent_vertices(records_[v].vh, std::back_inserter(around));
  for (VH u : around) {
    if (rt_.is_infinite(u)) continue;
    const VertexRecord& q = records_[u->info().id];
    if (q.ball < 0 && q.radius > 0 && distance(x, q.p) < 2 * q.radius) return false;
  }
  RT::Locate_type lt;
  int li, lj;
  rt_.locate(WP(to_cgal(x), 0.0), lt, li, lj, records_[v].vh->cell());
  if (lt == RT::VERTEX) return false;
  return domain_.volume_of(to_cgal(x)) == records_[v].element;
}

// The candidate positions of v for the sliver with vertex ids `ids`.
std::vector<Point3> Mesher::relocation_candidates(int v, const std::array<int, 4>& ids) const {
  std::array<Point3, 3> f;
  int n = 0;
  for (int u : ids)
    if (u != v) f[n++] = records_[u].p;
  const Point3& p = records_[v].p;
  const V3d a = sub(f[1], f[0]), b = sub(f[2], f[0]);
  V3d normal{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  const double len = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  if (!(len > 0)) return {};
  const V3d up = sub(p, f[0]);
  const double side = up[0] * normal[0] + up[1] * normal[1] + up[2] * normal[2] < 0 ? -1 : 1;
  for (double& c : normal) c *= side / len;
  const double edge = (distance(f[0], f[1]) + distance(f[1], f[2]) + distance(f[2], f[0])) / 3;
  const Point3 centroid{(f[0][0] + f[1][0] + f[2][0]) / 3, (f[0][1] + f[1][1] + f[2][1]) / 3,
                        (f[0][2] + f[1][2] + f[2][2]) / 3};
  const Point3 apex = along(centroid, normal, std::sqrt(2.0 / 3.0) * edge);  // the regular tetrahedron's
  std::vector<Point3> out;
  for (double s : kNormalSteps) out.push_back(along(p, normal, s * edge));
  for (double t : kApexSteps) out.push_back(along(p, sub(apex, p), t));
  return out;
}

double Mesher::labelled_quality(const std::vector<CH>& cells) const {
  double q = 180;
  for (CH c : cells)
    if (!rt_.is_infinite(c) && c->info().id >= 0) q = std::min(q, cell_dihedral(c));
  return q;
}

// The smallest dihedral angle of v's labelled star cells with v at x and
// the cells kept (a guess of the move's worth); -1 when a cell of the star
// would turn over (x outside the star's kernel).
double Mesher::star_quality_at(int v, const Point3& x) const {
  double q = 180;
  for (CH c : star_) {
    std::array<Point3, 4> now, moved;
    for (int i = 0; i < 4; ++i) {
      const int u = c->vertex(i)->info().id;
      now[i] = records_[u].p;
      moved[i] = u == v ? x : now[i];
    }
    const double before = signed_volume6(now[0], now[1], now[2], now[3]);
    const double after = signed_volume6(moved[0], moved[1], moved[2], moved[3]);
    if (!(before * after > 0)) return -1;
    if (c->info().id >= 0) q = std::min(q, min_dihedral_deg(moved[0], moved[1], moved[2], moved[3]));
  }
  return q;
}

bool Mesher::star_stays(int v, const Point3& x) {
  const VH vh = records_[v].vh;
  const WP from = vh->point();
  vh->set_point(WP(to_cgal(x), 0.0));  // for CGAL's predicates; put back below
  bool stays = true;
  const auto orientation = rt_.geom_traits().orientation_3_object();
  for (CH c : star_) {
    if (rt_.is_infinite(c)) { stays = false; break; }
    if (orientation(c->vertex(0)->point().point(), c->vertex(1)->point().point(), c->vertex(2)->point().point(),
                    c->vertex(3)->point().point()) != CGAL::POSITIVE) { stays = false; break; }
    for (int i = 0; i < 4 && stays; ++i) {
      const CH n = c->neighbor(i);
      const VH w = n->vertex(n->index(c));
      // The same symbolic perturbation as CGAL's insertions: the regular
      // triangulation it would build is this one.
      stays = !rt_.is_infinite(w) && rt_.side_of_power_sphere(c, w->point(), true) == CGAL::ON_UNBOUNDED_SIDE;
    }
    if (!stays) break;
  }
  vh->set_point(from);
  return stays;
}

// A move that changes no cell: its quality is star_quality_at()'s and its
// restricted facets are judged on the moved star (pump_keeps_surface()
// with the star as the zone), so it is made only when kept.
bool Mesher::move_in_place(int v, const Point3& x) {
  PumpZone& zone = zone_;
  zone.cells = star_;
  zone.boundary.clear();
  const VH vh = records_[v].vh;
  for (CH c : star_) zone.boundary.emplace_back(c, c->index(vh));
  const WP wp(to_cgal(x), 0.0);
  if (!pump_keeps_surface(v, wp, zone)) return false;
  OldFacets& old = old_;
  old.clear();
  take_zone_restricted(star_, old);
  vh->set_point(wp);
  records_[v].p = x;
  for (CH c : star_) c->info().has_ortho = false;
  store_cells_facets(star_, old);
  if (surface_changed_ || !gone(old).empty()) ++result_.stats.relocate_surface_changes;  // never, pump_keeps_surface() said so
  return true;
}

// The best allowed move of a vertex of the sliver, the best-looking
// candidates tried first; false when none raised the local minimum with the
// surface kept (each refused move undone).
bool Mesher::relocate_sliver(const SliverItem& item, std::vector<MoveBudget>& budget, std::vector<CH>& changed) {
  std::vector<Relocation> candidates;
  for (int v : item.ids) {
    if (!relocatable(v) || budget[v].moves >= kMaxMoves || budget[v].tries >= kMaxTriesPerPoint) continue;
    star_.clear();
    rt_.incident_cells(records_[v].vh, std::back_inserter(star_));
    const double now = labelled_quality(star_);
    for (const Point3& x : relocation_candidates(v, item.ids)) {
      const double q = star_quality_at(v, x);
      if (q > now) candidates.push_back({q, v, x});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Relocation& a, const Relocation& b) { return a.quality > b.quality; });
  MeshStats& stats = result_.stats;
  size_t tried = 0;
  changed.clear();
  // Per vertex of the sliver: a move undone gives the same cells back.
  std::map<int, std::unique_ptr<LocalStar>> locals;
  for (const Relocation& c : candidates) {
    if (tried == kTries) break;
    if (budget[c.v].tries >= kMaxTriesPerPoint || !may_move_to(c.v, c.x)) continue;
    star_.clear();
    rt_.incident_cells(records_[c.v].vh, std::back_inserter(star_));
    const bool stays = star_stays(c.v, c.x);
    // The cells change: the star's guess is off. A local guess first, for
    // a star inside its volume (the local cells have no labels).
    const bool inside = std::all_of(star_.begin(), star_.end(), [](CH s) { return s->info().id >= 0; });
    if (!stays && inside) {
      auto& local = locals[c.v];
      if (!local) local = std::make_unique<LocalStar>(rt_, records_[c.v].vh, star_, labelled_quality(star_));
      const std::optional<LocalStar::Guess> guess = local->guess(c.x);
      if (guess && !(guess->made > guess->replaced)) {
        ++stats.relocate_guessed_worse;
        continue;
      }
    }
    ++tried;
    ++budget[c.v].tries;
    if (stays) {
      ++stats.relocate_in_place;
      if (!move_in_place(c.v, c.x)) {
        ++stats.relocate_rejected;
        continue;
      }
      ++budget[c.v].moves;
      ++stats.relocate_moves;
      changed.insert(changed.end(), star_.begin(), star_.end());
      return true;
    }
    const Point3 from = records_[c.v].p;
    const MoveOutcome m = try_move(c.v, c.x, old_);
    if (m.better()) {
      ++budget[c.v].moves;
      ++stats.relocate_moves;
      changed.insert(changed.end(), star_.begin(), star_.end());
      return true;
    }
    ++(m.surface_checked ? stats.relocate_rejected : stats.relocate_worse);
    move_back(c.v, from, old_, m.surface_checked);
    // The same tetrahedra as before, in new cells: queued again.
    changed.insert(changed.end(), star_.begin(), star_.end());
  }
  return false;
}

// Worst tetrahedron first; a tetrahedron whose angle changed since it was
// queued (a vertex moved) waits for its turn again.
void Mesher::relocate_slivers() {
  phase_ = "relocate";
  const double start = seconds();
  const double bound = params_.criteria.sliver_bound;
  SliverQueue queue(bound);
  const long slivers = fill_sliver_queue(queue);
  if (result_.stats.seconds_relocate == 0) result_.stats.relocate_slivers = slivers;  // the first pass's
  std::vector<MoveBudget> budget(records_.size());
  std::vector<CH> changed;
  while (!queue.empty() && !out_of_budget()) {
    const SliverItem item = queue.top();
    queue.pop();
    if (!holds(item) || item.cell->info().id < 0) continue;
    if (cell_dihedral(item.cell) != item.angle) {
      consider_sliver(queue, item.cell);
      continue;
    }
    relocate_sliver(item, budget, changed);
    for (CH c : changed)
      if (rt_.tds().cells().is_used(c)) consider_sliver(queue, c);
  }
  result_.stats.seconds_relocate += seconds() - start;
}

}  // namespace delpsc::mesher
