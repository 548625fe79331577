# The single `delpsc` executable: one file per subcommand.
add_executable(delpsc
  main.cpp
  numeric_options.cpp
  cmd_import.cpp
  cmd_info.cpp
  cmd_peer.cpp
  cmd_render.cpp
  cmd_report.cpp
  cmd_bench.cpp
)
target_include_directories(delpsc PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc PRIVATE delpsc_psc delpsc_peers delpsc_reports CLI11::CLI11)
delpsc_warnings(delpsc)
# delpsc generate (generators/)
target_sources(delpsc PRIVATE cmd_generate.cpp)
target_link_libraries(delpsc PRIVATE delpsc_generators)
# delpsc verify (verify/)
target_sources(delpsc PRIVATE cmd_verify.cpp)
target_link_libraries(delpsc PRIVATE delpsc_verify)
# delpsc mesh (mesher/)
target_sources(delpsc PRIVATE cmd_mesh.cpp mesh_progress.cpp)
target_link_libraries(delpsc PRIVATE delpsc_mesher delpsc_certify)
# delpsc fuzz (fuzz/)
target_sources(delpsc PRIVATE cmd_fuzz.cpp fuzz_summary.cpp)
target_link_libraries(delpsc PRIVATE delpsc_fuzz delpsc_harness)
