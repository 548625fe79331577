// Incidences derived from a PSC: which elements bound which. Computed from
// shared vertex indices, so it needs a PSC that passed validation.
#pragma once

#include <vector>

#include "psc/psc.h"

namespace delpsc {

struct Incidences {
  // Corners at the ends of each curve: {first, last}; {-1, -1} when closed.
  std::vector<std::array<int, 2>> curve_corners;
  // Curves lying on each patch's boundary (sorted): bd patch.
  std::vector<std::vector<int>> patch_curves;
  // Curves that lie on a patch's triangle edges, boundary or not (sorted).
  std::vector<std::vector<int>> patch_touching_curves;
  // Corners that are vertices of each patch (sorted).
  std::vector<std::vector<int>> patch_corners;
  // Patches that name each volume on a side (sorted): bd volume.
  std::vector<std::vector<int>> volume_patches;
  // Elements meeting each corner (sorted).
  std::vector<std::vector<int>> corner_curves;
  std::vector<std::vector<int>> corner_patches;
  std::vector<std::vector<int>> corner_volumes;
  // Patches having each curve among their triangle edges (sorted).
  std::vector<std::vector<int>> curve_patches;
};

// Precondition: psc indices are in range (validate() reported no error).
Incidences derive_incidences(const Psc& psc);

}  // namespace delpsc
