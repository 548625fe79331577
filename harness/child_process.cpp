#include "harness/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "harness/sanitized_build.h"

extern char** environ;

namespace delpsc {
namespace {

constexpr bool kAsan = kSanitizedBuild;

// The environment of a child under a memory limit in an ASan build: ours,
// with ASAN_OPTIONS extended by the limit (built before fork: the child may
// only make async-signal-safe calls). Its sanitizer reports go to stderr
// even when scripts/test.sh sends reports to files: the limit's own report
// there is how result.out_of_memory is told (says_out_of_memory()).
std::vector<std::string> child_environment(long memory_mb) {
  std::vector<std::string> env;
  std::string asan, ubsan;
  for (char** e = environ; *e; ++e) {
    const std::string var = *e;
    if (var.rfind("ASAN_OPTIONS=", 0) == 0) asan = var.substr(13);
    else if (var.rfind("UBSAN_OPTIONS=", 0) == 0) ubsan = var.substr(14);
    else env.push_back(var);
  }
  // log_path is a common flag: UBSAN_OPTIONS, read after ASAN_OPTIONS, sets it too.
  const auto with = [](const std::string& options, const std::string& more) {
    return options + (options.empty() ? "" : ":") + more;
  };
  env.push_back("ASAN_OPTIONS=" + with(asan, "soft_rss_limit_mb=" + std::to_string(memory_mb) + ":log_path=stderr"));
  env.push_back("UBSAN_OPTIONS=" + with(ubsan, "log_path=stderr"));
  return env;
}

bool says_out_of_memory(const std::string& err) {
  for (const char* s : {"std::bad_alloc", "out of memory", "RSS limit", "rss limit", "Cannot allocate memory"})
    if (err.find(s) != std::string::npos) return true;
  return false;
}

std::string slurp_and_remove(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  std::remove(path.c_str());
  return s.str();
}

std::string temp_name(const char* tag) {
  char templ[] = "/tmp/delpsc-child-XXXXXX";
  const int fd = ::mkstemp(templ);
  if (fd >= 0) ::close(fd);
  return std::string(templ) + tag;
}

}  // namespace

bool memory_limit_binds_only_sanitized_children() { return kAsan; }

std::string ChildResult::describe() const {
  std::ostringstream s;
  switch (outcome) {
    case Outcome::Exited: s << "exited " << exit_code; break;
    case Outcome::Crashed: s << "crashed (signal " << signal << ")"; break;
    case Outcome::TimedOut: s << "timed out after " << seconds << " s"; break;
    case Outcome::NotStarted: s << "could not start"; break;
  }
  if (out_of_memory) s << ", out of memory";
  return s.str();
}

ChildResult run_child(const std::vector<std::string>& argv, const ChildLimits& limits, const std::string& workdir) {
  ChildResult result;
  if (argv.empty()) return result;
  const std::string out_path = temp_name(".out"), err_path = temp_name(".err");
  std::vector<std::string> env_strings;
  std::vector<char*> envp;
  const bool asan_limit = kAsan && limits.memory_mb > 0;
  if (asan_limit) {
    env_strings = child_environment(limits.memory_mb);
    for (std::string& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  result.pid = pid;
  if (pid == 0) {
    // Child: limits, redirections, its own process group (so a kill reaches
    // whatever it starts), then exec. Only async-signal-safe calls here.
    ::setpgid(0, 0);
    if (limits.memory_mb > 0 && !asan_limit) {
      rlimit rl;
      rl.rlim_cur = rl.rlim_max = static_cast<rlim_t>(limits.memory_mb) * 1024 * 1024;
      ::setrlimit(RLIMIT_AS, &rl);
    }
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    if (!workdir.empty() && ::chdir(workdir.c_str()) != 0) ::_exit(127);
    if (asan_limit) ::execvpe(args[0], args.data(), envp.data());
    else ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  bool killed_for_time = false;
  while (true) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (limits.seconds > 0 && elapsed > limits.seconds && !killed_for_time) {
      ::kill(-pid, SIGKILL);
      ::kill(pid, SIGKILL);
      killed_for_time = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(elapsed < 1 ? 2 : 20));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.peak_rss_kb = usage.ru_maxrss;
  result.out = slurp_and_remove(out_path);
  result.err = slurp_and_remove(err_path);
  std::remove(out_path.substr(0, out_path.size() - 4).c_str());
  std::remove(err_path.substr(0, err_path.size() - 4).c_str());
  if (killed_for_time) {
    result.outcome = ChildResult::Outcome::TimedOut;
    result.signal = SIGKILL;
  } else if (WIFEXITED(status)) {
    result.outcome = ChildResult::Outcome::Exited;
    result.exit_code = WEXITSTATUS(status);
    if (result.exit_code == 127 && result.err.empty()) result.outcome = ChildResult::Outcome::NotStarted;
  } else {
    result.outcome = ChildResult::Outcome::Crashed;
    result.signal = WTERMSIG(status);
  }
  result.out_of_memory = limits.memory_mb > 0 && result.outcome != ChildResult::Outcome::TimedOut &&
                         !(result.outcome == ChildResult::Outcome::Exited && result.exit_code == 0) &&
                         says_out_of_memory(result.err);
  return result;
}

}  // namespace delpsc
