// Faults at scale (issue 15, item 4): a report's child killed by a signal while
// it writes, stopped by its memory limit, or writing to a full disk leaves no
// partial output file; results.json records the outcome; the run goes on (the
// healthy case beside it completes). And a fuzz child killed by a signal is an
// outcome of the report, not its end. Every fault is a real `delpsc mesh` (or
// `delpsc fuzz`) meeting a real limit: a file-size limit (SIGXFSZ mid-write),
// an address-space limit, a 4 KB tmpfs (root), or EFBIG where no tmpfs can be
// mounted.
#include <dirent.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "reports/report.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace delpsc {
namespace {

using nlohmann::json;

using testing::fresh_dir;

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.push_back(e->d_name);
    ::closedir(d);
  }
  return names;
}

const json* find_case(const json& results, const std::string& id) {
  for (const json& c : results["cases"])
    if (c["id"] == id) return &c;
  return nullptr;
}

const std::string kBox = std::string(DELPSC_FIXTURES) + "/generated/box.psc.json";

// A manifest of the faulty case and a healthy neighbour (the real mesher on
// the box); `fault` is the faulty case's JSON without its source.
std::string write_manifest(const std::string& dir, const json& fault) {
  json faulty = fault;
  faulty["source"] = {{"file", kBox}};
  json healthy = {{"name", "healthy"},
                  {"source", {{"file", kBox}}},
                  {"params", {{{"name", "coarse"}, {"lambda_rel", 0.3}, {"must_pass", {"vertices"}}}}}};
  const json manifest = {{"format", "delpsc-corpus"},
                         {"version", 1},
                         {"defaults", {{"time_limit_s", 120}, {"memory_mb", 0}, {"rho", 2.0}}},
                         {"cases", {faulty, healthy}}};
  const std::string path = dir + "/manifest.json";
  std::ofstream(path) << manifest.dump(1);
  return path;
}

ReportOptions options(const std::string& manifest, const std::string& out) {
  ReportOptions o;
  o.manifest = manifest;
  o.out_dir = out;
  o.render = false;
  o.jobs = 1;
  o.delpsc_binary = DELPSC_BINARY;
  return o;
}

// What every fault must leave: results.json on disk naming the outcome, the
// healthy case meshed, and no partial output in the faulty case's folder.
void expect_survived(const std::string& out, const std::string& faulty_id, bool faulty_meshes = false) {
  const json results = json::parse(testing::slurp(out + "/results.json"));
  const json* healthy = find_case(results, "healthy-coarse");
  ASSERT_TRUE(healthy);
  EXPECT_EQ((*healthy)["mesh"]["outcome"], "ok") << healthy->dump(1);
  EXPECT_EQ((*healthy)["verdict"], "pass") << healthy->dump(1);
  EXPECT_TRUE(find_case(results, faulty_id));
  for (const std::string& name : files_in(out + "/cases/" + faulty_id)) {
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "partial output left: " << name;
    if (faulty_meshes) continue;
    EXPECT_NE(name, "mesh.vtu") << "a mesh from a failed run";
    EXPECT_NE(name, "mesh.json");
  }
  EXPECT_TRUE(std::ifstream(out + "/index.html").good());
}

// The mesher is killed by SIGXFSZ in the middle of writing mesh.vtu (a 4 KB
// file-size limit; the box's mesh is larger): the runner removes the
// temporary it left and records a crash with its signal.
TEST(Faults, ChildKilledBySignalWhileWritingLeavesNoPartialOutput) {
  const std::string root = fresh_dir("fault-signal");
  const json fault = {
      {"name", "killed"},
      {"mesh_command",
       {"sh", "-c", "ulimit -f 8; exec \"$0\" mesh \"$1\" -o \"$2\" --lambda-rel 0.3 --report \"$3\" --quiet", "{delpsc}",
        "{input}", "{output}", "{report}"}},
      {"params", {{{"name", "coarse"}}}}};
  const std::string out = root + "/night";
  const json results = run_report(options(write_manifest(root, fault), out));
  const json* killed = find_case(results, "killed-coarse");
  ASSERT_TRUE(killed);
  EXPECT_EQ((*killed)["verdict"], "crash") << killed->dump(1);
  EXPECT_EQ((*killed)["mesh"]["outcome"], "crash");
  EXPECT_NE((*killed)["why"].get<std::string>().find("signal " + std::to_string(SIGXFSZ)), std::string::npos)
      << killed->dump(1);
  // It died mid-write: its temporary was there, and is gone.
  ASSERT_TRUE((*killed)["mesh"].contains("partial_outputs_removed")) << killed->dump(1);
  EXPECT_NE((*killed)["mesh"]["partial_outputs_removed"][0].get<std::string>().find("mesh.vtu.tmp."), std::string::npos);
  expect_survived(out, "killed-coarse");
}

// The mesher runs out of memory under the case's limit (RLIMIT_AS; ASan's
// soft RSS limit in a sanitizer build): the outcome says so.
TEST(Faults, ChildStoppedByItsMemoryLimitIsRecordedAsOutOfMemory) {
  const std::string root = fresh_dir("fault-memory");
  // Fine enough to need far more than the limit (about 2 GB unlimited).
  const json fault = {{"name", "greedy"},
                      {"params", {{{"name", "fine"}, {"lambda_rel", 0.002}, {"memory_mb", 200}}}}};
  const std::string out = root + "/night";
  const json results = run_report(options(write_manifest(root, fault), out));
  const json* greedy = find_case(results, "greedy-fine");
  ASSERT_TRUE(greedy);
  EXPECT_EQ((*greedy)["mesh"]["outcome"], "out_of_memory") << greedy->dump(1);
  EXPECT_EQ((*greedy)["verdict"], "out_of_memory") << greedy->dump(1);
  EXPECT_NE((*greedy)["why"].get<std::string>().find("limit 200 MB"), std::string::npos) << greedy->dump(1);
  expect_survived(out, "greedy-fine");
}

// Unmounts on every way out of the test.
struct Mount {
  std::string dir;
  bool mounted = false;
  ~Mount() {
    if (mounted) ::umount2(dir.c_str(), MNT_DETACH);
  }
};

// The mesher writes its mesh into a full disk: a 4 KB tmpfs mounted on the
// case's folder (root), or, where none can be mounted, a file-size limit with
// SIGXFSZ ignored, so that the write fails with EFBIG as it would with ENOSPC.
// The writer removes its temporary, the mesher exits 2 saying it cannot write,
// and the report (whose own files are elsewhere) records write_failed.
TEST(Faults, ChildWritingToAFullDiskLeavesNoPartialOutput) {
  const std::string root = fresh_dir("fault-disk");
  const std::string out = root + "/night";
  const std::string case_dir = out + "/cases/full-coarse";
  ASSERT_EQ(std::system(("mkdir -p " + case_dir).c_str()), 0);
  Mount m{case_dir};
  m.mounted = ::mount("tmpfs", case_dir.c_str(), "tmpfs", 0, "size=4k") == 0;
  json fault = {{"name", "full"}, {"params", {{{"name", "coarse"}, {"lambda_rel", 0.3}}}}};
  if (!m.mounted) {
    std::cerr << "[ faults ] no tmpfs (not root?): a full disk is simulated by EFBIG\n";
    fault["mesh_command"] = {"sh", "-c",
                             "trap '' XFSZ; ulimit -f 8; exec \"$0\" mesh \"$1\" -o \"$2\" --lambda-rel 0.3 --report "
                             "\"$3\" --quiet",
                             "{delpsc}", "{input}", "{output}", "{report}"};
  }
  const json results = run_report(options(write_manifest(root, fault), out));
  const json* full = find_case(results, "full-coarse");
  ASSERT_TRUE(full);
  EXPECT_EQ((*full)["mesh"]["outcome"], "write_failed") << full->dump(1);
  EXPECT_EQ((*full)["verdict"], "error");
  EXPECT_NE((*full)["why"].get<std::string>().find("could not write"), std::string::npos) << full->dump(1);
  EXPECT_TRUE(files_in(case_dir).empty()) << "left on the full disk: " << files_in(case_dir).size() << " files";
  expect_survived(out, "full-coarse");
}

// A fuzz campaign child of the report (--fuzz-minutes) killed by a signal: the
// report records its outcome and writes results.json with every case.
TEST(Faults, FuzzChildKilledBySignalIsRecordedAndTheReportCompletes) {
  const std::string root = fresh_dir("fault-fuzz");
  const std::string wrapper = root + "/delpsc-killed-when-fuzzing";
  std::ofstream(wrapper) << "#!/bin/sh\nif [ \"$1\" = fuzz ]; then kill -KILL $$; fi\nexec " << DELPSC_BINARY
                         << " \"$@\"\n";
  ASSERT_EQ(::chmod(wrapper.c_str(), 0755), 0);
  const json fault = {{"name", "plain"}, {"params", {{{"name", "coarse"}, {"lambda_rel", 0.3}}}}};
  ReportOptions o = options(write_manifest(root, fault), root + "/night");
  o.delpsc_binary = wrapper;
  o.fuzz_minutes = 0.01;
  run_report(o);
  const json results = json::parse(testing::slurp(root + "/night/results.json"));
  ASSERT_TRUE(results.contains("fuzz"));
  EXPECT_NE(results["fuzz"]["outcome"].get<std::string>().find("signal 9"), std::string::npos) << results["fuzz"].dump(1);
  EXPECT_EQ(results["cases"].size(), 2u);
  expect_survived(root + "/night", "plain-coarse", /*faulty_meshes=*/true);
}

// A `delpsc fuzz` campaign's child killed by SIGXFSZ while it writes its
// counterexample (genus at half the diagonal fails certify; a 32 KB file-size
// limit, its .psc.json is far larger): the campaign removes the NAME.tmp.PID
// the child left in --out, says so, and counts the case as a failure.
TEST(Faults, FuzzCampaignChildKilledWhileWritingLeavesNoPartialOutput) {
  const std::string root = fresh_dir("fault-fuzz-write");
  const std::string out = root + "/regression";
  const auto r = testing::run_command("ulimit -f 64; " + std::string(DELPSC_BINARY) +
                                      " fuzz --minutes 0.02 --jobs 1 --families genus --halvings 0 --certify-halvings 0 "
                                      "--lambda-rel 0.5 --no-manifest --out " + out);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("signal " + std::to_string(SIGXFSZ)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("removed its partial output " + out + "/fuzz-certify-genus-"), std::string::npos) << r.err;
  for (const std::string& name : files_in(out)) EXPECT_EQ(name.find(".tmp."), std::string::npos) << "partial output left: " << name;
}

}  // namespace
}  // namespace delpsc
