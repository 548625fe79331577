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
  set_tests_properties(corpus.${name} PROPERTIES LABELS "${labels}" TIMEOUT 900)
endforeach()

# tbp against the independent oracle on each case's DelPSC mesh of at most
# 5000 vertices (in process): the coarsest parameter set of every case, and
# in the nightly build the finer ones too.
delpsc_add_gtest(test_oracle_corpus LABELS oracle corpus SOURCES test_oracle_corpus.cpp
  LIBS delpsc_oracle delpsc_verify delpsc_mesher delpsc_generators delpsc_reports)
if(DELPSC_NIGHTLY)
  delpsc_add_gtest(test_oracle_corpus_finer LABELS oracle corpus nightly slow SOURCES test_oracle_corpus.cpp
    LIBS delpsc_oracle delpsc_verify delpsc_mesher delpsc_generators delpsc_reports)
  target_compile_definitions(test_oracle_corpus_finer PRIVATE DELPSC_ORACLE_FINER)
endif()
