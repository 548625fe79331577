# The independent checkers (issue 4). CGAL lives in input_geometry.cpp (AABB
# trees) and tbp/power_diagram.cpp (the weighted Voronoi diagram): the only
# two CGAL-heavy translation units. PHAT (header-only) only in homology.cpp.
# Never links or includes mesher/.
add_library(delpsc_verify
  verify.cpp
  finding_kinds.cpp
  report.cpp
  assign_labels.cpp
  homology.cpp
  surface_topology.cpp
  input_geometry.cpp
  check_vertices.cpp
  check_manifold.cpp
  patch_orientation.cpp
  check_boundary.cpp
  check_topology.cpp
  check_tbp.cpp
  tbp/power_diagram.cpp
  tbp/input_walks.cpp
  tbp/crossings.cpp
  tbp/judge.cpp
  tbp/faces_edges.cpp
  tbp/faces_curves.cpp
  tbp/faces_cells.cpp
  tbp/compare.cpp
  power_predicates.cpp
  voronoi_edge_cover.cpp
  mesh_predicates.cpp
  on_element.cpp
  check_quality.cpp
)
target_include_directories(delpsc_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_verify PUBLIC delpsc_psc PRIVATE CGAL::CGAL)
delpsc_warnings(delpsc_verify)
add_subdirectory(oracle)
