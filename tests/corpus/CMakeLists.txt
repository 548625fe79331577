# Every corpus case as a ctest test: `delpsc report --cases NAME`, which
# passes only when every parameter set of the case meets its expectations.
# Smoke-tagged cases join the default run; the rest with -DDELPSC_NIGHTLY=ON.
option(DELPSC_NIGHTLY "Register every corpus case as a test, not only the smoke cases" OFF)
set(manifest ${PROJECT_SOURCE_DIR}/corpus/manifest.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${manifest})
file(READ ${manifest} text)
string(JSON n LENGTH "${text}" cases)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${text}" cases ${i} name)
  string(JSON tags GET "${text}" cases ${i} tags)
  string(FIND "${tags}" "\"smoke\"" smoke)
  if(smoke EQUAL -1 AND NOT DELPSC_NIGHTLY)
    continue()
  endif()
  set(labels corpus)
  if(NOT smoke EQUAL -1)
    list(APPEND labels smoke)
  else()
    list(APPEND labels nightly slow)
  endif()
  add_test(NAME corpus.${name}
    COMMAND delpsc report --manifest ${manifest} --cases ${name} --no-pictures --jobs 1
            --cad-dir ${PROJECT_SOURCE_DIR}/data/cgal -o ${CMAKE_BINARY_DIR}/corpus-runs/${name})
  # Exit 4 (a run undecided, none failing) shows as skipped, never as passed.
  set_tests_properties(corpus.${name} PROPERTIES LABELS "${labels}" TIMEOUT 900 SKIP_RETURN_CODE 4)
endforeach()

# tbp against the independent oracle on each case's DelPSC mesh of at most
# 5000 vertices (in process), its coarsest parameter set: one ctest test per
# case, oracle.NAME (labels oracle, corpus; gtest discovery would keep only
# one label). test_oracle_corpus --gtest_filter=*_fine* and the like run the
# finer parameter sets by hand.
add_executable(test_oracle_corpus test_oracle_corpus.cpp)
target_link_libraries(test_oracle_corpus PRIVATE delpsc_oracle delpsc_verify delpsc_mesher delpsc_generators
                      delpsc_reports GTest::gtest GTest::gtest_main)
target_compile_definitions(test_oracle_corpus PRIVATE DELPSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           DELPSC_CGAL_DATA="${DELPSC_CGAL_DATA}")
delpsc_warnings(test_oracle_corpus)
foreach(i RANGE ${last})
  string(JSON name GET "${text}" cases ${i} name)
  string(JSON param GET "${text}" cases ${i} params 0 name)
  string(JSON command ERROR_VARIABLE no_command GET "${text}" cases ${i} mesh_command)
  if(NOT no_command)
    continue()  # another mesher's harness test
  endif()
  string(REGEX REPLACE "[^A-Za-z0-9]" "_" id "${name}_${param}")
  add_test(NAME oracle.${name} COMMAND test_oracle_corpus --gtest_filter=Corpus/OracleCorpus.TbpAgreesWithTheOracle/${id})
  set_tests_properties(oracle.${name} PROPERTIES LABELS "oracle;corpus" TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()
