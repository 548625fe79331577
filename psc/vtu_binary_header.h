// The byte counts a .vtu's binary array headers claim, checked against the
// file's size before VTK allocates from them (VTK 9.1 allocates a block of
// the size its header claims: an OOM found by the vtu harness).
#pragma once

#include <cstdint>
#include <string>

namespace delpsc {

// How a file stores its binary arrays, from its <VTKFile> and <AppendedData>.
struct VtuBinaryLayout {
  std::string path;
  std::uintmax_t file_bytes = 0;
  int word_bytes = 4;          // header_type UInt32 (VTK's default) or UInt64
  bool compressed = false;     // a compressor attribute: block headers
  bool big_endian = false;     // byte_order="BigEndian": the header words too
  std::int64_t appended = -1;  // where appended data starts in the file; -1: none
  bool appended_base64 = false;
};

// Throws InputError (claimed-count) naming `label` when the header of a
// binary array (format "binary": inline, after the start tag at byte
// `element_at` of the file; "appended": `offset` into the appended data)
// claims more bytes than the file could hold: its own size uncompressed,
// kMaxCompression times it compressed. A header that cannot be read is left
// to VTK.
void require_binary_claim_fits(const VtuBinaryLayout& layout, const std::string& format, std::int64_t element_at,
                               const char* offset, const std::string& label);

}  // namespace delpsc
