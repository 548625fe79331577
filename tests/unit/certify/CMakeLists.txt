delpsc_add_gtest(certify_tests LABELS unit SOURCES test_certify.cpp LIBS delpsc_certify)
add_dependencies(certify_tests delpsc)
