// The piecewise smooth complex (PSC): the input domain of DelPSC, as
// described in shared/psc-format.md section 1. Plain data, no CGAL.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace delpsc {

using Point3 = std::array<double, 3>;

// D1: a polyline through vertex indices. An open curve starts and ends at
// corners; a closed curve repeats no vertex (the last joins the first).
struct Curve {
  std::vector<int> vertices;
  bool closed = false;
  // Number of polyline edges (closed curves have one more).
  int edge_count() const {
    const int n = static_cast<int>(vertices.size());
    return closed ? n : n - 1;
  }
};

// D2: a set of triangles. volumes = {front, back}: the volume on the side the
// right-hand normal points to, then the other side; -1 means none.
struct Patch {
  std::vector<std::array<int, 3>> triangles;
  std::array<int, 2> volumes{-1, -1};
};

// D3: a region bounded by the patches that name it.
struct Volume {
  std::string name;
};

// Ground truth a file's writer knows (e.g. a generator). Every field optional.
struct ExpectedElement {
  std::optional<std::vector<int>> betti;  // Z/2 Betti numbers b0, b1, ...
  std::optional<int> boundary_loops;      // patches
  std::optional<bool> orientable;         // patches
  std::optional<bool> closed;             // curves
};

struct Expected {
  std::vector<ExpectedElement> curves;
  std::vector<ExpectedElement> patches;
  std::vector<ExpectedElement> volumes;
  std::optional<std::vector<int>> complex_betti;  // the whole |D|
};

struct Psc {
  std::string name;
  std::vector<Point3> vertices;
  std::vector<int> corners;  // vertex index of each corner
  std::vector<Curve> curves;
  std::vector<Patch> patches;
  std::vector<Volume> volumes;
  std::optional<Expected> expected;
};

// The stratum an element lives in.
enum class Stratum { Corner = 0, Curve = 1, Patch = 2, Volume = 3 };

// "corner:3", "curve:0", "patch:12", "volume:1": the names used in every
// message, report and output.
std::string element_name(Stratum stratum, int id);

// Axis-aligned bounding box of the vertices; {0,0,0},{0,0,0} when empty.
struct Box3 {
  Point3 min{0, 0, 0};
  Point3 max{0, 0, 0};
  double diagonal() const;
};
Box3 bounding_box(const std::vector<Point3>& points);

}  // namespace delpsc
