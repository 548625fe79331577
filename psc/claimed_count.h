// A header's count is believed only as far as the file can hold it: before
// anything is allocated from a claimed count, the count times the fewest
// bytes one record can take must fit in the file. A 100-byte file that
// claims 10^12 vertices fails at once with a message, not with bad_alloc.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

#include "psc/errors.h"

namespace delpsc {

inline constexpr long long kCheapClaim = 65536;

// The file's size in bytes (0 when it cannot be told).
inline std::uintmax_t file_bytes(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t n = std::filesystem::file_size(path, ec);
  return ec ? 0 : n;
}

// Throws InputError("claimed-count") when `claimed` records of at least
// `min_record_bytes` each cannot fit in `bytes`. `where` prefixes the message
// ("mesh.off line 2"), `what` names the records ("vertices").
inline void require_count_fits(long long claimed, long long min_record_bytes, std::uintmax_t bytes,
                               const std::string& path, const std::string& where, const std::string& what) {
  // A small claim costs nothing to believe, and the record-by-record reader
  // then names the exact line where a truncated file ends.
  if (claimed <= kCheapClaim || bytes == 0) return;
  const std::uintmax_t most = bytes / static_cast<std::uintmax_t>(min_record_bytes);
  if (static_cast<std::uintmax_t>(claimed) <= most) return;
  throw InputError("claimed-count", path,
                   where + ": the header claims " + std::to_string(claimed) + " " + what + ", but the file's " +
                       std::to_string(bytes) + " bytes hold at most " + std::to_string(most) + " (one takes at least " +
                       std::to_string(min_record_bytes) + " bytes) [claimed-count]");
}

}  // namespace delpsc
