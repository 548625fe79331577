# Every test here is also in the sanitizer stage of .ci/run (label sanitize_ci, tests/CMakeLists.txt):
# a directory label, since gtest_discover_tests keeps only the first of several.
set_property(DIRECTORY APPEND PROPERTY LABELS sanitize_ci)
delpsc_add_gtest(cli_tests LABELS unit
  SOURCES test_malformed_inputs.cpp test_commands.cpp test_readme.cpp test_mesh_command.cpp test_claimed_counts.cpp test_numeric_options.cpp
  LIBS delpsc_psc delpsc_harness)
add_dependencies(cli_tests delpsc)
