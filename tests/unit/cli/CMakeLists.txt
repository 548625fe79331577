delpsc_add_gtest(cli_tests LABELS unit sanitize_ci
  SOURCES test_malformed_inputs.cpp test_commands.cpp test_readme.cpp test_mesh_command.cpp test_claimed_counts.cpp test_numeric_options.cpp
  LIBS delpsc_psc delpsc_harness)
add_dependencies(cli_tests delpsc)
