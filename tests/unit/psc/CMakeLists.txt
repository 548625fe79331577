# Every test here is also in the sanitizer stage of .ci/run (label sanitize_ci, tests/CMakeLists.txt):
# a directory label, since gtest_discover_tests keeps only the first of several.
set_property(DIRECTORY APPEND PROPERTY LABELS sanitize_ci)
delpsc_add_gtest(psc_tests LABELS unit
  SOURCES test_psc_json.cpp test_validate.cpp test_incidence.cpp test_import.cpp test_mesh_io.cpp
          test_corrupted_inputs.cpp test_msh.cpp
  LIBS delpsc_psc)
