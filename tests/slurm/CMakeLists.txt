# A single-node Slurm brought up from Debian's packages (scripts/slurm-local.sh,
# every file under this build folder) runs the smoke report as a job array.
delpsc_add_gtest(slurm_tests LABELS slurm SOURCES test_slurm_report.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(slurm_tests PRIVATE DELPSC_SLURM_DIR="${CMAKE_CURRENT_BINARY_DIR}/cluster")
add_dependencies(slurm_tests delpsc)
