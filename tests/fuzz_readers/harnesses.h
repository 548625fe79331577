// The libFuzzer harnesses of issue 15: one per reader, and one that meshes and
// verifies a tiny generated PSC. Each takes the fuzzer's bytes and returns;
// a reader refusing them with InputError is a pass, anything else that
// escapes (another exception, a crash, a leak, undefined behaviour under
// ASan/UBSan) is a finding. Built twice: fuzz_NAME (libFuzzer, sanitizer tree
// only) and fuzz_replay (every tree), which replays kept inputs as ctest tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "psc/errors.h"

namespace delpsc::fuzz_readers {

using Harness = void (*)(const std::uint8_t* data, std::size_t size);

struct HarnessInfo {
  const char* name;
  Harness run;
};

// Every harness, by name (psc_json, off, obj, stl_ascii, stl_binary, ply_ascii,
// ply_binary, medit, vtu, msh, mesh_tiny).
const std::vector<HarnessInfo>& harnesses();
const HarnessInfo* find_harness(const std::string& name);

void fuzz_psc_json(const std::uint8_t* data, std::size_t size);
void fuzz_off(const std::uint8_t* data, std::size_t size);
void fuzz_obj(const std::uint8_t* data, std::size_t size);
void fuzz_stl_ascii(const std::uint8_t* data, std::size_t size);
void fuzz_stl_binary(const std::uint8_t* data, std::size_t size);
void fuzz_ply_ascii(const std::uint8_t* data, std::size_t size);
void fuzz_ply_binary(const std::uint8_t* data, std::size_t size);
void fuzz_medit(const std::uint8_t* data, std::size_t size);
void fuzz_vtu(const std::uint8_t* data, std::size_t size);
void fuzz_msh(const std::uint8_t* data, std::size_t size);  // Gmsh 2.2 and 4.1, ASCII and binary
void fuzz_mesh_tiny(const std::uint8_t* data, std::size_t size);  // mesh_tiny.cpp

// InputError is how a reader says no; it must also say something. Any other
// exception escapes to libFuzzer (a finding).
template <class F>
void expect_input_error_only(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    if (std::string(e.what()).empty()) {
      std::cerr << "fuzz: an InputError without a message (rule " << e.rule() << ")\n";
      std::abort();
    }
  }
}

}  // namespace delpsc::fuzz_readers
