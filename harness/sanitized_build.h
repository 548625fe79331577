// Whether this build runs under AddressSanitizer (-DDELPSC_SANITIZE=ON,
// scripts/build-sanitize.sh), and how much longer its code takes than the
// Release build's.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define DELPSC_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DELPSC_ASAN 1
#endif
#endif

namespace delpsc {

#ifdef DELPSC_ASAN
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

// Wall-clock budgets of tests are multiplied by this, so that a budget leaves
// the same headroom as in Release: the mesher under ASan+UBSan at -O1 took 10
// to 11 times its Release CPU time (thin-slab seed 208: 0.53 s and 6.05 s at
// lambda_rel 0.25; 0.56 s and 5.43 s at 0.04). It is 1 in every other build:
// no Release property is weakened.
inline constexpr double kSanitizerSlowdown = kSanitizedBuild ? 12.0 : 1.0;

}  // namespace delpsc
