// Atomic file output: write to a temporary beside the target, then rename,
// so a failed run never leaves a half-written file.
#pragma once

#include <functional>
#include <string>

namespace delpsc {

// Calls writer(temp_path); on success renames temp_path to path. If writer
// throws, the temporary is removed and the exception propagates.
void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temp_path)>& writer);

// Convenience for text output.
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace delpsc
