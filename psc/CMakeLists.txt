# The domain model: PSC, validation, readers/writers, the stratified mesh.
# CGAL is used only inside import_surface.cpp and crossings.cpp; VTK only in
# mesh_vtu.cpp.
add_library(delpsc_psc
  psc.cpp
  atomic_file.cpp
)
target_include_directories(delpsc_psc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_psc
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
delpsc_warnings(delpsc_psc)
