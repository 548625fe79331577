#include "harness/peak_memory.h"

#include <sys/resource.h>

namespace delpsc {

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace delpsc
