#include "psc/version.h"

#ifndef DELPSC_VERSION
#define DELPSC_VERSION "unknown"
#endif

namespace delpsc {

const char* delpsc_version() { return DELPSC_VERSION; }

}  // namespace delpsc
