// Compositions of families and random cases (what fuzzing draws and shrinks).
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "generators/builder.h"

namespace delpsc {

GeneratorCase random_generator_case(std::uint64_t seed, const std::vector<std::string>& families,
                                    const ParamValues& fineness_caps) {
  gen::Rng rng(seed ^ 0xD1B54A32D192ED03ULL);
  std::vector<const FamilyInfo*> pool;
  if (families.empty()) {
    for (const FamilyInfo& f : generator_families())
      if (f.name != "composite") pool.push_back(&f);
  } else {
    for (const std::string& name : families) {
      const FamilyInfo* f = find_generator_family(name);
      if (!f) throw std::invalid_argument("random_generator_case: unknown family " + name);
      pool.push_back(f);
    }
  }
  const FamilyInfo& f = *pool[rng.uniform_int(0, static_cast<int>(pool.size()) - 1)];
  GeneratorCase c;
  c.family = f.name;
  c.seed = rng.next() % 1000000 + 1;
  for (const ParamSpec& p : f.params) {
    double x = rng.uniform(p.min, p.max);
    auto cap = fineness_caps.find(p.name);
    if (cap != fineness_caps.end()) x = std::max(p.min, std::min(x, cap->second));
    if (p.integer) x = std::max(p.min, std::min(p.max, std::round(x)));
    c.params[p.name] = x;
  }
  return c;
}

Psc generate_case(const GeneratorCase& c) { return generate_psc(c.family, c.seed, c.params); }

std::string generator_command(const GeneratorCase& c) {
  std::ostringstream s;
  s.precision(17);
  s << "delpsc generate " << c.family << " --seed " << c.seed;
  for (const auto& [k, v] : c.params) s << " --set " << k << "=" << v;
  return s.str();
}

Psc combine_side_by_side(const std::vector<Psc>& parts, const std::string& name, double gap) {
  Psc out;
  out.name = name;
  Expected ex;
  std::vector<int> betti(4, 0);
  double diag = 0;
  for (const Psc& p : parts) diag = std::max(diag, bounding_box(p.vertices).diagonal());
  double x_end = 0;
  bool first = true;
  for (const Psc& p : parts) {
    if (!p.expected || !p.expected->complex_betti) throw std::logic_error("combine_side_by_side needs expected truth");
    const Box3 box = bounding_box(p.vertices);
    const double shift = first ? 0 : x_end + gap * diag - box.min[0];
    first = false;
    x_end = box.max[0] + shift;
    const int v0 = static_cast<int>(out.vertices.size()), vol0 = static_cast<int>(out.volumes.size());
    for (const Point3& q : p.vertices) out.vertices.push_back({q[0] + shift, q[1], q[2]});
    for (int c : p.corners) out.corners.push_back(c + v0);
    for (Curve c : p.curves) {
      for (int& v : c.vertices) v += v0;
      out.curves.push_back(std::move(c));
    }
    for (Patch pa : p.patches) {
      for (auto& t : pa.triangles)
        for (int& v : t) v += v0;
      for (int& vol : pa.volumes)
        if (vol >= 0) vol += vol0;
      out.patches.push_back(std::move(pa));
    }
    out.volumes.insert(out.volumes.end(), p.volumes.begin(), p.volumes.end());
    const Expected& e = *p.expected;
    ex.curves.insert(ex.curves.end(), e.curves.begin(), e.curves.end());
    ex.patches.insert(ex.patches.end(), e.patches.begin(), e.patches.end());
    ex.volumes.insert(ex.volumes.end(), e.volumes.begin(), e.volumes.end());
    for (std::size_t i = 0; i < e.complex_betti->size() && i < betti.size(); ++i) betti[i] += (*e.complex_betti)[i];
  }
  ex.complex_betti = betti;
  out.expected = ex;
  return out;
}

namespace gen {
namespace {

// Families cheap enough to compose (no marching tetrahedra), with their
// fineness parameters capped so a composite stays small.
const std::vector<std::string>& composable() {
  static const std::vector<std::string> names = {
      "wedge", "cone", "fan", "thin-slab", "sharp-corner", "book", "fin", "multi-volume", "touching", "sheets",
      "torus", "ellipsoid", "nested", "band", "box", "box-with-holes", "extruded-polygon", "convex-polytope", "part"};
  return names;
}

Psc make_composite(Rng& rng, const Params& p, const std::string& name) {
  const ParamValues caps = {{"rings", 6}, {"around", 16}, {"nu", 32}, {"nv", 16}, {"grid", 8}, {"subdivision", 6},
                            {"segments", 16}};
  std::vector<Psc> parts;
  for (int i = 0; i < p.integer("parts"); ++i)
    parts.push_back(generate_case(random_generator_case(rng.next(), composable(), caps)));
  return combine_side_by_side(parts, name);
}

}  // namespace

void register_composite_families(std::vector<FamilyEntry>& out) {
  out.push_back({{"composite", "composite",
                  "k random cases of the cheaper families, placed side by side (a disconnected complex)",
                  {{"parts", 2, 1, 4, true, "number of random cases combined"}}},
                 make_composite});
}

}  // namespace gen
}  // namespace delpsc
