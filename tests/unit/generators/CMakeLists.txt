delpsc_add_gtest(generators_test LABELS unit
  SOURCES test_generators.cpp test_generate_cli.cpp
  LIBS delpsc_generators)
add_dependencies(generators_test delpsc)
