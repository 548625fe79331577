// VTK XML unstructured grid (.vtu): points with `weight` and `dimension`,
// cells (vertex, line, triangle, tetra) with `dimension` and `element`.
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <vector>

#include "psc/claimed_count.h"
#include "psc/errors.h"
#include "psc/mesh_formats.h"
#include "psc/vtu_binary_header.h"

namespace delpsc {
namespace {

// Collects VTK's error events instead of letting VTK print them, so that a
// malformed file becomes one InputError with VTK's own words in it.
class ErrorCatcher : public vtkCommand {
 public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (message.empty() && data) message = static_cast<const char*>(data);
    failed = true;
  }
  bool failed = false;
  std::string message;
};

// The counts a .vtu's <Piece> elements claim, checked against the file's
// size before VTK allocates from them. Even compressed, a point (three
// doubles) or a cell takes more than a thousandth of a byte: zlib, LZ4 and
// LZMA do not reach a ratio of 1000 on real coordinates and connectivity.
void require_vtu_counts_fit(const std::string& path) {
  const std::uintmax_t bytes = file_bytes(path);
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 20, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  for (const char* attribute : {"NumberOfPoints=\"", "NumberOfCells=\""})
    for (size_t at = head.find(attribute); at != std::string::npos; at = head.find(attribute, at + 1)) {
      const long long claimed = std::atoll(head.c_str() + at + std::strlen(attribute));
      const std::string what = attribute[8] == 'P' ? "points" : "cells";
      if (claimed < 0) throw InputError("vtu-syntax", path, path + ": a negative count of " + what);
      if (bytes > 0 && static_cast<std::uintmax_t>(claimed) / 1000 > bytes)
        throw InputError("claimed-count", path,
                         path + ": a <Piece> claims " + std::to_string(claimed) + " " + what + ", but the file's " +
                             std::to_string(bytes) + " bytes cannot hold more than " + std::to_string(1000 * bytes) +
                             ", even compressed [claimed-count]");
    }
}

// VTK 9.1 makes one output array per distinct Name, from the first piece's
// <PointData> and <CellData>, and then reads every piece's nested arrays into
// them by position: a repeated name (or a piece whose arrays differ from the
// first's) makes it read into a null array (SEGV in ReadArrayForCells, found
// by the vtu harness: tests/fuzz_readers/findings/vtu/). VTK's own parse of
// the XML (UpdateInformation) is checked here, before it reads any data.
void require_vtu_arrays_match(vtkXMLUnstructuredGridReader& reader, const std::string& path) {
  vtkXMLDataParser* parser = reader.GetXMLParser();
  vtkXMLDataElement* root = parser ? parser->GetRootElement() : nullptr;
  vtkXMLDataElement* grid = root ? root->FindNestedElementWithName("UnstructuredGrid") : nullptr;
  if (!grid) return;  // VTK says what is wrong when it reads
  auto fail = [&](const std::string& element, const std::string& why) {
    throw InputError("vtu-array-name", element, path + ": " + element + " " + why + " [vtu-array-name]");
  };
  std::vector<std::string> first[2];
  int piece = 0;
  for (int i = 0; i < grid->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = grid->GetNestedElement(i);
    if (std::strcmp(e->GetName(), "Piece") != 0) continue;
    const std::string where = "piece:" + std::to_string(piece);
    for (int s = 0; s < 2; ++s) {
      const char* section = s == 0 ? "PointData" : "CellData";
      std::vector<std::string> names;
      int sections = 0;
      for (int j = 0; j < e->GetNumberOfNestedElements(); ++j) {
        vtkXMLDataElement* data = e->GetNestedElement(j);
        if (std::strcmp(data->GetName(), section) != 0) continue;
        if (++sections > 1) fail(where, std::string("has two <") + section + "> sections");
        std::set<std::string> seen;
        for (int k = 0; k < data->GetNumberOfNestedElements(); ++k) {
          const char* name = data->GetNestedElement(k)->GetAttribute("Name");
          if (!name) continue;  // VTK skips unnamed arrays both times
          if (!seen.insert(name).second)
            fail(where, std::string("<") + section + "> has two arrays named '" + name + "'");
          names.push_back(name);
        }
      }
      if (piece == 0) first[s] = names;
      else if (names != first[s])
        fail(where, std::string("<") + section + "> has other arrays than piece:0's (VTK reads them by position)");
    }
    ++piece;
  }
}

// The types vtkXMLDataElement knows; anything else makes VTK's CreateArray
// return null, which VTK 9.1 dereferences for a <FieldData> array.
bool known_vtk_type(const char* type) {
  static const char* const known[] = {"Int8",  "UInt8",  "Int16",   "UInt16",  "Int32",  "UInt32",
                                      "Int64", "UInt64", "Float32", "Float64", "String", "Bit"};
  for (const char* k : known)
    if (std::strcmp(type, k) == 0) return true;
  return false;
}

// Why VTK 9.1 cannot read this array safely, or "" when it can: an unknown
// or missing type (null array, SEGV in ReadXMLInformation: the vtu fuzz
// harness), String bytes in binary or appended form (read unchecked: SEGV
// in ReadArrayValues), a component count below one (VTK sizes a vector
// from it) or above kMaxComponents.
std::string unreadable_array(vtkXMLDataElement& array) {
  constexpr long long kMaxComponents = 1 << 16;
  const char* type = array.GetAttribute("type");
  if (!type) return "has no type";
  if (!known_vtk_type(type)) return std::string("has the unknown type '") + type + "'";
  const char* format = array.GetAttribute("format");
  if (std::strcmp(type, "String") == 0 && (!format || std::strcmp(format, "ascii") != 0))
    return "is a String array not in ascii format (VTK 9.1 reads its bytes unchecked)";
  if (const char* components = array.GetAttribute("NumberOfComponents")) {
    char* end = nullptr;
    const long long n = std::strtoll(components, &end, 10);
    if (end == components || n < 1 || n > kMaxComponents)
      return std::string("has NumberOfComponents '") + components + "' (1 to " + std::to_string(kMaxComponents) + ")";
  }
  return "";
}

long long count_attribute(vtkXMLDataElement& e, const char* name) {
  const char* v = e.GetAttribute(name);
  return v ? std::max(0LL, std::atoll(v)) : 0;
}

// The values VTK allocates for an array before it reads any (tuples times
// components): the tuples are its piece's points or cells by section, a
// <FieldData> array's own NumberOfTuples.
long long claimed_values(vtkXMLDataElement& array, const std::string& section, const long long piece[2]) {
  const char* name = array.GetAttribute("Name");
  long long tuples = 0;
  if (section == "Points" || section == "PointData") tuples = piece[0];
  else if (section == "CellData" || (section == "Cells" && !(name && std::strcmp(name, "connectivity") == 0)))
    tuples = piece[1];
  else if (section == "FieldData") tuples = count_attribute(array, "NumberOfTuples");
  const long long components = std::max(1LL, count_attribute(array, "NumberOfComponents"));
  return tuples > std::numeric_limits<long long>::max() / components ? std::numeric_limits<long long>::max()
                                                                       : tuples * components;
}

// The arrays of a .vtu as VTK's own XML parser sees them, checked before
// VTK's reader builds anything from them. `where` names the element for
// the message: piece:N, then the section and the array's name or position;
// `piece` holds that piece's point and cell counts.
void check_arrays_in(vtkXMLDataElement& element, const std::string& where, const VtuBinaryLayout& layout,
                     const long long piece_counts[2]) {
  int piece = 0;
  for (int i = 0; i < element.GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* nested = element.GetNestedElement(i);
    const std::string name = nested->GetName();
    if (name == "Piece") {
      const long long counts[2] = {count_attribute(*nested, "NumberOfPoints"), count_attribute(*nested, "NumberOfCells")};
      check_arrays_in(*nested, "piece:" + std::to_string(piece++), layout, counts);
    } else if (name == "DataArray" || name == "Array") {
      const char* array = nested->GetAttribute("Name");
      const std::string label = (where.empty() ? "" : where + " ") + "<" + element.GetName() + "> array " +
                                (array ? std::string("'") + array + "'" : std::to_string(i));
      const std::string why = unreadable_array(*nested);
      if (!why.empty())
        throw InputError("vtu-array-type", label, layout.path + ": " + label + " " + why + " [vtu-array-type]");
      // As for a piece's counts: even compressed a value takes more than a
      // thousandth of a byte.
      const long long values = claimed_values(*nested, element.GetName(), piece_counts);
      if (layout.file_bytes > 0 && static_cast<std::uintmax_t>(values) / 1000 > layout.file_bytes)
        throw InputError("claimed-count", label,
                         layout.path + ": " + label + " claims " + std::to_string(values) + " values, but the file's " +
                             std::to_string(layout.file_bytes) + " bytes cannot hold more than " +
                             std::to_string(1000 * layout.file_bytes) + ", even compressed [claimed-count]");
      const char* format = nested->GetAttribute("format");
      require_binary_claim_fits(layout, format ? format : "", nested->GetXMLByteIndex(), nested->GetAttribute("offset"),
                                label);
    } else {
      check_arrays_in(*nested, where, layout, piece_counts);
    }
  }
}

void require_vtu_arrays_readable(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  vtkNew<vtkXMLDataParser> parser;
  vtkNew<ErrorCatcher> errors;
  parser->AddObserver(vtkCommand::ErrorEvent, errors);
  parser->SetStream(&stream);
  if (!parser->Parse() || !parser->GetRootElement()) return;  // the reader says what is wrong
  vtkXMLDataElement& root = *parser->GetRootElement();
  auto is = [&](const char* attribute, const char* value) {
    const char* a = root.GetAttribute(attribute);
    return a && std::strcmp(a, value) == 0;
  };
  VtuBinaryLayout layout;
  layout.path = path;
  layout.file_bytes = file_bytes(path);
  layout.word_bytes = is("header_type", "UInt64") ? 8 : 4;
  layout.compressed = root.GetAttribute("compressor") != nullptr;
  layout.big_endian = is("byte_order", "BigEndian");
  if (vtkXMLDataElement* appended = root.FindNestedElementWithName("AppendedData")) {
    layout.appended = parser->GetAppendedDataPosition();
    const char* encoding = appended->GetAttribute("encoding");
    layout.appended_base64 = encoding && std::strcmp(encoding, "base64") == 0;
  }
  const long long no_piece[2] = {0, 0};
  check_arrays_in(root, "", layout, no_piece);
}

// A cell's point count as its type needs it: VTK takes the counts from the
// offsets as they are, and a vertex of no points read past its list (found
// by the vtu harness). Other types are refused by the caller.
void require_cell_size(int type, vtkIdType points, vtkIdType cell, const std::string& path) {
  const int needed = type == VTK_VERTEX ? 1 : type == VTK_LINE ? 2 : type == VTK_TRIANGLE ? 3 : type == VTK_TETRA ? 4 : -1;
  if (needed < 0 || points == needed) return;
  const std::string where = "cell " + std::to_string(cell);
  throw InputError("vtu-cell-size", where,
                   path + ": " + where + " of VTK type " + std::to_string(type) + " has " + std::to_string(points) +
                       " points; it needs " + std::to_string(needed) + " [vtu-cell-size]");
}

vtkSmartPointer<vtkIntArray> int_array(const char* name, vtkIdType n) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

}  // namespace

void write_vtu(const StratifiedMesh& mesh, const std::string& path) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i) points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  grid->SetPoints(points);

  vtkNew<vtkDoubleArray> weight;
  weight->SetName("weight");
  weight->SetNumberOfValues(static_cast<vtkIdType>(mesh.points.size()));
  auto pdim = int_array("dimension", static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    weight->SetValue(static_cast<vtkIdType>(i), i < mesh.weights.size() ? mesh.weights[i] : 0.0);
    pdim->SetValue(static_cast<vtkIdType>(i), i < mesh.point_dimension.size() ? mesh.point_dimension[i] : -1);
  }
  grid->GetPointData()->AddArray(weight);
  grid->GetPointData()->AddArray(pdim);

  const vtkIdType ncells =
      static_cast<vtkIdType>(mesh.corners.size() + mesh.edges.size() + mesh.triangles.size() + mesh.tets.size());
  grid->Allocate(ncells);
  auto cdim = int_array("dimension", ncells);
  auto element = int_array("element", ncells);
  vtkIdType cell = 0;
  auto add = [&](int type, const int* v, int n, int dim, int id) {
    vtkIdType ids[4];
    for (int k = 0; k < n; ++k) ids[k] = v[k];
    grid->InsertNextCell(type, n, ids);
    cdim->SetValue(cell, dim);
    element->SetValue(cell, id);
    ++cell;
  };
  for (const auto& c : mesh.corners) add(VTK_VERTEX, &c.vertex, 1, 0, c.corner);
  for (const auto& e : mesh.edges) add(VTK_LINE, e.v.data(), 2, 1, e.curve);
  for (const auto& t : mesh.triangles) add(VTK_TRIANGLE, t.v.data(), 3, 2, t.patch);
  for (const auto& t : mesh.tets) add(VTK_TETRA, t.v.data(), 4, 3, t.volume);
  grid->GetCellData()->AddArray(cdim);
  grid->GetCellData()->AddArray(element);
  // Whether `element` holds this project's ids or another mesher's guesses.
  vtkNew<vtkIntArray> trusted;
  trusted->SetName("labels_trusted");
  trusted->InsertNextValue(mesh.labels_trusted ? 1 : 0);
  grid->GetFieldData()->AddArray(trusted);

  // VTK writes into memory and we write the file: VTK 9.1's own file output
  // frees an invalid pointer when the disk is full (vtkXMLUnstructuredGridWriter::
  // DeletePositionArrays on its out-of-disk-space path: the mesher aborted with
  // SIGABRT and left a partial file; found by tests/unit/reports/test_faults.cpp).
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  vtkNew<ErrorCatcher> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->WriteToOutputStringOn();
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1 || errors->failed)
    throw InputError("output-writable", path, "cannot write " + path + (errors->message.empty() ? "" : ": " + errors->message));
  const std::string text = writer->GetOutputString();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw InputError("output-writable", path, "cannot open " + path + " for writing: " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int error = errno;
  if (std::fclose(f) != 0 || !written)
    throw InputError("output-writable", path, "cannot write " + path + ": " + std::strerror(written ? errno : error));
}

StratifiedMesh read_vtu(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError("file-readable", path, "cannot open " + path);
    if (probe.peek() == std::ifstream::traits_type::eof())
      throw InputError("file-empty", path, path + ": the file is empty");
  }
  require_vtu_counts_fit(path);
  require_vtu_arrays_readable(path);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  vtkNew<ErrorCatcher> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(path.c_str());
  try {
    reader->UpdateInformation();
    if (!errors->failed) {
      require_vtu_arrays_match(*reader, path);
      reader->Update();
    }
  } catch (const std::bad_alloc&) {
    throw InputError("claimed-count", path, path + ": the counts it claims need more memory than there is [claimed-count]");
  }
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (errors->failed || !grid)
    throw InputError("vtu-syntax", path, path + ": not a readable VTK unstructured grid" +
                                             (errors->message.empty() ? "" : " (" + errors->message + ")"));
  StratifiedMesh mesh;
  const vtkIdType np = grid->GetNumberOfPoints();
  if (np == 0) throw InputError("vtu-syntax", path, path + ": has no points");
  mesh.points.resize(np);
  for (vtkIdType i = 0; i < np; ++i) grid->GetPoint(i, mesh.points[i].data());

  auto* weight = vtkDoubleArray::SafeDownCast(grid->GetPointData()->GetArray("weight"));
  auto* pdim = grid->GetPointData()->GetArray("dimension");
  mesh.has_weights = weight != nullptr;
  mesh.weights.assign(np, 0.0);
  mesh.point_dimension.assign(np, -1);
  for (vtkIdType i = 0; i < np; ++i) {
    if (weight) mesh.weights[i] = weight->GetValue(i);
    if (pdim) mesh.point_dimension[i] = static_cast<int>(pdim->GetTuple1(i));
  }

  auto* cdim = grid->GetCellData()->GetArray("dimension");
  auto* element = grid->GetCellData()->GetArray("element");
  auto* trusted = grid->GetFieldData() ? grid->GetFieldData()->GetArray("labels_trusted") : nullptr;
  if (trusted && trusted->GetNumberOfTuples() < 1)
    throw InputError("vtu-array-type", "<FieldData> array 'labels_trusted'",
                     path + ": <FieldData> array 'labels_trusted' has no value [vtu-array-type]");
  mesh.labels_trusted = cdim != nullptr && element != nullptr && (!trusted || trusted->GetTuple1(0) != 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    grid->GetCellPoints(c, ids);
    const int id = element ? static_cast<int>(element->GetTuple1(c)) : -1;
    require_cell_size(grid->GetCellType(c), ids->GetNumberOfIds(), c, path);
    auto v = [&](int k) { return static_cast<int>(ids->GetId(k)); };
    switch (grid->GetCellType(c)) {
      case VTK_VERTEX: mesh.corners.push_back({v(0), id}); break;
      case VTK_LINE: mesh.edges.push_back({{v(0), v(1)}, id}); break;
      case VTK_TRIANGLE: mesh.triangles.push_back({{v(0), v(1), v(2)}, id}); break;
      case VTK_TETRA: mesh.tets.push_back({{v(0), v(1), v(2), v(3)}, id}); break;
      default:
        throw InputError("vtu-cell-type", path, path + ": cell " + std::to_string(c) + " has VTK type " +
                                                    std::to_string(grid->GetCellType(c)) +
                                                    "; a stratified mesh holds vertices, lines, triangles and tetras only");
    }
  }
  check_mesh_consistency(mesh, path);
  return mesh;
}

}  // namespace delpsc
