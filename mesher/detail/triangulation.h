// The mesher's CGAL types: the regular triangulation with the mesher's
// fields packed into CGAL's vertex and cell, the vertex records, and the
// restricted facets' hits. Private header of mesher/*.cpp (CGAL stays out of
// the public ones).
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <utility>
#include <vector>

#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Robust_weighted_circumcenter_filtered_traits_3.h>

#include "mesher/domain.h"

namespace delpsc::mesher {

using Traits = CGAL::Robust_weighted_circumcenter_filtered_traits_3<K>;
using WP = Traits::Weighted_point_3;
using Clock = std::chrono::steady_clock;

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
using CellBase = CGAL::Regular_triangulation_cell_base_3<Traits, CGAL::Triangulation_cell_base_3<Traits>,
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

using Tds = CGAL::Triangulation_data_structure_3<MesherVertex<>, MesherCell<CellBase>>;
static_assert(sizeof(Tds::Cell) <= 96, "the cell's fields no longer fit CGAL's tail padding");
static_assert(sizeof(Tds::Vertex) <= 48, "the vertex id no longer fits CGAL's tail padding");
using RT = CGAL::Regular_triangulation_3<Traits, Tds>;
using VH = RT::Vertex_handle;
using CH = RT::Cell_handle;
using Facet = RT::Facet;
using Key = std::array<int, 3>;  // a facet's vertex ids, sorted

// The power distance |x - p|^2 - w_p of x from a weighted point (w_p its
// squared radius).
inline double power_distance(const P3& x, const WP& p) {
  return CGAL::to_double(CGAL::squared_distance(x, p.point())) - p.weight();
}

// Where a vertex lives: dim -1 a far-away box point, 0 corner, 1 curve,
// 2 patch, 3 volume. 64 bytes: the Disk Condition's VertexTraits are kept
// per input element (Mesher::traits_of), not per vertex.
struct VertexRecord {
  Point3 p;
  double radius = 0;  // of its protecting ball; 0 for a refinement point
  double order = 0;   // position along the element, for the output numbering
  int dim = -1;
  int element = -1;
  int ball = -1;  // index into Protection::balls(), for weighted points
  VH vh;
  // The weight is the squared radius, computed here only, so that a reader
  // of the written radius gets the same weight.
  WP weighted_point() const { return WP(to_cgal(p), radius * radius); }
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

inline bool same_patches(const Hits& a, const Hits& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].patch != b[i].patch) return false;
  return true;
}

// Frees a container's storage (`x = {}` would assign an empty initializer
// list: cleared, its capacity kept).
template <class T>
void release(T& x) {
  T().swap(x);
}

}  // namespace delpsc::mesher
