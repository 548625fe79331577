#include <csignal>
#include <string>

#include <gtest/gtest.h>

#include "harness/child_process.h"

namespace delpsc {
namespace {

TEST(ChildProcess, CapturesExitCodeAndOutput) {
  const ChildResult r = run_child({"sh", "-c", "echo hello; echo oops >&2; exit 3"});
  EXPECT_EQ(r.outcome, ChildResult::Outcome::Exited);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "hello\n");
  EXPECT_EQ(r.err, "oops\n");
}

// The pid names the child's leftovers (NAME.tmp.PID, psc/atomic_file.h).
TEST(ChildProcess, ReportsItsProcessId) {
  const ChildResult r = run_child({"sh", "-c", "echo $$"});
  EXPECT_EQ(r.out, std::to_string(r.pid) + "\n");
}

TEST(ChildProcess, AHangIsKilledAtTheLimit) {
  ChildLimits limits;
  limits.seconds = 0.3;
  const ChildResult r = run_child({"sleep", "30"}, limits);
  EXPECT_EQ(r.outcome, ChildResult::Outcome::TimedOut);
  EXPECT_LT(r.seconds, 10);  // killed, not waited for
}

TEST(ChildProcess, ACrashIsReportedWithItsSignal) {
  const ChildResult r = run_child({"sh", "-c", "kill -SEGV $$"});
  EXPECT_EQ(r.outcome, ChildResult::Outcome::Crashed);
  EXPECT_EQ(r.signal, SIGSEGV);
  EXPECT_NE(r.describe().find("signal 11"), std::string::npos);
}

TEST(ChildProcess, MemoryLimitStopsAGreedyChild) {
  // awk is not sanitized: under ASan's limit it would grow without bound.
  if (memory_limit_binds_only_sanitized_children()) GTEST_SKIP() << "ASan build: the limit binds sanitized children only";
  ChildLimits limits;
  limits.memory_mb = 64;
  // Python is not guaranteed; awk is. Building a huge string exceeds 64 MiB.
  const ChildResult r = run_child({"awk", "BEGIN{s=\"x\"; while (1) s = s s}"}, limits);
  EXPECT_TRUE(r.outcome == ChildResult::Outcome::Crashed ||
              (r.outcome == ChildResult::Outcome::Exited && r.exit_code != 0))
      << r.describe();
}

TEST(ChildProcess, MissingProgramIsNotStarted) {
  const ChildResult r = run_child({"/nonexistent/program"});
  EXPECT_EQ(r.outcome, ChildResult::Outcome::NotStarted);
}

}  // namespace
}  // namespace delpsc
