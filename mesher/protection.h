// Protection (seed paper, section 3): protecting balls on corners and curves,
// and three seed balls on every patch without boundary, satisfying
// property 1 (adjacent balls on a curve overlap without containing each
// other's centers) and property 2 in its stronger form (balls of non-adjacent
// centers are disjoint, so no three balls share a point). Plain geometry; the
// distance queries come through SizingOracle (implemented with CGAL's AABB
// trees in mesher/domain.h).
#pragma once

#include <algorithm>
#include <array>
#include <map>
#include <tuple>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "mesher/ball_topology.h"
#include "mesher/polyline.h"
#include "psc/incidence.h"
#include "psc/psc.h"

namespace delpsc::mesher {

// The elements containing a point (sorted ids).
struct Containing {
  std::vector<int> corners, curves, patches;
};

class SizingOracle {
 public:
  virtual ~SizingOracle() = default;
  // min(cap, 0.45 * distance from p to every curve and patch not in `in`,
  // 0.33 * distance to every corner not in `in`).
  virtual double bound(const Point3& p, const Containing& in, double cap) const = 0;
};

struct Ball {
  Point3 center{0, 0, 0};
  double radius = 0;
  int dim = 0;      // 0 corner, 1 curve, 2 patch seed
  int element = 0;  // corner, curve or patch id
  double s = 0;     // arc length along the curve (dim 1)
};

struct ProtectionOptions {
  double cap = 1;      // largest radius
  // The largest radius at a point where it is below cap (local refinement);
  // empty: cap everywhere.
  std::function<double(const Point3&)> cap_at;
  // Protection property 3(b) at placement when set: every ball B(c, r) is
  // shrunk until B(c, 2r) meets its curve in one arc and each incident
  // patch (a seed's own) in a disk (the ball Mesh2Complex's Disk Condition
  // repairs rely on, Lemma 5.2), before any surface point exists.
  const BallTopology* topology = nullptr;
  // Protection property 3(a) at placement when > 0 (radians): every ball is
  // shrunk until the normals of each incident patch inside B(c, 2r) vary by
  // at most this (patch_normal_variation()).
  double normal_bound = 0;
  double floor = 0;    // smallest radius ball refinement may reach
  int max_rounds = 200;
};

class Protection {
 public:
  Protection(const Psc& psc, const Incidences& inc, const SizingOracle& oracle,
             ProtectionOptions options);

  // Places every ball and repairs until the properties hold. False when a
  // ball would have to shrink below the floor (message() says which).
  bool build();
  // Ball refinement: halves the given balls (indices into balls()),
  // re-covers their curves and re-checks. False when the floor is reached;
  // `why` says what asked for it in that message.
  bool shrink(const std::vector<int>& ball_ids, const std::string& why);

  // Corners first (index = corner id), then each curve's balls in order
  // along it, then the patch seeds. Indices change after build()/shrink().
  const std::vector<Ball>& balls() const { return balls_; }
  // Per curve: the ball indices in order, end corners included (a closed
  // curve lists its first ball again at the end).
  const std::vector<std::vector<int>>& curve_sequences() const { return sequences_; }
  bool adjacent(int a, int b) const;
  long refinements() const { return refinements_; }
  const std::string& message() const { return message_; }
  const Polyline& polyline(int curve) const { return polylines_[curve]; }

  // Pairs of balls breaking a property (for tests): "adjacent" pairs whose
  // balls do not overlap properly, "disjoint" pairs that intersect.
  std::vector<std::array<int, 2>> violations() const;

 private:
  struct Cone { double s, r; };
  double corner_radius(int k) const;
  double cap_at(const Point3& p) const { return opt_.cap_at ? std::min(opt_.cap, opt_.cap_at(p)) : opt_.cap; }
  bool cover_curve(int c, std::vector<Ball>& out) const;
  void assemble();
  bool shrink_ball(const Ball& b, const std::string& why);
  std::string violation_reason(const Ball& a, const Ball& b, bool adjacent) const;  // for messages
  // Why B(c, 2r) of a ball breaks property 3(b), "" when it holds (decided
  // once per centre and radius).
  std::string topology_violation(const Ball& b);
  // Why B(c, 2r) breaks property 3(a), "" when it holds (decided once per
  // centre and radius).
  std::string normal_violation(const Ball& b);
  const std::vector<int>& patches_at(const Ball& b) const;
  bool place_all();

  const Psc& psc_;
  const Incidences& inc_;
  const SizingOracle& oracle_;
  ProtectionOptions opt_;
  double diagonal_;  // of the input's bounding box, for messages
  std::vector<Polyline> polylines_;
  std::vector<double> corner_cap_;
  std::vector<std::vector<Cone>> curve_cones_;
  std::vector<std::array<double, 3>> seed_cap_;
  std::vector<std::vector<int>> seed_patches_;  // {p} for patch p
  std::vector<double> corner_r_;
  std::vector<std::vector<Ball>> curve_balls_;  // interior balls per curve
  std::vector<bool> curve_dirty_;
  std::vector<bool> curve_failed_;
  std::vector<Ball> balls_;
  std::vector<std::vector<int>> sequences_;
  std::vector<std::vector<int>> neighbours_;
  std::map<std::tuple<int, int, double, double>, std::string> topology_seen_;
  std::map<std::tuple<int, int, double, double>, std::string> normals_seen_;
  long refinements_ = 0;
  std::string message_;
};

}  // namespace delpsc::mesher
