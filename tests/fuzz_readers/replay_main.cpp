// fuzz_replay HARNESS PATH...: runs a harness on each file (folders: every file
// in them, sorted), as libFuzzer would on one input. The ctest tests
// fuzz_replay.NAME replay the seeds and every kept finding of each harness in
// every build (a finding that comes back aborts, or fails under the sanitizers).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

#include "harnesses.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 2) {
    std::cerr << "usage: fuzz_replay HARNESS [FILE|DIR]...\n";
    return 2;
  }
  const auto* h = delpsc::fuzz_readers::find_harness(argv[1]);
  if (!h) {
    std::cerr << "fuzz_replay: no harness " << argv[1] << "\n";
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 2; i < argc; ++i) {
    const fs::path p = argv[i];
    if (fs::is_directory(p)) {
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (fs::exists(p)) {
      files.push_back(p);
    } else {
      std::cerr << "fuzz_replay: " << p << " does not exist\n";
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::cout << "fuzz_replay " << argv[1] << ": " << f.string() << " (" << bytes.size() << " bytes)\n" << std::flush;
    h->run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << "fuzz_replay " << argv[1] << ": " << files.size() << " inputs, no finding\n";
  return 0;
}
