# Other meshers as peers (TetGen and Gmsh as child processes, CGAL Mesh_3 in-process),
# their outputs turned into the project's StratifiedMesh. The two Mesh_3 units are
# the slowest translation units of the project: keep them apart.
add_library(delpsc_peers tetgen.cpp gmsh.cpp cgal_mesh3.cpp cgal_complex_mesh3.cpp rt3_ceiling.cpp)
target_include_directories(delpsc_peers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_peers PUBLIC delpsc_psc delpsc_harness PRIVATE CGAL::CGAL)
delpsc_warnings(delpsc_peers)
# Boost graph headers inside Mesh_3 trip this warning at -O2; it is not ours.
set_source_files_properties(cgal_mesh3.cpp cgal_complex_mesh3.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
