# RapidCheck properties of the mesher and checkers over generated PSCs (issue 5).
find_package(rapidcheck REQUIRED)
delpsc_add_gtest(fuzz_properties LABELS property
  SOURCES test_fuzz_properties.cpp test_fuzz_cli.cpp test_counterexample.cpp
  LIBS delpsc_fuzz delpsc_reports rapidcheck)
add_dependencies(fuzz_properties delpsc)

# Every kept counterexample is judged again: an open one is an expected
# failure (label xfail: exactly its recorded properties must fail, a new
# failure fails the test), a fixed one must hold every property.
file(GLOB kept CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/corpus/regression/*.case.json)
foreach(case_json ${kept})
  get_filename_component(name ${case_json} NAME)
  string(REGEX REPLACE "\\.case\\.json$" "" name ${name})
  file(READ ${case_json} case_text)
  string(JSON status ERROR_VARIABLE no_status GET "${case_text}" status)
  set(labels property regression)
  if(NOT status STREQUAL "fixed")
    list(APPEND labels xfail)
  endif()
  add_test(NAME regression.${name} COMMAND delpsc fuzz --replay ${case_json})
  set_tests_properties(regression.${name} PROPERTIES LABELS "${labels}" TIMEOUT 600)
endforeach()

# tbp's restricted Delaunay complex against the independent oracle (verify/oracle).
delpsc_add_gtest(oracle_properties LABELS property SOURCES test_oracle_property.cpp
  LIBS delpsc_oracle delpsc_fuzz delpsc_verify delpsc_mesher delpsc_generators rapidcheck)
