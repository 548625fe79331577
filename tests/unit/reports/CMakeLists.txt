delpsc_add_gtest(reports_tests LABELS unit sanitize_ci SOURCES test_manifest.cpp test_report.cpp test_svg.cpp test_page_renders.cpp test_bench_table.cpp test_expected_failures.cpp
  test_history.cpp test_faults.cpp LIBS delpsc_reports)
add_dependencies(reports_tests delpsc)
