delpsc_add_gtest(cli_tests LABELS unit
  SOURCES test_malformed_inputs.cpp test_commands.cpp
  LIBS delpsc_psc)
add_dependencies(cli_tests delpsc)
