// Mesh2Complex (seed section 4): Disk Condition repairs first (lowest vertex
// id first), then size refinement (largest size first); ball refinement where
// a point would fall on a ball or repairs cannot help; seeds for patches and
// points of D1 that no Voronoi edge meets yet.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "mesher/detail/mesher.h"

namespace delpsc::mesher {

bool Mesher::refine_ball(int ball) {
  ++result_.stats.ball_refinements;
  std::vector<VertexRecord> keep;
  for (const VertexRecord& k : records_)
    if (k.ball < 0 && k.dim >= 2) keep.push_back(k);
  // Mesh2Complex asks for it where a surface point would fall on the ball or
  // the Disk Condition cannot be repaired at the ball's point.
  if (!protection_->shrink({ball}, "the surface next to it needs a smaller ball (Disk Condition or a point on the ball)")) {
    budget_message_ = protection_->message();
    return false;
  }
  rebuild(keep);
  return true;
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
      if (records_[u].ball >= 0 && (q < 0 || records_[u].radius > records_[q].radius)) q = u;
    if (q < 0 || records_[q].radius <= 0) return Outcome::Skipped;
    const VertexRecord& r = records_[q];
    if (std::getenv("DELPSC_DEBUG"))
      std::fprintf(stderr, "ball refinement: point on ball %d (%d:%d r=%g), size %g\n", q, r.dim, r.element,
                   r.radius, size);
    return refine_ball(r.ball) ? Outcome::BallRefined : Outcome::Failed;
  }
  if (insert_point(h.x, refinement_record(h.x, 2, h.patch), hint, nullptr) == VH()) return Outcome::Skipped;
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
    const double R = 2 * r.radius;
    bool ok = r.dim != 1 || ball_topology_.curve_is_arc(r.element, r.p, R);
    for (int s : traits_of(v).patches) ok = ok && ball_topology_.patch_is_disk(s, r.p, R);
    settled = ok ? 1 : 0;
  }
  return settled == 0;
}

// The Disk Condition at v, repaired when it fails: inserts the point
// realising the largest size(t, sigma) at v, or refines v's ball when there
// is nothing to insert or repairs make no progress.
void Mesher::repair_disk(int v) {
  const auto traits = [this](int q) -> const VertexTraits& { return traits_of(q); };
  const auto adjacent = [this](int a, int b) {
    const int ba = records_[a].ball, bb = records_[b].ball;
    return ba >= 0 && bb >= 0 && protection_->adjacent(ba, bb);
  };
  std::vector<std::pair<Key, const Hit*>> hits;
  const auto umb = umbrella(v, &hits);
  const DiskVerdict verdict = disk_condition(v, umb, traits, adjacent);
  if (verdict == DiskVerdict::Holds) return;
  const Hit* best = nullptr;
  Key best_key{};
  double best_size = 0;
  for (const auto& [k, h] : hits) {
    const double size = hit_size(k, *h);
    if (!best || size > best_size || (size == best_size && k < best_key)) best = h, best_key = k, best_size = size;
  }
  const int ball = records_[v].ball;
  // Repairs at a weighted point stop helping once they work inside its
  // ball's scale and the ball's own neighbourhood is at fault
  // (repairs_cannot_help), or once they work below the floor radius of ball
  // refinement, the finest scale the run resolves.
  const char* why = "no candidate";
  bool stuck = false;
  if (best && ball >= 0) {
    if (best_size < records_[v].radius && repairs_cannot_help(v))
      stuck = true, why = "no progress: protection property 3(b) fails in B(p, 2r)";
    else if (best_size < params_.protection.floor_rel * diag_)
      stuck = true, why = "no progress: sizes below the ball floor";
  }
  if (!best && verdict == DiskVerdict::Empty) {
    // No triangle at all at p yet: it may get some as the surface
    // refines; seed_empty_patches() helps at the end if not.
    starved_.push_back(v);
    return;
  }
  if ((!best || stuck) && ball >= 0) {
    // Nothing to insert (or repairs make no progress) at a weighted point:
    // the balls around it are too big.
    if (std::getenv("DELPSC_DEBUG"))
      std::fprintf(stderr, "ball refinement at %d (%d:%d r=%g): %s, %s\n", v, records_[v].dim, records_[v].element,
                   records_[v].radius, verdict_name(verdict), why);
    refine_ball(ball);
    return;
  }
  if (!best) return;
  const Hit h = *best;
  try_insert_surface_point(h, best_key, restricted_.find(best_key)->second.cell, true);
}

bool Mesher::mesh2() {
  phase_ = "surface";
  while (true) {
    if (out_of_budget()) return false;
    if (!dirty_.empty()) {
      const int v = dirty_.top();
      dirty_.pop();
      in_dirty_[v] = false;
      if (records_[v].dim < 0 || records_[v].dim == 3) continue;
      repair_disk(v);
      if (!budget_message_.empty()) return false;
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
      const Outcome o = try_insert_surface_point(copy, item.second, it->second.cell, false);
      if (o == Outcome::Failed) return false;
      continue;
    }
    size_queue_ = {};  // empty: give its storage back
    return true;
  }
}

bool Mesher::insert_seed(const Point3& x, int patch, CH hint) {
  if (insert_point(x, refinement_record(x, 2, patch), hint, nullptr) == VH()) return false;
  ++result_.stats.inserted_disk;
  return true;
}

// A point of D1 still without triangles on a patch containing it: a sample
// of that patch next to it (outside every ball), the centroid of an input
// triangle of the patch nearest to it. Returns how many points were
// inserted.
int Mesher::seed_starved_points() {
  int inserted = 0;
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
        if (power_distance(to_cgal(g), q->point()) > 1e-6 * lambda_ * lambda_) best = g, best_d = d;
      }
      if (best_d == 1e300) continue;
      inserted += insert_seed(best, sigma, hint);
    }
  }
  return inserted;
}

// A patch no Voronoi edge meets yet (a closed surface with only its three
// seed balls, a tiny patch) has no triangles and nothing to refine: insert
// its input vertex farthest (in power distance) from the sample. Starved
// points of D1 first. Returns how many points were inserted.
int Mesher::seed_empty_patches() {
  std::vector<char> has(psc_.patches.size(), 0);
  for (const auto& [k, e] : restricted_)
    for (const Hit& h : e.hits) has[h.patch] = 1;
  std::vector<char> on_curve(psc_.vertices.size(), 0);
  for (const Curve& c : psc_.curves)
    for (int v : c.vertices) on_curve[v] = 1;
  for (int v : psc_.corners) on_curve[v] = 1;
  int inserted = seed_starved_points();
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
        const double pw = power_distance(x, q->point());
        if (pw > best_pw || (pw == best_pw && v < best)) best_pw = pw, best = v;
      }
    if (best < 0) continue;
    inserted += insert_seed(psc_.vertices[best], static_cast<int>(p), hint);
  }
  return inserted;
}

}  // namespace delpsc::mesher
