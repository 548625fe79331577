delpsc_add_gtest(test_mesher LABELS unit
  SOURCES test_mesher.cpp test_disk_condition.cpp mesh_checks.cpp
  LIBS delpsc_mesher)
