// Z/2 Betti numbers by PHAT: faces ordered by dimension form a valid
// filtration, and every cell left unpaired by the reduction is an essential
// class, so b_d counts the unpaired d-cells.
#include "verify/homology.h"

#include <algorithm>
#include <array>
#include <climits>
#include <stdexcept>

#include <phat/boundary_matrix.h>
#include <phat/compute_persistence_pairs.h>
#include <phat/persistence_pairs.h>
#include <phat/representations/default_representations.h>
#include <phat/algorithms/twist_reduction.h>

namespace delpsc {
namespace {

using Face = std::array<int, 4>;  // sorted ids, padded with INT_MAX

// All faces of every simplex, deduplicated, per dimension.
std::vector<std::vector<Face>> all_faces(const std::vector<std::vector<int>>& simplices) {
  std::vector<std::vector<Face>> faces(4);
  for (const auto& s : simplices) {
    if (s.empty()) continue;
    if (s.size() > 4) throw std::invalid_argument("z2_betti_numbers: simplex with more than four vertices");
    std::vector<int> v = s;
    std::sort(v.begin(), v.end());
    if (std::adjacent_find(v.begin(), v.end()) != v.end())
      throw std::invalid_argument("z2_betti_numbers: simplex with a repeated vertex");
    const int n = static_cast<int>(v.size());
    for (int mask = 1; mask < (1 << n); ++mask) {
      Face f{INT_MAX, INT_MAX, INT_MAX, INT_MAX};
      int k = 0;
      for (int i = 0; i < n; ++i)
        if (mask & (1 << i)) f[k++] = v[i];
      faces[k - 1].push_back(f);
    }
  }
  for (auto& f : faces) {
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
  }
  while (!faces.empty() && faces.back().empty()) faces.pop_back();
  return faces;
}

}  // namespace

std::vector<int> z2_betti_numbers(const std::vector<std::vector<int>>& simplices) {
  const auto faces = all_faces(simplices);
  if (faces.empty()) return {};
  std::vector<long> offset(faces.size() + 1, 0);
  for (size_t d = 0; d < faces.size(); ++d) offset[d + 1] = offset[d] + static_cast<long>(faces[d].size());

  phat::boundary_matrix<phat::vector_vector> matrix;
  matrix.set_num_cols(offset.back());
  std::vector<phat::index> column;
  for (size_t d = 0; d < faces.size(); ++d) {
    for (size_t i = 0; i < faces[d].size(); ++i) {
      const phat::index idx = offset[d] + static_cast<long>(i);
      matrix.set_dim(idx, static_cast<phat::dimension>(d));
      column.clear();
      if (d > 0) {
        const Face& f = faces[d][i];
        for (size_t skip = 0; skip <= d; ++skip) {
          Face g{INT_MAX, INT_MAX, INT_MAX, INT_MAX};
          int k = 0;
          for (size_t j = 0; j <= d; ++j)
            if (j != skip) g[k++] = f[j];
          const auto& lower = faces[d - 1];
          const auto it = std::lower_bound(lower.begin(), lower.end(), g);
          column.push_back(offset[d - 1] + (it - lower.begin()));
        }
        std::sort(column.begin(), column.end());
      }
      matrix.set_col(idx, column);
    }
  }
  phat::persistence_pairs pairs;
  phat::compute_persistence_pairs<phat::twist_reduction>(pairs, matrix);

  std::vector<char> paired(offset.back(), 0);
  for (phat::index i = 0; i < pairs.get_num_pairs(); ++i) {
    paired[pairs.get_pair(i).first] = 1;
    paired[pairs.get_pair(i).second] = 1;
  }
  std::vector<int> betti(faces.size(), 0);
  for (size_t d = 0; d < faces.size(); ++d)
    for (long i = offset[d]; i < offset[d + 1]; ++i)
      if (!paired[i]) ++betti[d];
  return betti;
}

long long euler_characteristic(const std::vector<std::vector<int>>& simplices) {
  const auto faces = all_faces(simplices);
  long long chi = 0;
  for (size_t d = 0; d < faces.size(); ++d) chi += (d % 2 == 0 ? 1 : -1) * static_cast<long long>(faces[d].size());
  return chi;
}

}  // namespace delpsc
