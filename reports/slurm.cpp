#include "reports/slurm.h"

#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "harness/child_process.h"
#include "psc/atomic_file.h"
#include "psc/errors.h"
#include "reports/run_files.h"

namespace delpsc {
namespace {

// Single quotes for the shell; a quote inside becomes '\''.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string absolute(const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  char buf[PATH_MAX];
  return ::getcwd(buf, sizeof(buf)) ? std::string(buf) + "/" + path : path;
}

std::string script(const std::string& body) { return "#!/bin/bash\nset -u\n" + body + "\n"; }

std::vector<std::string> sbatch_common(const SlurmReport& job, const std::string& name) {
  std::vector<std::string> argv = {"sbatch", "--parsable", "--job-name=" + name, "--chdir=" + absolute(".")};
  if (!job.partition.empty()) argv.push_back("--partition=" + job.partition);
  if (!job.account.empty()) argv.push_back("--account=" + job.account);
  argv.insert(argv.end(), job.sbatch_args.begin(), job.sbatch_args.end());
  return argv;
}

// sbatch --parsable prints "ID" or "ID;CLUSTER".
std::string submit(const std::vector<std::string>& argv, const std::string& what) {
  const ChildResult r = run_child(argv);
  if (r.outcome == ChildResult::Outcome::NotStarted)
    throw InputError("slurm", "sbatch", "cannot run sbatch (is Slurm's client installed and on PATH?)");
  const std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  if (id.empty() || r.exit_code != 0)
    throw InputError("slurm", "sbatch", "sbatch refused the " + what + " job (" + r.describe() + "): " + r.err);
  return id;
}

std::string field(const std::string& line, const std::string& key) {
  const auto at = line.find(" " + key + "=");
  if (at == std::string::npos) return "";
  const auto from = at + key.size() + 2;
  return line.substr(from, line.find(' ', from) - from);
}

// Polls the job (sbatch --wait polls at growing intervals up to half a minute,
// longer than a smoke report takes); returns its exit code, -1 when it ended
// without one (cancelled, or forgotten by slurmctld).
int wait_for(const std::string& id) {
  for (double pause = 0.5;; pause = std::min(pause * 1.5, 15.0)) {
    const ChildResult r = run_child({"scontrol", "show", "job", "--oneliner", id});
    if (r.outcome != ChildResult::Outcome::Exited || r.exit_code != 0) return -1;
    const std::string state = field(" " + r.out, "JobState");
    if (state != "PENDING" && state != "RUNNING" && state != "CONFIGURING" && state != "COMPLETING" &&
        state != "SUSPENDED" && state != "REQUEUED") {
      const std::string code = field(" " + r.out, "ExitCode");
      return state == "COMPLETED" || state == "FAILED" ? std::atoi(code.c_str()) : -1;
    }
    ::usleep(static_cast<useconds_t>(pause * 1e6));
  }
}

}  // namespace

SlurmSubmitted submit_slurm_report(const SlurmReport& job) {
  if (job.tasks < 1) throw InputError("slurm", "--slurm", "--slurm needs at least 1 task");
  const std::string out = absolute(job.out_dir), dir = out + "/slurm";
  make_dirs(dir);
  const std::string n = std::to_string(job.tasks);
  std::ostringstream shard;
  shard << "exec " << quoted(job.delpsc_binary) << " report --shard \"$SLURM_ARRAY_TASK_ID/" << n << "\" --jobs "
        << job.cpus_per_task << " -o " << quoted(out + "/shards/") << "\"$SLURM_ARRAY_TASK_ID\"";
  for (const std::string& a : job.shard_args) shard << " " << quoted(a);
  std::ostringstream merge;
  merge << "exec " << quoted(job.delpsc_binary) << " report merge";
  for (int i = 1; i <= job.tasks; ++i) merge << " " << quoted(out + "/shards/" + std::to_string(i));
  merge << " -o " << quoted(out);
  // A shard that dies before writing must not leave an older night's slice to merge.
  for (int i = 1; i <= job.tasks; ++i) std::remove((out + "/shards/" + std::to_string(i) + "/results.json").c_str());
  write_text_atomically(dir + "/shard.sh", script(shard.str()));
  write_text_atomically(dir + "/merge.sh", script(merge.str()));

  SlurmSubmitted s;
  std::vector<std::string> array = sbatch_common(job, "delpsc-report");
  array.insert(array.end(), {"--array=1-" + n, "--cpus-per-task=" + std::to_string(job.cpus_per_task),
                             "--output=" + dir + "/shard-%a.out", dir + "/shard.sh"});
  s.array_job = submit(array, "shard array");
  std::vector<std::string> merge_argv = sbatch_common(job, "delpsc-report-merge");
  merge_argv.insert(merge_argv.end(), {"--dependency=afterany:" + s.array_job, "--output=" + dir + "/merge.out"});
  merge_argv.push_back(dir + "/merge.sh");
  s.merge_job = submit(merge_argv, "merge");
  if (job.wait) s.merge_exit = wait_for(s.merge_job);
  return s;
}

}  // namespace delpsc
