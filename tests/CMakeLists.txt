# Test suites; each folder joins once it has a CMakeLists.txt. Labels: unit,
# property, corpus, slow (ctest -L / -LE select them).
include(GoogleTest)
set(DELPSC_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set(DELPSC_CGAL_DATA ${PROJECT_SOURCE_DIR}/data/cgal)

# delpsc_add_gtest(name LABELS l1 [l2...] SOURCES s1 ... LIBS lib ...)
function(delpsc_add_gtest name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DELPSC_FIXTURES="${DELPSC_FIXTURES}" DELPSC_CGAL_DATA="${DELPSC_CGAL_DATA}"
    DELPSC_BINARY="$<TARGET_FILE:delpsc>" DELPSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  delpsc_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# The sanitizer stage of .ci/run (`scripts/test.sh --sanitize-ci`, DEVELOPERS.md):
# the reader, psc, cli and report unit tests and the fuzz harnesses (which
# tests/fuzz_readers adds), built alone (target sanitize_ci) and run by their
# label sanitize_ci. The whole unit and property labels under the sanitizers
# are `scripts/test.sh --sanitize`.
add_custom_target(sanitize_ci)
add_dependencies(sanitize_ci delpsc psc_tests cli_tests reports_tests fuzz_replay)

foreach(suite unit/psc unit/cli unit/peers unit/reports unit/verify unit/mesher unit/generators unit/certify property slurm fuzz_readers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
# The corpus runs the mesher and the checkers: it joins once both exist.
if(TARGET delpsc_mesher AND TARGET delpsc_verify)
  add_subdirectory(corpus)
endif()
