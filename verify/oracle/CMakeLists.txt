# The independent oracle of the restricted Delaunay complex (issue 11, item 4).
# Shares no code with the tbp check: exact rationals by GMP (exact.cpp), CGAL
# only for the regular triangulation itself (weighted_delaunay.cpp, the one
# CGAL translation unit).
add_library(delpsc_oracle
  exact.cpp
  weighted_delaunay.cpp
  restricted_delaunay_oracle.cpp
  compare.cpp
)
target_include_directories(delpsc_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_oracle PUBLIC delpsc_psc gmpxx gmp PRIVATE CGAL::CGAL)
delpsc_warnings(delpsc_oracle)
