# Running programs under limits and measuring them (no domain knowledge).
add_library(delpsc_harness child_process.cpp peak_memory.cpp)
target_include_directories(delpsc_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_harness PUBLIC Threads::Threads)
delpsc_warnings(delpsc_harness)
