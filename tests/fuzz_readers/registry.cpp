#include "harnesses.h"

namespace delpsc::fuzz_readers {

const std::vector<HarnessInfo>& harnesses() {
  static const std::vector<HarnessInfo> all = {
      {"psc_json", fuzz_psc_json},   {"off", fuzz_off},         {"obj", fuzz_obj},
      {"stl_ascii", fuzz_stl_ascii}, {"stl_binary", fuzz_stl_binary}, {"ply_ascii", fuzz_ply_ascii},
      {"ply_binary", fuzz_ply_binary}, {"medit", fuzz_medit},   {"vtu", fuzz_vtu},  {"msh", fuzz_msh},
      {"mesh_tiny", fuzz_mesh_tiny},  // mesh_tiny.cpp
  };
  return all;
}

const HarnessInfo* find_harness(const std::string& name) {
  for (const HarnessInfo& h : harnesses())
    if (name == h.name) return &h;
  return nullptr;
}

}  // namespace delpsc::fuzz_readers
