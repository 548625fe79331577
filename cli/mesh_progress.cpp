#include "cli/mesh_progress.h"

#include "psc/geometry.h"

namespace delpsc::cli {

double expected_vertices(const Psc& psc, double lambda, bool surface_only) {
  double area = 0;
  for (const auto& patch : psc.patches)
    for (const auto& t : patch.triangles)
      area += triangle_area(psc.vertices[t[0]], psc.vertices[t[1]], psc.vertices[t[2]]);
  const double triangles = 1.45 * area / (lambda * lambda);
  // Without tetrahedra only the surface's vertices: about half its triangles.
  return triangles * (surface_only ? 0.5 : 0.6);
}

MeshProgressLine::MeshProgressLine(std::FILE* out, bool terminal, double expected_vertices)
    : out_(out), terminal_(terminal), expected_(expected_vertices) {}

std::string MeshProgressLine::describe(const MeshProgress& p) const {
  const double rate = p.seconds > 0 ? p.vertices / p.seconds : 0;
  char buf[160];
  int n = std::snprintf(buf, sizeof buf, "delpsc mesh: %-10s %8ld vertices %6.1f s %7.0f/s", p.phase.c_str(),
                        p.vertices, p.seconds, rate);
  if (rate > 0 && expected_ > p.vertices && n > 0 && n < static_cast<int>(sizeof buf))
    std::snprintf(buf + n, sizeof buf - n, "  ~%.0f s left", (expected_ - p.vertices) / rate);
  else if (n > 0 && n < static_cast<int>(sizeof buf))
    std::snprintf(buf + n, sizeof buf - n, "  finishing");
  return buf;
}

void MeshProgressLine::update(const MeshProgress& p) {
  if (terminal_) {
    if (p.seconds < 1.0) return;  // short runs draw nothing
    std::fprintf(out_, "\r%-79s", describe(p).c_str());
    std::fflush(out_);
    shown_ = true;
    return;
  }
  if (p.phase == last_phase_) return;
  last_phase_ = p.phase;
  std::fprintf(out_, "%s\n", describe(p).c_str());
  shown_ = true;
}

void MeshProgressLine::finish() {
  if (terminal_ && shown_) std::fprintf(out_, "\n");
}

}  // namespace delpsc::cli
