// How delpsc names what it writes into a .msh file (msh_write.cpp) and
// recognises on reading (msh_read.cpp): the physical group of element id N
// of dimension d has tag N + 1 and a name such as "patch:N"; weights and
// point dimensions travel as two $NodeData views.
#pragma once

#include <string>

namespace delpsc {

inline constexpr const char* kMshRadiusView = "delpsc protecting-ball radius";
inline constexpr const char* kMshDimensionView = "delpsc point dimension";

// "corner:N", "curve:N", "patch:N", "volume:N" for dimensions 0 to 3.
inline std::string msh_group_name(int dim, int id) {
  static const char* const kinds[] = {"corner", "curve", "patch", "volume"};
  if (dim < 0 || dim > 3) return "";
  return std::string(kinds[dim]) + ":" + std::to_string(id);
}

}  // namespace delpsc
