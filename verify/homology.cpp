// Z/2 Betti numbers. Elementary collapses first: a simplex with exactly one
// coface is removed with it, which keeps the homotopy type (a mesh of a ball
// collapses to almost nothing); the cofaces are counted, and their ids XORed
// so that a simplex with one coface knows which. PHAT then reduces the
// boundary matrix of what is left: faces ordered by dimension form a valid
// filtration, and every cell left unpaired is an essential class, so b_d
// counts the unpaired d-cells.
#include "verify/homology.h"

#include <algorithm>
#include <stdexcept>

#include <phat/boundary_matrix.h>
#include <phat/compute_persistence_pairs.h>
#include <phat/persistence_pairs.h>
#include <phat/representations/bit_tree_pivot_column.h>
#include <phat/algorithms/twist_reduction.h>

namespace delpsc {
namespace {

template <size_t N>
void sort_unique(std::vector<std::array<int, N>>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Sorts each simplex's vertices; a repeated one is not a simplex.
template <size_t N>
void normalize(std::vector<std::array<int, N>>& v) {
  for (auto& s : v) {
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end())
      throw std::invalid_argument("z2_betti_numbers: simplex with a repeated vertex");
  }
  sort_unique(v);
}

template <size_t N>
std::array<int, N - 1> drop(const std::array<int, N>& s, size_t skip) {
  std::array<int, N - 1> f{};
  for (size_t j = 0, k = 0; j < N; ++j)
    if (j != skip) f[k++] = s[j];
  return f;
}

// The (N-1)-faces of every simplex of `high`, appended to `low`.
template <size_t N>
void add_facets(const std::vector<std::array<int, N>>& high, std::vector<std::array<int, N - 1>>& low) {
  low.reserve(low.size() + high.size() * N);
  for (const auto& s : high)
    for (size_t i = 0; i < N; ++i) low.push_back(drop(s, i));
  sort_unique(low);
}

// Cells numbered globally (vertices, edges, triangles, tets) with the global
// ids of their facets: cell offset[d] + i has facets[d][i * (d + 1) + j].
struct Hasse {
  int top = -1;
  std::array<long, 5> offset{};
  std::array<std::vector<int>, 4> facets;
  long total() const { return offset[top + 1]; }
  int dim_of(long cell) const {
    int d = 0;
    while (cell >= offset[d + 1]) ++d;
    return d;
  }
  const int* facets_of(long cell, int d) const { return facets[d].data() + (cell - offset[d]) * (d + 1); }
};

template <size_t N>
void link_facets(const std::vector<std::array<int, N>>& high, const std::vector<std::array<int, N - 1>>& low,
                 long low_offset, std::vector<int>& out) {
  out.reserve(high.size() * N);
  for (const auto& s : high)
    for (size_t i = 0; i < N; ++i) {
      const auto f = drop(s, i);
      out.push_back(static_cast<int>(low_offset + (std::lower_bound(low.begin(), low.end(), f) - low.begin())));
    }
}

Hasse build_hasse(const SimplicialComplex& c) {
  Hasse h;
  h.top = c.dimension();
  const long n[4] = {static_cast<long>(c.vertices.size()), static_cast<long>(c.edges.size()),
                     static_cast<long>(c.triangles.size()), static_cast<long>(c.tets.size())};
  for (int d = 0; d < 4; ++d) h.offset[d + 1] = h.offset[d] + (d <= h.top ? n[d] : 0);
  if (h.top >= 1) {
    h.facets[1].reserve(c.edges.size() * 2);
    for (const auto& e : c.edges)
      for (int v : e)
        h.facets[1].push_back(static_cast<int>(std::lower_bound(c.vertices.begin(), c.vertices.end(), v) - c.vertices.begin()));
  }
  if (h.top >= 2) link_facets(c.triangles, c.edges, h.offset[1], h.facets[2]);
  if (h.top >= 3) link_facets(c.tets, c.triangles, h.offset[2], h.facets[3]);
  return h;
}

// Removes free pairs (sigma, its only coface tau) until none is left; the
// survivors form a subcomplex with the same homology.
std::vector<char> collapse(const Hasse& h) {
  const long total = h.total();
  std::vector<int> cofaces(total, 0), coface_xor(total, 0);
  for (int d = 1; d <= h.top; ++d)
    for (long c = h.offset[d]; c < h.offset[d + 1]; ++c)
      for (int j = 0; j <= d; ++j) {
        const int f = h.facets_of(c, d)[j];
        ++cofaces[f];
        coface_xor[f] ^= static_cast<int>(c);
      }
  std::vector<char> alive(total, 1);
  std::vector<int> stack;
  for (long c = h.offset[h.top]; c-- > 0;)
    if (cofaces[c] == 1) stack.push_back(static_cast<int>(c));
  auto detach = [&](int cell, int d, int except) {
    for (int j = 0; j <= d && d > 0; ++j) {
      const int f = h.facets_of(cell, d)[j];
      if (f == except) continue;
      --cofaces[f];
      coface_xor[f] ^= cell;
      if (alive[f] && cofaces[f] == 1) stack.push_back(f);
    }
  };
  while (!stack.empty()) {
    const int sigma = stack.back();
    stack.pop_back();
    if (!alive[sigma] || cofaces[sigma] != 1) continue;
    const int tau = coface_xor[sigma];
    const int d = h.dim_of(sigma);
    alive[sigma] = alive[tau] = 0;
    detach(tau, d + 1, sigma);
    detach(sigma, d, -1);
  }
  return alive;
}

}  // namespace

int SimplicialComplex::dimension() const {
  if (!tets.empty()) return 3;
  if (!triangles.empty()) return 2;
  if (!edges.empty()) return 1;
  return vertices.empty() ? -1 : 0;
}

SimplicialComplex closure(std::vector<std::array<int, 1>> vertices, std::vector<std::array<int, 2>> edges,
                          std::vector<std::array<int, 3>> triangles, std::vector<std::array<int, 4>> tets) {
  normalize(tets);
  normalize(triangles);
  normalize(edges);
  add_facets(tets, triangles);
  add_facets(triangles, edges);
  add_facets(edges, vertices);
  sort_unique(vertices);
  SimplicialComplex c;
  c.vertices.reserve(vertices.size());
  for (const auto& v : vertices) c.vertices.push_back(v[0]);
  c.edges = std::move(edges);
  c.triangles = std::move(triangles);
  c.tets = std::move(tets);
  return c;
}

SimplicialComplex closure(const std::vector<std::vector<int>>& simplices) {
  std::vector<std::array<int, 1>> v;
  std::vector<std::array<int, 2>> e;
  std::vector<std::array<int, 3>> t;
  std::vector<std::array<int, 4>> k;
  for (const auto& s : simplices) {
    switch (s.size()) {
      case 0: break;
      case 1: v.push_back({s[0]}); break;
      case 2: e.push_back({s[0], s[1]}); break;
      case 3: t.push_back({s[0], s[1], s[2]}); break;
      case 4: k.push_back({s[0], s[1], s[2], s[3]}); break;
      default: throw std::invalid_argument("z2_betti_numbers: simplex with more than four vertices");
    }
  }
  return closure(std::move(v), std::move(e), std::move(t), std::move(k));
}

std::vector<int> SimplicialComplex::z2_betti_numbers() const {
  const Hasse h = build_hasse(*this);
  if (h.top < 0) return {};
  const std::vector<char> alive = collapse(h);
  // The survivors, renumbered in order (still by dimension).
  std::vector<long> renumber(h.total(), -1);
  long n = 0;
  for (long i = 0; i < h.total(); ++i)
    if (alive[i]) renumber[i] = n++;
  phat::boundary_matrix<phat::bit_tree_pivot_column> matrix;
  matrix.set_num_cols(n);
  std::vector<phat::index> column;
  for (long i = 0; i < h.total(); ++i) {
    if (!alive[i]) continue;
    const int d = h.dim_of(i);
    column.clear();
    for (int j = 0; j <= d && d > 0; ++j) column.push_back(renumber[h.facets_of(i, d)[j]]);
    std::sort(column.begin(), column.end());
    matrix.set_dim(renumber[i], static_cast<phat::dimension>(d));
    matrix.set_col(renumber[i], column);
  }
  phat::persistence_pairs pairs;
  phat::compute_persistence_pairs<phat::twist_reduction>(pairs, matrix);
  std::vector<char> paired(n, 0);
  for (phat::index i = 0; i < pairs.get_num_pairs(); ++i) {
    paired[pairs.get_pair(i).first] = 1;
    paired[pairs.get_pair(i).second] = 1;
  }
  std::vector<int> betti(h.top + 1, 0);
  for (long i = 0; i < h.total(); ++i)
    if (alive[i] && !paired[renumber[i]]) ++betti[h.dim_of(i)];
  return betti;
}

long long SimplicialComplex::euler_characteristic() const {
  return static_cast<long long>(vertices.size()) - static_cast<long long>(edges.size()) +
         static_cast<long long>(triangles.size()) - static_cast<long long>(tets.size());
}

std::vector<int> z2_betti_numbers(const std::vector<std::vector<int>>& simplices) {
  return closure(simplices).z2_betti_numbers();
}

long long euler_characteristic(const std::vector<std::vector<int>>& simplices) {
  return closure(simplices).euler_characteristic();
}

}  // namespace delpsc
