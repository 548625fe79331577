#include "psc/atomic_file.h"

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

}  // namespace delpsc
