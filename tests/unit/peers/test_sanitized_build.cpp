// Wall-clock budgets scale under the sanitizers only (harness/sanitized_build.h):
// a Release build judges every property with its own budget.
#include <gtest/gtest.h>

#include "harness/sanitized_build.h"

namespace delpsc {
namespace {

TEST(SanitizedBuild, BudgetsScaleUnderTheSanitizersOnly) {
  if (kSanitizedBuild) {
    EXPECT_GE(kSanitizerSlowdown, 10.0);  // the measured slowdown of the mesher
  } else {
    EXPECT_EQ(kSanitizerSlowdown, 1.0);
  }
}

}  // namespace
}  // namespace delpsc
