// The slow sweep (label slow): wedges of shrinking angle over a range of lambda.
#include <gtest/gtest.h>

#include <fstream>

#include "fixtures.h"
#include "mesher_test_helpers.h"
#include "mesher/delpsc_mesher.h"
#include "psc/import_surface.h"
#include "psc/validate.h"

using namespace delpsc;
using namespace delpsc::testing;

namespace {


}  // namespace

// Termination and T1/T2 as the wedge angle shrinks and lambda varies.
TEST(MesherInputsSlow, WedgeSweep) {
  for (double deg : {30.0, 10.0, 5.0})
    for (double lr : {0.1, 0.05}) {
      const Psc psc = wedge(deg);
      const MeshResult r = run(psc, lr, true);
      SCOPED_TRACE(psc.name + " lambda_rel " + std::to_string(lr));
      expect_t1_t2(psc, r);
    }
}
