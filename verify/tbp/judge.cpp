// Findings of the tbp stages, and the one P2 rule all Voronoi faces share.
#include <algorithm>

#include "verify/tbp/tbp.h"

namespace delpsc::tbp {

void Judge::violation(int k, int j, const std::string& kind, const std::string& element, std::vector<int> simplex,
                      const std::string& message) {
  violations["violations_k" + std::to_string(k) + "_j" + std::to_string(j)]++;  // j = -1: P2
  add_finding(r, ctx, kind, element, std::move(simplex), message);
}

void Judge::p2(int k, std::vector<Elem> met, std::vector<int> simplex, const std::string& face) {
  std::sort(met.begin(), met.end());
  met.erase(std::unique(met.begin(), met.end()), met.end());
  if (met.size() < 2) return;
  bool ok = met[1].first > met[0].first;
  for (size_t a = 1; a < met.size() && ok; ++a) ok = closure.contains(met[a], met[0]);
  if (ok) return;
  std::string names;
  for (const auto& x : met) names += (names.empty() ? "" : ", ") + elem_name(x);
  violation(k, -1, "face-meets-non-incident-elements", elem_name(met[0]), std::move(simplex),
            face + " meets " + names + ": no unique lowest element incident to the others (P2)");
}

}  // namespace delpsc::tbp
