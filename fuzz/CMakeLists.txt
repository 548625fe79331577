# Property-based fuzzing over the generators: runs the mesher and judges with
# the checkers. Sits above mesher/, verify/ and generators/ (like reports/).
add_library(delpsc_fuzz fuzz.cpp oracle_property.cpp counterexample.cpp)
target_include_directories(delpsc_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_fuzz PUBLIC delpsc_generators PRIVATE delpsc_mesher delpsc_verify delpsc_oracle delpsc_certify)
delpsc_warnings(delpsc_fuzz)
