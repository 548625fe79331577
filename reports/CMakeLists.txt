# Nightly correctness report and comparative benchmark. VTK rendering lives
# only in render.cpp.
add_library(delpsc_reports render.cpp)
target_include_directories(delpsc_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_reports PUBLIC delpsc_psc
  PRIVATE VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage)
# VTK's object factories (the OpenGL2 render window) register through autoinit.
vtk_module_autoinit(TARGETS delpsc_reports MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
delpsc_warnings(delpsc_reports)
