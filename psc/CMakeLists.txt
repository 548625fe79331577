# The domain model: PSC, validation, readers/writers, the stratified mesh.
# CGAL lives only in crossings.cpp and surface_reader.cpp; VTK only in
# mesh_vtu.cpp (the three slow translation units).
add_library(delpsc_psc
  psc.cpp
  atomic_file.cpp
  incidence.cpp
  validate.cpp
  crossings.cpp
  psc_json.cpp
  surface_reader.cpp
  import_surface.cpp
  mesh_io.cpp
  mesh_medit.cpp
  mesh_vtu.cpp
)
target_include_directories(delpsc_psc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_psc
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
delpsc_warnings(delpsc_psc)
