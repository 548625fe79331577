cmake_minimum_required(VERSION 3.20)
project(delpsc VERSION 0.1.0 LANGUAGES C CXX)  # C: for FindMPI, which Debian's VTK needs

# Release by default: the mesher and checkers are numeric code that is slow unoptimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# AddressSanitizer + UBSan (scripts/test.sh --sanitize builds build-asan with it). Every
# UBSan report aborts (-fno-sanitize-recover), so a test with a report fails. With clang
# the same tree carries libFuzzer's coverage (fuzzer-no-link) and builds the reader
# harnesses of tests/fuzz_readers (DELPSC_FUZZ): CI builds one extra tree, not two.
option(DELPSC_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
set(DELPSC_FUZZ OFF)
if(DELPSC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link)
    set(DELPSC_FUZZ ON)
  endif()
endif()

# Warnings for our own targets only (CGAL and VTK headers are included as SYSTEM).
function(delpsc_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
endfunction()

find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# Debian's VTK links its mpi module against MPI::MPI_C: find it first.
find_package(MPI COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOImage
  RenderingCore RenderingOpenGL2 InteractionStyle)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

enable_testing()

# One library per folder; a folder joins the build once it has a CMakeLists.txt.
# Dependencies point one way: cli -> reports -> {mesher, verify, generators, peers} -> psc,
# harness (child processes, measurements) below them all.
foreach(module harness psc verify mesher generators peers reports fuzz certify cli tests)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# Third-party header code the sanitizer tree leaves uninstrumented, per source
# file that includes it (scripts/sanitizer/ignorelist.txt gives the reasons).
if(DELPSC_FUZZ)
  set_source_files_properties(verify/homology.cpp DIRECTORY verify PROPERTIES
    COMPILE_OPTIONS "-fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/scripts/sanitizer/ignorelist.txt")
endif()
