# Parametric and random PSCs with known topology (issue 5). CGAL only in
# triangulate_planar.cpp.
add_library(delpsc_generators
  registry.cpp
  builder.cpp
  triangulate_planar.cpp
  small_angle.cpp
  nonmanifold.cpp
  smooth.cpp
  polyhedral.cpp
  composite.cpp
)
target_include_directories(delpsc_generators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_generators PUBLIC delpsc_psc PRIVATE CGAL::CGAL)
delpsc_warnings(delpsc_generators)
