#include "psc/atomic_file.h"

#include <dirent.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "psc/errors.h"

namespace delpsc {

void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temp_path)>& writer) {
  // Beside the target so that rename() stays within one file system; the pid
  // keeps concurrent runs (two cores, parallel tests) from sharing a name.
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  try {
    writer(temp);
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw InputError("output-writable", path, "cannot write " + path + ": rename failed");
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary);
    if (!out) throw InputError("output-writable", path, "cannot open " + path + " for writing");
    out << text;
    out.close();
    if (!out) throw InputError("output-writable", path, "cannot write " + path);
  });
}

std::vector<std::string> remove_partial_outputs(const std::string& dir, long pid) {
  std::vector<std::string> names, removed;
  DIR* d = ::opendir(dir.c_str());
  if (!d) return removed;
  const std::string mark = pid > 0 ? ".tmp." + std::to_string(pid) : ".tmp.";
  while (dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    const size_t at = n.rfind(mark);
    if (at != std::string::npos && (pid <= 0 || at + mark.size() == n.size())) names.push_back(n);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  for (const std::string& n : names)
    if (std::remove((dir + "/" + n).c_str()) == 0) removed.push_back(n);
  return removed;
}

}  // namespace delpsc
