// Resource figures of the running process, for run reports and benchmarks.
#pragma once

namespace delpsc {

// Peak resident set size of this process so far, in kilobytes (getrusage).
long peak_rss_kb();

}  // namespace delpsc
