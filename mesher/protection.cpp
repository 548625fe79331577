#include "mesher/protection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "mesher/ball_normals.h"

namespace delpsc::mesher {

namespace {

// Radii vary along a curve at most this fast (per unit arc length): keeps
// consecutive balls of similar size, so one spacing rule fits all.
constexpr double kLipschitz = 0.25;
// Interior balls are spaced kSpacing * h apart and have radius at most
// kRadiusOfChord times the chord to their neighbours: overlap without
// containing each other's centers, and next-but-one balls disjoint.
constexpr double kSpacing = 1.3;
constexpr double kRadiusOfChord = 0.75;
// Relative margin by which the properties must hold.
constexpr double kMargin = 0.02;

// h on a sampled stretch, linear between samples.
struct Sampled {
  std::vector<double> s, h;
  double at(double x) const {
    if (x <= s.front()) return h.front();
    if (x >= s.back()) return h.back();
    const size_t i = std::upper_bound(s.begin(), s.end(), x) - s.begin() - 1;
    const double t = (x - s[i]) / (s[i + 1] - s[i]);
    return h[i] + t * (h[i + 1] - h[i]);
  }
};

}  // namespace

Protection::Protection(const Psc& psc, const Incidences& inc, const SizingOracle& oracle,
                       ProtectionOptions options)
    : psc_(psc), inc_(inc), oracle_(oracle), opt_(options), diagonal_(bounding_box(psc.vertices).diagonal()) {
  for (const Curve& c : psc.curves) polylines_.emplace_back(psc, c);
  corner_cap_.assign(psc.corners.size(), opt_.cap);
  curve_cones_.resize(psc.curves.size());
  seed_cap_.assign(psc.patches.size(), {opt_.cap, opt_.cap, opt_.cap});
  for (size_t p = 0; p < psc.patches.size(); ++p) seed_patches_.push_back({static_cast<int>(p)});
  curve_balls_.resize(psc.curves.size());
  curve_dirty_.assign(psc.curves.size(), true);
  curve_failed_.assign(psc.curves.size(), false);
}

double Protection::corner_radius(int k) const {
  const Point3& c = psc_.vertices[psc_.corners[k]];
  Containing in;
  in.corners = {k};
  in.curves = inc_.corner_curves[k];
  in.patches = inc_.corner_patches[k];
  double r = oracle_.bound(c, in, std::min(corner_cap_[k], cap_at(c)));
  // An incident curve must leave the ball: a fifth of its farthest reach.
  for (int cv : inc_.corner_curves[k]) {
    double reach = 0;
    for (const Point3& p : polylines_[cv].points()) reach = std::max(reach, distance(p, c));
    r = std::min(r, 0.2 * reach);
  }
  return r;
}

bool Protection::cover_curve(int c, std::vector<Ball>& out) const {
  out.clear();
  const Polyline& poly = polylines_[c];
  const double len = poly.length();
  const bool closed = poly.closed();
  Containing in;
  in.curves = {c};
  in.patches = inc_.curve_patches[c];
  const auto ends = inc_.curve_corners[c];
  const double ra = closed ? 0 : corner_r_[ends[0]];
  const double rb = closed ? 0 : corner_r_[ends[1]];
  const auto& cones = curve_cones_[c];
  auto cone_cap = [&](double s) {
    double cap = opt_.cap;
    for (const Cone& k : cones) {
      double d = std::abs(s - k.s);
      if (closed) d = std::min(d, len - d);
      cap = std::min(cap, k.r + kLipschitz * d);
    }
    return cap;
  };
  auto bound_at = [&](double s) {
    const Point3 x = poly.at(s);
    return oracle_.bound(x, in, std::min(cone_cap(s), cap_at(x)));
  };

  // Samples: polyline vertices and a uniform grid, refined where h is small
  // compared with the spacing (outside the end corners' balls).
  std::vector<double> ss(poly.arc().begin(), poly.arc().end());
  const double step0 = std::max(std::min(opt_.cap * 0.5, len / 8), len * 1e-6);
  for (double s = step0; s < len; s += step0) ss.push_back(s);
  std::sort(ss.begin(), ss.end());
  ss.erase(std::unique(ss.begin(), ss.end(),
                       [&](double a, double b) { return b - a < len * 1e-12; }),
           ss.end());
  if (ss.back() < len) ss.push_back(len);
  std::vector<double> rr(ss.size());
  for (size_t i = 0; i < ss.size(); ++i) rr[i] = bound_at(ss[i]);
  for (int round = 0; round < 40; ++round) {
    std::vector<double> ns, nr;
    bool split = false;
    for (size_t i = 0; i + 1 < ss.size(); ++i) {
      ns.push_back(ss[i]);
      nr.push_back(rr[i]);
      const double gap = ss[i + 1] - ss[i];
      const bool in_corner = !closed && (ss[i + 1] < 0.5 * ra || ss[i] > len - 0.5 * rb);
      if (!in_corner && gap > 0.4 * std::min(rr[i], rr[i + 1]) && gap > len * 1e-9 &&
          ss.size() < 400000) {
        const double m = 0.5 * (ss[i] + ss[i + 1]);
        ns.push_back(m);
        nr.push_back(bound_at(m));
        split = true;
      }
    }
    ns.push_back(ss.back());
    nr.push_back(rr.back());
    ss.swap(ns);
    rr.swap(nr);
    if (!split) break;
  }
  // Lipschitz envelope of the bound (twice around for a closed curve).
  Sampled h{ss, rr};
  const size_t n = ss.size();
  for (int pass = 0; pass < (closed ? 2 : 1); ++pass) {
    for (size_t i = 1; i < n; ++i)
      h.h[i] = std::min(h.h[i], h.h[i - 1] + kLipschitz * (ss[i] - ss[i - 1]));
    if (closed) h.h[0] = h.h[n - 1] = std::min(h.h[0], h.h[n - 1]);
    for (size_t i = n - 1; i-- > 0;)
      h.h[i] = std::min(h.h[i], h.h[i + 1] + kLipschitz * (ss[i + 1] - ss[i]));
    if (closed) h.h[0] = h.h[n - 1] = std::min(h.h[0], h.h[n - 1]);
  }
  // Slightly below the envelope: the bound is only known at the samples.
  for (double& x : h.h) x *= 0.9;

  // The balls at both ends: corners, or for a closed curve a first ball.
  Point3 ca, cb;
  double rA, rB;
  if (closed) {
    Ball b0{poly.at(0), h.at(0), 1, c, 0};
    out.push_back(b0);
    ca = cb = b0.center;
    rA = rB = b0.radius;
  } else {
    ca = psc_.vertices[psc_.corners[ends[0]]];
    cb = psc_.vertices[psc_.corners[ends[1]]];
    rA = ra;
    rB = rb;
  }
  // First interior center: where the ball of radius h overlaps the end
  // ball by half of h (searching from that end).
  auto solve = [&](bool from_start, double& result) {
    auto g = [&](double s) {
      return distance(poly.at(s), from_start ? ca : cb) - (from_start ? rA : rB) - 0.5 * h.at(s);
    };
    if (from_start) {
      for (size_t i = 1; i < n; ++i)
        if (g(ss[i]) >= 0) {
          double lo = ss[i - 1], hi = ss[i];
          for (int it = 0; it < 50; ++it) {
            const double m = 0.5 * (lo + hi);
            (g(m) >= 0 ? hi : lo) = m;
          }
          result = hi;
          return true;
        }
    } else {
      for (size_t i = n - 1; i-- > 0;)
        if (g(ss[i]) >= 0) {
          double lo = ss[i], hi = ss[i + 1];
          for (int it = 0; it < 50; ++it) {
            const double m = 0.5 * (lo + hi);
            (g(m) >= 0 ? lo : hi) = m;
          }
          result = lo;
          return true;
        }
    }
    return false;
  };
  double s1 = 0, sn = 0;
  if (!solve(true, s1) || !solve(false, sn)) return false;

  std::vector<double> pos;
  // Integral of 1/(kSpacing h) from s1 to sn on the samples.
  std::vector<double> grid{s1};
  for (double s : ss)
    if (s > s1 && s < sn) grid.push_back(s);
  grid.push_back(sn);
  std::vector<double> cum(grid.size(), 0.0);
  for (size_t i = 1; i < grid.size(); ++i) {
    const double a = h.at(grid[i - 1]), b = h.at(grid[i]);
    cum[i] = cum[i - 1] + (grid[i] - grid[i - 1]) * 0.5 * (1 / a + 1 / b) / kSpacing;
  }
  const double total = sn > s1 ? cum.back() : 0;
  if (total < 0.4) {
    pos.push_back(0.5 * (s1 + sn));
  } else {
    const int intervals = std::max(1, static_cast<int>(std::lround(total)));
    for (int k = 0; k <= intervals; ++k) {
      const double level = total * k / intervals;
      size_t i = std::lower_bound(cum.begin(), cum.end(), level) - cum.begin();
      if (i == 0) {
        pos.push_back(grid[0]);
        continue;
      }
      if (i >= cum.size()) i = cum.size() - 1;
      const double t = (cum[i] > cum[i - 1]) ? (level - cum[i - 1]) / (cum[i] - cum[i - 1]) : 0;
      pos.push_back(grid[i - 1] + t * (grid[i] - grid[i - 1]));
    }
  }
  std::vector<Point3> centers;
  for (double s : pos) centers.push_back(poly.at(s));
  for (size_t k = 0; k < pos.size(); ++k) {
    double r = h.at(pos[k]);
    if (k > 0) r = std::min(r, kRadiusOfChord * distance(centers[k - 1], centers[k]));
    if (k + 1 < pos.size()) r = std::min(r, kRadiusOfChord * distance(centers[k], centers[k + 1]));
    out.push_back(Ball{centers[k], r, 1, c, pos[k]});
  }
  return true;
}

void Protection::assemble() {
  balls_.clear();
  sequences_.assign(psc_.curves.size(), {});
  for (size_t k = 0; k < psc_.corners.size(); ++k)
    balls_.push_back(Ball{psc_.vertices[psc_.corners[k]], corner_r_[k], 0, static_cast<int>(k), 0});
  for (size_t c = 0; c < psc_.curves.size(); ++c) {
    auto& seq = sequences_[c];
    const auto ends = inc_.curve_corners[c];
    if (!psc_.curves[c].closed) seq.push_back(ends[0]);
    for (const Ball& b : curve_balls_[c]) {
      seq.push_back(static_cast<int>(balls_.size()));
      balls_.push_back(b);
    }
    if (!psc_.curves[c].closed) seq.push_back(ends[1]);
    else if (!seq.empty()) seq.push_back(seq.front());
  }
  // Seeds: three far-apart vertices of every patch without boundary.
  for (size_t p = 0; p < psc_.patches.size(); ++p) {
    if (!inc_.patch_curves[p].empty()) continue;
    std::vector<int> verts;
    for (const auto& t : psc_.patches[p].triangles) verts.insert(verts.end(), t.begin(), t.end());
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    std::vector<int> corner_verts(psc_.corners.begin(), psc_.corners.end());
    std::sort(corner_verts.begin(), corner_verts.end());
    std::vector<int> cand;
    for (int v : verts)
      if (!std::binary_search(corner_verts.begin(), corner_verts.end(), v)) cand.push_back(v);
    if (cand.size() < 3) continue;
    std::vector<int> pick{*std::min_element(cand.begin(), cand.end(), [&](int a, int b) {
      return psc_.vertices[a] < psc_.vertices[b];
    })};
    while (pick.size() < 3) {
      int best = -1;
      double best_d = -1;
      for (int v : cand) {
        double d = 1e300;
        for (int q : pick) d = std::min(d, distance(psc_.vertices[v], psc_.vertices[q]));
        if (d > best_d) best_d = d, best = v;
      }
      pick.push_back(best);
    }
    double pair = 1e300;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j)
        pair = std::min(pair, distance(psc_.vertices[pick[i]], psc_.vertices[pick[j]]));
    Containing in;
    in.patches = {static_cast<int>(p)};
    for (int i = 0; i < 3; ++i) {
      const Point3& x = psc_.vertices[pick[i]];
      const double r = std::min(oracle_.bound(x, in, std::min(seed_cap_[p][i], cap_at(x))), 0.3 * pair);
      balls_.push_back(Ball{x, r, 2, static_cast<int>(p), static_cast<double>(i)});
    }
  }
  neighbours_.assign(balls_.size(), {});
  for (const auto& seq : sequences_)
    for (size_t i = 0; i + 1 < seq.size(); ++i) {
      if (seq[i] == seq[i + 1]) continue;
      neighbours_[seq[i]].push_back(seq[i + 1]);
      neighbours_[seq[i + 1]].push_back(seq[i]);
    }
  for (auto& nb : neighbours_) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
}

bool Protection::adjacent(int a, int b) const {
  const auto& nb = neighbours_[a];
  return std::binary_search(nb.begin(), nb.end(), b);
}

std::vector<std::array<int, 2>> Protection::violations() const {
  std::vector<std::array<int, 2>> bad;
  std::vector<int> order(balls_.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto lo = [&](int i) { return balls_[i].center[0] - balls_[i].radius; };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return lo(a) != lo(b) ? lo(a) < lo(b) : a < b;
  });
  for (size_t ii = 0; ii < order.size(); ++ii) {
    const Ball& a = balls_[order[ii]];
    const double hi = a.center[0] + a.radius;
    for (size_t jj = ii + 1; jj < order.size() && lo(order[jj]) <= hi; ++jj) {
      const int i = std::min(order[ii], order[jj]), j = std::max(order[ii], order[jj]);
      const Ball& p = balls_[i];
      const Ball& q = balls_[j];
      const double d = distance(p.center, q.center);
      // Margins relative to the smaller ball: sizes may differ a lot.
      const double m = kMargin * std::min(p.radius, q.radius);
      if (adjacent(i, j)) {
        if (!(std::max(p.radius, q.radius) < d - m && d < p.radius + q.radius - m)) bad.push_back({i, j});
      } else if (d <= p.radius + q.radius + m) {
        bad.push_back({i, j});
      }
    }
  }
  // Adjacent pairs far apart never meet in the sweep: check them directly.
  for (size_t i = 0; i < balls_.size(); ++i)
    for (int j : neighbours_[i]) {
      if (j <= static_cast<int>(i)) continue;
      const double d = distance(balls_[i].center, balls_[j].center);
      const double m = kMargin * std::min(balls_[i].radius, balls_[j].radius);
      if (d >= balls_[i].radius + balls_[j].radius - m) bad.push_back({static_cast<int>(i), j});
    }
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  return bad;
}

// Why ball `a` must shrink for its pair with `b`: the two features and how
// far apart the balls' centres are, absolutely and as a share of the diagonal.
std::string Protection::violation_reason(const Ball& a, const Ball& b, bool adjacent) const {
  const double d = distance(a.center, b.center);
  char size[96];
  std::snprintf(size, sizeof size, "centres %.3g apart, %.2g of the diagonal", d, d / std::max(diagonal_, 1e-300));
  const std::string other = element_name(static_cast<Stratum>(b.dim), b.element);
  if (adjacent) return "it and its neighbour along the curve, the ball on " + other + ", do not overlap as they must: " + size;
  return "it meets the ball on " + other + ", which it must not: " + size;
}

// The patches incident to a ball's centre (a seed's own patch).
const std::vector<int>& Protection::patches_at(const Ball& b) const {
  if (b.dim == 0) return inc_.corner_patches[b.element];
  if (b.dim == 1) return inc_.curve_patches[b.element];
  return seed_patches_[b.element];
}

std::string Protection::topology_violation(const Ball& b) {
  const auto key = std::make_tuple(b.dim, b.element, b.s, b.radius);
  if (auto it = topology_seen_.find(key); it != topology_seen_.end()) return it->second;
  const double R = 2 * b.radius;
  std::string why;
  if (b.dim == 1 && !opt_.topology->curve_is_arc(b.element, b.center, R))
    why = "twice its radius meets " + element_name(Stratum::Curve, b.element) + " in more than one arc (property 3(b))";
  for (int p : patches_at(b))
    if (why.empty() && !opt_.topology->patch_is_disk(p, b.center, R))
      why = "twice its radius meets " + element_name(Stratum::Patch, p) + " in more than a disk (property 3(b))";
  return topology_seen_[key] = why;
}

std::string Protection::normal_violation(const Ball& b) {
  const auto key = std::make_tuple(b.dim, b.element, b.s, b.radius);
  if (auto it = normals_seen_.find(key); it != normals_seen_.end()) return it->second;
  std::string why;
  for (int p : patches_at(b)) {
    const double angle =
        patch_normal_variation(psc_, p, b.center, 2 * b.radius, opt_.topology ? &opt_.topology->boxes() : nullptr);
    if (angle <= opt_.normal_bound) continue;
    char degrees[96];
    std::snprintf(degrees, sizeof degrees, " with normals %.3g degrees apart, above the bound of %.3g (property 3(a))",
                  angle * 180 / M_PI, opt_.normal_bound * 180 / M_PI);
    why = "twice its radius meets " + element_name(Stratum::Patch, p) + degrees;
    break;
  }
  return normals_seen_[key] = why;
}

bool Protection::shrink_ball(const Ball& b, const std::string& why) {
  const double r = 0.5 * b.radius;
  if (r < opt_.floor) {
    char sizes[160];
    std::snprintf(sizes, sizeof sizes, " of radius %.3g (%.2g of the diagonal) would shrink below the floor radius %.3g (%.2g)",
                  b.radius, b.radius / std::max(diagonal_, 1e-300), opt_.floor, opt_.floor / std::max(diagonal_, 1e-300));
    message_ = "a protecting ball on " + element_name(static_cast<Stratum>(b.dim), b.element) + sizes + ": " + why +
               "; a feature this small is below the floor: scale the model up or merge the features";
    return false;
  }
  if (b.dim == 0) {
    corner_cap_[b.element] = std::min(corner_cap_[b.element], r);
    for (int cv : inc_.corner_curves[b.element]) curve_dirty_[cv] = true;
  } else if (b.dim == 1) {
    curve_cones_[b.element].push_back(Cone{b.s, r});
    curve_dirty_[b.element] = true;
  } else {
    auto& cap = seed_cap_[b.element][static_cast<int>(b.s)];
    cap = std::min(cap, r);
  }
  ++refinements_;
  return true;
}

bool Protection::place_all() {
  corner_r_.assign(psc_.corners.size(), 0);
  for (size_t k = 0; k < psc_.corners.size(); ++k) corner_r_[k] = corner_radius(static_cast<int>(k));
  for (size_t c = 0; c < psc_.curves.size(); ++c) {
    if (!curve_dirty_[c]) continue;
    curve_failed_[c] = !cover_curve(static_cast<int>(c), curve_balls_[c]);
    curve_dirty_[c] = false;
  }
  assemble();
  return true;
}

bool Protection::build() {
  for (int round = 0; round < opt_.max_rounds; ++round) {
    place_all();
    // Each ball to halve with why, for the message when it cannot be.
    std::vector<std::pair<Ball, std::string>> to_shrink;
    for (size_t c = 0; c < psc_.curves.size(); ++c) {
      if (!curve_failed_[c]) continue;
      const std::string why = "no room for balls along " + element_name(Stratum::Curve, static_cast<int>(c)) +
                              " between its end balls";
      if (psc_.curves[c].closed) {
        to_shrink.push_back({Ball{{0, 0, 0}, 0.5 * opt_.cap, 1, static_cast<int>(c), 0}, why});
        for (const Cone& k : curve_cones_[c]) to_shrink.back().first.radius = std::min(to_shrink.back().first.radius, k.r);
      } else {
        for (int e : inc_.curve_corners[c]) to_shrink.push_back({balls_[e], why});
      }
    }
    for (const auto& v : violations()) {
      const Ball &a = balls_[v[0]], &b = balls_[v[1]];
      if (std::getenv("DELPSC_DEBUG"))
        std::fprintf(stderr, "violation %d:%d s=%g r=%g  -  %d:%d s=%g r=%g  d=%g adj=%d\n", a.dim, a.element, a.s,
                     a.radius, b.dim, b.element, b.s, b.radius, distance(a.center, b.center), adjacent(v[0], v[1]));
      to_shrink.push_back({a, violation_reason(a, b, adjacent(v[0], v[1]))});
      to_shrink.push_back({b, violation_reason(b, a, adjacent(v[0], v[1]))});
    }
    if (opt_.topology)
      for (const Ball& b : balls_)
        if (std::string why = topology_violation(b); !why.empty()) to_shrink.push_back({b, why});
    if (opt_.normal_bound > 0)
      for (const Ball& b : balls_)
        if (std::string why = normal_violation(b); !why.empty()) to_shrink.push_back({b, why});
    if (to_shrink.empty()) return true;
    // One halving per ball per round, in a fixed order.
    auto key = [](const Ball& x) { return std::tie(x.dim, x.element, x.s); };
    std::stable_sort(to_shrink.begin(), to_shrink.end(),
                     [&](const auto& x, const auto& y) { return key(x.first) < key(y.first); });
    to_shrink.erase(std::unique(to_shrink.begin(), to_shrink.end(),
                                [&](const auto& x, const auto& y) { return key(x.first) == key(y.first); }),
                    to_shrink.end());
    for (const auto& [ball, why] : to_shrink)
      if (!shrink_ball(ball, why)) return false;
  }
  message_ = "protection did not settle within " + std::to_string(opt_.max_rounds) + " rounds";
  return false;
}

bool Protection::shrink(const std::vector<int>& ball_ids, const std::string& why) {
  std::vector<Ball> bs;
  for (int i : ball_ids) bs.push_back(balls_[i]);
  for (const Ball& b : bs)
    if (!shrink_ball(b, why)) return false;
  return build();
}

}  // namespace delpsc::mesher
