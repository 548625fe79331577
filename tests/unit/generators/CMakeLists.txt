delpsc_add_gtest(generators_test LABELS unit
  SOURCES test_generators.cpp
  LIBS delpsc_generators)
