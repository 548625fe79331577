// Running a program as a child process under a time and memory limit, and
// measuring it. A crash, a hang or an out-of-memory child is an outcome to
// report, never the end of the caller.
#pragma once

#include <string>
#include <vector>

namespace delpsc {

struct ChildLimits {
  double seconds = 0;    // wall-clock limit; 0 = none. The child is killed past it.
  // Address-space limit (RLIMIT_AS); 0 = none. In an AddressSanitizer build
  // (which reserves terabytes of shadow address space, so RLIMIT_AS would stop
  // every sanitized child at its start) it is ASan's soft_rss_limit_mb instead,
  // passed in ASAN_OPTIONS: only a sanitized child obeys it.
  long memory_mb = 0;
};

struct ChildResult {
  enum class Outcome { Exited, Crashed, TimedOut, NotStarted };
  Outcome outcome = Outcome::NotStarted;
  int exit_code = -1;     // when Exited
  int signal = 0;         // when Crashed (or killed after the time limit)
  long pid = 0;           // its process id: names what it leaves behind (NAME.tmp.PID)
  double seconds = 0;     // wall clock
  long peak_rss_kb = 0;   // the child's maximum resident set size
  std::string out;        // its standard output
  std::string err;        // its standard error
  // Under a memory limit, the child failed for want of memory (std::bad_alloc,
  // "out of memory", or ASan's RSS limit in its standard error).
  bool out_of_memory = false;
  // "exited 0", "crashed (signal 11)", "timed out after 30 s",
  // "exited 3, out of memory (limit 200 MB)", ...
  std::string describe() const;
};

// True in an AddressSanitizer build, where ChildLimits::memory_mb binds only
// sanitized children (tests of the limit on other programs skip then).
bool memory_limit_binds_only_sanitized_children();

// Runs argv[0] (searched on PATH) with argv, in `workdir` when not empty,
// with standard input closed. Never throws for what the child does; throws
// std::runtime_error only if fork itself fails.
ChildResult run_child(const std::vector<std::string>& argv, const ChildLimits& limits = {},
                      const std::string& workdir = "");

}  // namespace delpsc
