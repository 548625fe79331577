// The nightly report as a Slurm job array: one task per shard
// (`delpsc report --shard i/N`), then a merge job that waits for all of them
// (`delpsc report merge`). Every path must be on a folder the nodes share.
#pragma once

#include <string>
#include <vector>

namespace delpsc {

struct SlurmReport {
  int tasks = 0;                      // N shards
  std::vector<std::string> shard_args;  // what each `delpsc report` shard gets besides --shard and -o
  std::string out_dir;                // the merged report; shards go to out_dir/shards/i
  std::string delpsc_binary;          // the same delpsc on every node (absolute path)
  int cpus_per_task = 1;              // the shard's --jobs
  std::string partition, account;     // "" = the cluster's default
  std::vector<std::string> sbatch_args;  // anything else for both sbatch calls
  bool wait = false;                  // block until the merge job ends (polls scontrol)
};

struct SlurmSubmitted {
  std::string array_job, merge_job;  // job ids
  int merge_exit = -1;               // the merge's exit code when waited for
};

// Writes out_dir/slurm/{shard,merge}.sh and submits them with sbatch (array
// first, then the merge with --dependency=afterany on it, since a shard with
// a failing case exits 1 and the merge must still run). Throws InputError
// when sbatch is missing or refuses a job.
SlurmSubmitted submit_slurm_report(const SlurmReport& job);

}  // namespace delpsc
