// Atomic file output: write to a temporary beside the target, then rename,
// so a failed run never leaves a half-written file.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace delpsc {

// Calls writer(temp_path); on success renames temp_path to path. If writer
// throws, the temporary is removed and the exception propagates.
void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temp_path)>& writer);

// Convenience for text output.
void write_text_atomically(const std::string& path, const std::string& text);

// A writer killed by a signal leaves its temporary (NAME.tmp.PID) behind: a
// runner whose child has ended removes them from the folder it wrote to, those
// of process `pid` only when pid > 0 (a folder shared by live writers).
// Returns the names removed, sorted.
std::vector<std::string> remove_partial_outputs(const std::string& dir, long pid = 0);

}  // namespace delpsc
