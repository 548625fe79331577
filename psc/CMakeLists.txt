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
  msh_input.cpp
  msh_read.cpp
  msh_write.cpp
  mesh_vtu.cpp
  vtu_binary_header.cpp
  version.cpp
)
target_include_directories(delpsc_psc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_psc
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE DELPSC_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS DELPSC_VERSION="${PROJECT_VERSION}-${DELPSC_GIT}")
delpsc_warnings(delpsc_psc)
