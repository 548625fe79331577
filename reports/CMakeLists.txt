# Nightly correctness report and comparative benchmark. VTK rendering lives
# only in render.cpp.
add_library(delpsc_reports render.cpp manifest.cpp case_runner.cpp svg_plot.cpp html_report.cpp report.cpp bench.cpp run_files.cpp expected_failures.cpp
  history.cpp history_page.cpp slurm.cpp shard_costs.cpp)
target_include_directories(delpsc_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_reports PUBLIC delpsc_psc delpsc_harness delpsc_generators
  PRIVATE CGAL::CGAL VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage)
# VTK's object factories (the OpenGL2 render window) register through autoinit.
vtk_module_autoinit(TARGETS delpsc_reports MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
delpsc_warnings(delpsc_reports)
# GCC 12 sees nlohmann::json temporaries as maybe-uninitialized (a false positive).
set_source_files_properties(bench.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
