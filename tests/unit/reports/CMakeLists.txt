# Every test here is also in the sanitizer stage of .ci/run (label sanitize_ci, tests/CMakeLists.txt):
# a directory label, since gtest_discover_tests keeps only the first of several.
set_property(DIRECTORY APPEND PROPERTY LABELS sanitize_ci)
delpsc_add_gtest(reports_tests LABELS unit SOURCES test_manifest.cpp test_report.cpp test_svg.cpp test_page_renders.cpp test_bench_table.cpp test_expected_failures.cpp test_shard_costs.cpp
  test_history.cpp test_faults.cpp LIBS delpsc_reports)
add_dependencies(reports_tests delpsc)
