// The one translation unit that uses VTK's rendering modules.
#include "reports/render.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetMapper.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <stdexcept>

#include "psc/atomic_file.h"
#include "psc/errors.h"

namespace delpsc {
namespace {

// A fixed qualitative palette (no randomness: pictures are reproducible).
const unsigned char kPalette[][3] = {{141, 160, 203}, {252, 141, 98}, {102, 194, 165}, {231, 138, 195},
                                     {166, 216, 84},  {255, 217, 47}, {229, 196, 148}, {179, 179, 179},
                                     {128, 177, 211}, {251, 128, 114}, {190, 186, 218}, {253, 180, 98}};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

vtkSmartPointer<vtkPoints> make_points(const StratifiedMesh& mesh) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  for (const Point3& p : mesh.points) pts->InsertNextPoint(p.data());
  return pts;
}

vtkSmartPointer<vtkActor> colored_faces(vtkPoints* pts, vtkCellArray* faces, vtkUnsignedCharArray* colors) {
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetPolys(faces);
  poly->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.25, 0.25, 0.25);
  actor->GetProperty()->SetLineWidth(0.5);
  return actor;
}

void add_color(vtkUnsignedCharArray* colors, int id) {
  const unsigned char* c = kPalette[((id % kPaletteSize) + kPaletteSize) % kPaletteSize];
  colors->InsertNextTuple3(c[0], c[1], c[2]);
}

vtkSmartPointer<vtkActor> surface_actor(const StratifiedMesh& mesh, vtkPoints* pts) {
  vtkNew<vtkCellArray> faces;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t.v[0], t.v[1], t.v[2]};
    faces->InsertNextCell(3, ids);
    add_color(colors, t.patch);
  }
  return colored_faces(pts, faces, colors);
}

// The faces of the tets whose centroid lies below the cut plane, each face
// drawn once: a solid half whose inside shows the tetrahedra.
vtkSmartPointer<vtkActor> cut_actor(const StratifiedMesh& mesh, vtkPoints* pts, int axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Point3& p : mesh.points) {
    lo = std::min(lo, p[axis]);
    hi = std::max(hi, p[axis]);
  }
  const double cut = 0.5 * (lo + hi);
  vtkNew<vtkCellArray> faces;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  static const int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (const auto& t : mesh.tets) {
    double c = 0;
    for (int v : t.v) c += mesh.points[v][axis] / 4;
    if (c > cut) continue;
    for (const auto& f : kFace) {
      const vtkIdType ids[3] = {t.v[f[0]], t.v[f[1]], t.v[f[2]]};
      faces->InsertNextCell(3, ids);
      add_color(colors, t.volume);
    }
  }
  return colored_faces(pts, faces, colors);
}

vtkSmartPointer<vtkActor> lines_actor(const StratifiedMesh& mesh, vtkPoints* pts) {
  vtkNew<vtkCellArray> lines;
  for (const auto& e : mesh.edges) {
    const vtkIdType ids[2] = {e.v[0], e.v[1]};
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkCellArray> verts;
  for (const auto& c : mesh.corners) {
    const vtkIdType id = c.vertex;
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetLines(lines);
  poly->SetVerts(verts);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.1, 0.1, 0.15);
  actor->GetProperty()->SetLineWidth(2.5);
  actor->GetProperty()->SetPointSize(7);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  return actor;
}

}  // namespace

void render_png(const StratifiedMesh& mesh, const std::string& png_path, const RenderOptions& options) {
  if (options.kind == RenderKind::Surface && mesh.triangles.empty() && mesh.edges.empty())
    throw InputError("render-empty", png_path, "nothing to draw: the mesh has no triangles or edges");
  if (options.kind == RenderKind::Cut && mesh.tets.empty())
    throw InputError("render-empty", png_path, "nothing to cut: the mesh has no tetrahedra");
  vtkSmartPointer<vtkPoints> pts = make_points(mesh);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  if (options.kind == RenderKind::Surface) {
    if (!mesh.triangles.empty()) renderer->AddActor(surface_actor(mesh, pts));
    renderer->AddActor(lines_actor(mesh, pts));
  } else {
    renderer->AddActor(cut_actor(mesh, pts, options.cut_axis));
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->SetSize(options.width, options.height);
  // z up, as CAD models and our generators are built; the camera looks at
  // the centre from the given azimuth and elevation.
  const Box3 box = bounding_box(mesh.points);
  const double az = options.azimuth_deg * M_PI / 180, el = options.elevation_deg * M_PI / 180;
  vtkCamera* camera = renderer->GetActiveCamera();
  double centre[3];
  for (int k = 0; k < 3; ++k) centre[k] = 0.5 * (box.min[k] + box.max[k]);
  const double d = 3 * (box.diagonal() > 0 ? box.diagonal() : 1);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + d * std::cos(el) * std::cos(az), centre[1] + d * std::cos(el) * std::sin(az),
                      centre[2] + d * std::sin(el));
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  camera->Zoom(0.95);
  window->Render();
  if (!window->IsCurrent() && !window->SupportsOpenGL())
    throw std::runtime_error("VTK found no OpenGL context; run under xvfb-run");
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  write_file_atomically(png_path, [&](const std::string& temp) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(temp.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    if (writer->GetErrorCode() != 0) throw InputError("output-writable", png_path, "cannot write " + png_path);
  });
}

}  // namespace delpsc
