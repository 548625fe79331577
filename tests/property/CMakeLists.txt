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
  string(JSON property ERROR_VARIABLE no_property GET "${case_text}" property)
  string(JSON failures ERROR_VARIABLE no_failures GET "${case_text}" failures)
  set(labels property regression)
  # Expected failures: every recorded one of an open case; of a fixed case,
  # the recorded ones beside the fixed property.
  string(REGEX MATCHALL "\"property\": *\"[^\"]*\"" recorded "${failures}")
  set(others FALSE)
  foreach(r ${recorded})
    if(NOT r MATCHES "\"${property}\"$")
      set(others TRUE)
    endif()
  endforeach()
  if(NOT status STREQUAL "fixed" OR others)
    list(APPEND labels xfail)
  endif()
  # Exit 4 (undecided: a check could not decide) shows as skipped, never as passed.
  add_test(NAME regression.${name} COMMAND delpsc fuzz --replay ${case_json})
  set_tests_properties(regression.${name} PROPERTIES LABELS "${labels}" TIMEOUT 600 SKIP_RETURN_CODE 4)

  # A case closed as certify (not homeomorphic at its finest lambda, which
  # the theory allows): `delpsc mesh --certify` from the case's first lambda
  # must find one that is certified (certify.NAME).
  if(status STREQUAL "fixed" AND property STREQUAL "certify")
    string(JSON lambda_rel GET "${case_text}" options lambda_rel)
    string(REGEX REPLACE "\\.case\\.json$" ".psc.json" psc_json ${case_json})
    add_test(NAME certify.${name}
      COMMAND delpsc mesh ${psc_json} -o ${CMAKE_CURRENT_BINARY_DIR}/certify.${name}.vtu --lambda-rel ${lambda_rel}
              --certify --max-refinements 5 --quiet)
    set_tests_properties(certify.${name} PROPERTIES LABELS "property;regression;certify" TIMEOUT 600)
  endif()
endforeach()

# tbp's restricted Delaunay complex against the independent oracle (verify/oracle).
delpsc_add_gtest(oracle_properties LABELS property SOURCES test_oracle_property.cpp
  LIBS delpsc_oracle delpsc_fuzz delpsc_verify delpsc_mesher delpsc_generators rapidcheck)
# The fuzz property oracle-agrees, provoked by mismatched complexes.
delpsc_add_gtest(fuzz_oracle LABELS property oracle SOURCES test_fuzz_oracle.cpp
  LIBS delpsc_fuzz delpsc_oracle delpsc_verify delpsc_mesher delpsc_generators)
