delpsc_add_gtest(test_mesher LABELS unit
  SOURCES test_mesher.cpp test_disk_condition.cpp mesh_checks.cpp
  LIBS delpsc_mesher)
delpsc_add_gtest(test_mesh_cli LABELS unit
  SOURCES test_mesh_cli.cpp
  LIBS delpsc_psc)
add_dependencies(test_mesh_cli delpsc)
delpsc_add_gtest(test_mesher_inputs LABELS unit
  SOURCES test_mesher_inputs.cpp mesh_checks.cpp
  LIBS delpsc_mesher)
delpsc_add_gtest(test_mesher_slow LABELS slow
  SOURCES test_mesher_slow.cpp mesh_checks.cpp
  LIBS delpsc_mesher)
delpsc_add_gtest(test_triangle_grid LABELS unit
  SOURCES test_triangle_grid.cpp
  LIBS delpsc_mesher CGAL::CGAL)
delpsc_add_gtest(test_apex_sizing LABELS unit
  SOURCES test_apex_sizing.cpp mesh_checks.cpp
  LIBS delpsc_mesher delpsc_generators)
delpsc_add_gtest(test_disk_progress LABELS unit
  SOURCES test_disk_progress.cpp mesh_checks.cpp
  LIBS delpsc_mesher delpsc_generators)
delpsc_add_gtest(test_sliver_exudation LABELS unit
  SOURCES test_sliver_exudation.cpp mesh_checks.cpp
  LIBS delpsc_mesher delpsc_verify)
delpsc_add_gtest(test_mesh_quality LABELS unit
  SOURCES test_mesh_quality.cpp mesh_checks.cpp
  LIBS delpsc_mesher)
delpsc_add_gtest(test_sliver_relocation LABELS unit
  SOURCES test_sliver_relocation.cpp mesh_checks.cpp
  LIBS delpsc_mesher delpsc_verify)
delpsc_add_gtest(test_sliver_steiner LABELS unit
  SOURCES test_sliver_steiner.cpp mesh_checks.cpp
  LIBS delpsc_mesher delpsc_verify delpsc_generators)
delpsc_add_gtest(test_size_zones LABELS unit
  SOURCES test_size_zones.cpp
  LIBS delpsc_mesher delpsc_generators)
delpsc_add_gtest(test_surface_slivers LABELS unit
  SOURCES test_surface_slivers.cpp mesh_checks.cpp
  LIBS delpsc_mesher delpsc_verify)
delpsc_add_gtest(test_ball_normals LABELS unit
  SOURCES test_ball_normals.cpp
  LIBS delpsc_mesher delpsc_generators)
delpsc_add_gtest(test_slab_slivers_slow LABELS slow
  SOURCES test_slab_slivers_slow.cpp mesh_checks.cpp
  LIBS delpsc_mesher delpsc_verify delpsc_generators)
