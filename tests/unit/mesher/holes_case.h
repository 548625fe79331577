// box-with-holes seed 204683 (a fuzz case, lambda_rel 0.2): five holes of 16
// sides through the box, the smallest of radius 0.033, so rim balls sized by
// distance alone reach across their holes (properties 3(a) and 3(b)).
#pragma once

#include "generators/generators.h"

namespace delpsc::testing {

inline Psc holes_case() {
  return generate_psc("box-with-holes", 204683,
                      {{"depth", 2.172544091434955},
                       {"height", 1.3197961734587245},
                       {"holes", 5},
                       {"max_radius", 0.065737765614000049},
                       {"segments", 16},
                       {"width", 2.2275540485302727}});
}

}  // namespace delpsc::testing
