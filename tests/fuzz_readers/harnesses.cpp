#include "harnesses.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "psc/errors.h"
#include "psc/import_surface.h"
#include "psc/mesh_io.h"
#include "psc/psc_json.h"
#include "psc/validate.h"

namespace delpsc::fuzz_readers {
namespace {

// Most readers take a path (CGAL's and VTK's pick the format by extension):
// the bytes go to one file per process in memory-backed /dev/shm.
std::string temp_file(const std::string& ext, const std::string& prefix, const std::uint8_t* data, std::size_t size) {
  static const std::string dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/delpsc-fuzz-" + std::to_string(::getpid()) + ext;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(path.c_str());
    std::abort();
  }
  if (!prefix.empty()) std::fwrite(prefix.data(), 1, prefix.size(), f);
  if (size > 0) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

void surface(const char* ext, const std::string& prefix, const std::uint8_t* data, std::size_t size) {
  const std::string path = temp_file(ext, prefix, data, size);
  expect_input_error_only([&] {
    ImportReport report;
    const Psc psc = import_surface(path, {}, &report);
    (void)validate(psc);
  });
  std::remove(path.c_str());
}

}  // namespace

void fuzz_psc_json(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  expect_input_error_only([&] {
    const Psc psc = parse_psc_json(text, "fuzz.psc.json");
    (void)validate(psc);
    // The writer's promise: same Psc, same bytes, and the text reads back.
    const std::string once = psc_to_json_text(psc);
    const std::string twice = psc_to_json_text(parse_psc_json(once, "fuzz-again.psc.json"));
    if (once != twice) {
      std::cerr << "fuzz: psc_to_json_text does not round-trip\n" << once << "\n---\n" << twice << "\n";
      std::abort();
    }
  });
}

void fuzz_off(const std::uint8_t* d, std::size_t n) { surface(".off", "", d, n); }
void fuzz_obj(const std::uint8_t* d, std::size_t n) { surface(".obj", "", d, n); }
// ASCII STL starts with "solid"; a binary one has an 80-byte header that does
// not (CGAL tells them apart so): each harness fixes its start and fuzzes the rest.
void fuzz_stl_ascii(const std::uint8_t* d, std::size_t n) { surface(".stl", "solid ", d, n); }
void fuzz_stl_binary(const std::uint8_t* d, std::size_t n) { surface(".stl", std::string(80, '\0'), d, n); }
void fuzz_ply_ascii(const std::uint8_t* d, std::size_t n) { surface(".ply", "ply\nformat ascii 1.0\n", d, n); }
void fuzz_ply_binary(const std::uint8_t* d, std::size_t n) {
  surface(".ply", "ply\nformat binary_little_endian 1.0\n", d, n);
}

void mesh_file(const char* ext, const std::uint8_t* data, std::size_t size) {
  const std::string path = temp_file(ext, "", data, size);
  expect_input_error_only([&] { (void)mesh_summary(read_mesh(path)); });
  std::remove(path.c_str());
}
void fuzz_medit(const std::uint8_t* d, std::size_t n) { mesh_file(".mesh", d, n); }
void fuzz_vtu(const std::uint8_t* d, std::size_t n) { mesh_file(".vtu", d, n); }
void fuzz_msh(const std::uint8_t* d, std::size_t n) { mesh_file(".msh", d, n); }

}  // namespace delpsc::fuzz_readers
