# Tests of the independent checkers. GUDHI (header-only) is the independent
# Betti computation test_homology compares PHAT's ranks against.
delpsc_add_gtest(test_verify_homology LABELS unit SOURCES test_homology.cpp LIBS delpsc_verify)
delpsc_add_gtest(test_verify_checks LABELS unit SOURCES test_checks.cpp fixtures.cpp LIBS delpsc_verify)
delpsc_add_gtest(test_verify_tbp LABELS unit SOURCES test_tbp.cpp test_tbp_complexes.cpp test_tbp_degenerate.cpp
                 test_power_predicates.cpp test_voronoi_edge_cover.cpp fixtures.cpp
                 LIBS delpsc_verify delpsc_oracle CGAL::CGAL)
delpsc_add_gtest(test_verify_foreign LABELS unit SOURCES test_foreign.cpp fixtures.cpp LIBS delpsc_verify delpsc_peers)
add_dependencies(test_verify_foreign delpsc)
delpsc_add_gtest(test_verify_oracle LABELS unit SOURCES test_oracle.cpp fixtures.cpp LIBS delpsc_verify delpsc_oracle)
# Every finding kind of verify/finding_kinds.h provoked by a mutation (mostly of DelPSC meshes).
delpsc_add_gtest(test_verify_finding_kinds LABELS unit
  SOURCES test_finding_kinds.cpp provokers_mesh.cpp provokers_tbp.cpp delpsc_cases.cpp fixtures.cpp
  LIBS delpsc_verify delpsc_mesher)
# Exact decisions (a tet of volume below 1e-30 in a DelPSC mesh) and the orientation rule.
delpsc_add_gtest(test_verify_exact LABELS unit
  SOURCES test_exact_decisions.cpp test_orientation.cpp delpsc_cases.cpp fixtures.cpp
  LIBS delpsc_verify delpsc_mesher delpsc_generators CGAL::CGAL)
