delpsc_add_gtest(psc_tests LABELS unit sanitize_ci
  SOURCES test_psc_json.cpp test_validate.cpp test_incidence.cpp test_import.cpp test_mesh_io.cpp
          test_corrupted_inputs.cpp test_msh.cpp
  LIBS delpsc_psc)
