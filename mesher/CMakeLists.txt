# DelPSC, the reference mesher. CGAL (Regular_triangulation_3, AABB trees) is
# instantiated in mesher.cpp only: the one heavy translation unit.
add_library(delpsc_mesher
  mesher.cpp
  protection.cpp
  polyline.cpp
  apex_sizing.cpp
  ball_topology.cpp
  disk_condition.cpp
  report.cpp
)
target_include_directories(delpsc_mesher PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_mesher PUBLIC delpsc_psc PRIVATE CGAL::CGAL)
delpsc_warnings(delpsc_mesher)
