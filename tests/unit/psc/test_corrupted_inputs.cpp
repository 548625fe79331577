// Every reader, fed truncated and corrupted copies of a valid file, either
// reads it or throws InputError: never a crash, a hang or another exception.
// (Run this suite under -DDELPSC_SANITIZE=ON to catch memory errors too.)
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "psc/errors.h"
#include "psc/import_surface.h"
#include "psc/mesh_io.h"
#include "psc/psc_json.h"
#include "psc/validate.h"
#include "support/cube_fixture.h"

namespace delpsc {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Variants of `good`: cut at a spread of lengths, and with bytes replaced.
std::vector<std::string> corruptions(const std::string& good) {
  std::vector<std::string> out;
  for (int k = 1; k < 24; ++k) out.push_back(good.substr(0, good.size() * k / 24));
  std::mt19937 rng(12345);  // fixed: the same variants every run
  const char junk[] = {'\0', '-', '9', 'e', '#', ' ', '\n', '{', ']', '"', '\xff', 'n'};
  for (int k = 0; k < 40; ++k) {
    std::string bad = good;
    for (int flips = 0; flips < 1 + k % 4; ++flips) bad[rng() % bad.size()] = junk[rng() % sizeof(junk)];
    out.push_back(bad);
  }
  return out;
}

void expect_clean(const std::string& name, const std::string& good, const std::function<void(const std::string&)>& read) {
  const std::string path = ::testing::TempDir() + "/corrupt-" + name;
  int rejected = 0;
  for (const std::string& bad : corruptions(good)) {
    std::ofstream(path, std::ios::binary) << bad;
    try {
      read(path);
    } catch (const InputError&) {
      ++rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": a corrupted file raised " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_GT(rejected, 10) << name << ": corrupted copies should mostly be rejected";
}

TEST(CorruptedInputs, PscJson) {
  const std::string good = psc_to_json_text(testing::unit_cube_psc());
  expect_clean("cube.psc.json", good, [](const std::string& p) { require_valid(read_psc_json(p)); });
}

TEST(CorruptedInputs, Off) {
  const std::string good = slurp(std::string(DELPSC_CGAL_DATA) + "/cube.off");
  expect_clean("cube.off", good, [](const std::string& p) { require_valid(import_surface(p)); });
}

TEST(CorruptedInputs, MeshFiles) {
  StratifiedMesh m;
  const Psc cube = testing::unit_cube_psc();
  m.points = cube.vertices;
  m.weights.assign(8, 0.1);
  m.point_dimension.assign(8, 0);
  for (int k = 0; k < 8; ++k) m.corners.push_back({k, k});
  for (size_t p = 0; p < cube.patches.size(); ++p)
    for (const auto& t : cube.patches[p].triangles) m.triangles.push_back({t, static_cast<int>(p)});
  m.tets = {{{0, 1, 2, 4}, 0}, {{1, 2, 3, 7}, 0}};
  for (const char* name : {"cube.mesh", "cube.vtu"}) {
    const std::string path = ::testing::TempDir() + "/good-" + name;
    write_mesh(m, path);
    expect_clean(name, slurp(path), [](const std::string& p) { read_mesh(p); });
  }
}

}  // namespace
}  // namespace delpsc
