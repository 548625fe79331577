# RapidCheck properties of the mesher and checkers over generated PSCs (issue 5).
find_package(rapidcheck REQUIRED)
delpsc_add_gtest(fuzz_properties LABELS property
  SOURCES test_fuzz_properties.cpp test_fuzz_cli.cpp
  LIBS delpsc_fuzz rapidcheck)
add_dependencies(fuzz_properties delpsc)
