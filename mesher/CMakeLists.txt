# DelPSC, the reference mesher. CGAL's Regular_triangulation_3 is shared by
# the stages' files through the private header detail/triangulation.h.
add_library(delpsc_mesher
  mesher.cpp
  triangulation.cpp
  restricted_surface.cpp
  mesh2.cpp
  mesh3.cpp
  surface_slivers.cpp
  move_point.cpp
  sliver_relocation.cpp
  sliver_steiner.cpp
  sliver_exudation.cpp
  output.cpp
  protection.cpp
  polyline.cpp
  apex_sizing.cpp
  ball_topology.cpp
  ball_normals.cpp
  disk_condition.cpp
  report.cpp
)
target_include_directories(delpsc_mesher PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_mesher PUBLIC delpsc_psc PRIVATE CGAL::CGAL)
delpsc_warnings(delpsc_mesher)
