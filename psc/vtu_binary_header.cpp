#include "psc/vtu_binary_header.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <cstring>
#include <fstream>
#include <vector>

#include "psc/errors.h"

namespace delpsc {
namespace {

// zlib reaches about 1032:1 and LZ4 255:1; a whole file of meshes (points
// do not repeat) stays far below this.
constexpr std::uintmax_t kMaxCompression = 4096;

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

// The first `n` bytes that `text` encodes (whitespace skipped); fewer when it
// ends or holds anything else first.
std::vector<unsigned char> base64_prefix(const char* text, size_t n) {
  std::vector<unsigned char> out;
  unsigned bits = 0;
  int count = 0;
  for (const char* c = text; *c && out.size() < n; ++c) {
    if (*c == ' ' || *c == '\n' || *c == '\r' || *c == '\t') continue;
    const int v = base64_value(*c);
    if (v < 0) break;
    bits = (bits << 6) | static_cast<unsigned>(v);
    if ((count += 6) >= 8) out.push_back(static_cast<unsigned char>(bits >> (count -= 8)));
  }
  return out;
}

std::vector<unsigned char> file_bytes_at(const std::string& path, std::int64_t at, size_t n) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(at);
  std::vector<unsigned char> out(n);
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(n));
  out.resize(in ? n : 0);
  return out;
}

// The base64 text after the start tag at `at` (the element's first 4 KiB).
std::string inline_text(const std::string& path, std::int64_t at) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(at);
  std::string text(4096, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  const size_t open = text.find('>');
  return open == std::string::npos ? "" : text.substr(open + 1);
}

std::vector<unsigned char> header_bytes(const VtuBinaryLayout& layout, const std::string& format,
                                        std::int64_t element_at, const char* offset, size_t n) {
  if (format == "binary") return element_at < 0 ? std::vector<unsigned char>{} : base64_prefix(inline_text(layout.path, element_at).c_str(), n);
  if (format != "appended" || layout.appended < 0 || !offset) return {};
  char* end = nullptr;
  const long long at = std::strtoll(offset, &end, 10);
  if (end == offset || at < 0) return {};
  if (!layout.appended_base64) return file_bytes_at(layout.path, layout.appended + at, n);
  const std::vector<unsigned char> text = file_bytes_at(layout.path, layout.appended + at, (n + 2) / 3 * 4);
  const std::string chars(text.begin(), text.end());
  return base64_prefix(chars.c_str(), n);
}

// Header word k, in the file's byte order (VTK writes the header in it).
std::uintmax_t word(const std::vector<unsigned char>& bytes, int k, const VtuBinaryLayout& layout) {
  const int width = layout.word_bytes;
  std::uintmax_t v = 0;
  for (int i = 0; i < width; ++i) {
    const int b = layout.big_endian ? i : width - 1 - i;
    v = (v << 8) | bytes[static_cast<size_t>(k * width + b)];
  }
  return v;
}

// The compressed size of each block follows the three words: VTK allocates
// a buffer of that size before it reads the block, so each must lie within
// the file. Read when the header's words can be (a few blocks: the first
// 4 KiB of an inline array).
void require_compressed_blocks_fit(const VtuBinaryLayout& layout, const std::string& format, std::int64_t element_at,
                                   const char* offset, const std::string& label,
                                   const std::vector<unsigned char>& first) {
  const std::uintmax_t blocks = word(first, 0, layout);
  if (blocks == 0 || blocks > 512) return;
  const size_t n = static_cast<size_t>((3 + blocks) * static_cast<std::uintmax_t>(layout.word_bytes));
  const std::vector<unsigned char> bytes = header_bytes(layout, format, element_at, offset, n);
  if (bytes.size() < n) return;
  for (std::uintmax_t b = 0; b < blocks; ++b) {
    const std::uintmax_t size = word(bytes, static_cast<int>(3 + b), layout);
    if (size <= layout.file_bytes) continue;
    throw InputError("claimed-count", label,
                     layout.path + ": " + label + " claims a compressed block of " + std::to_string(size) +
                         " bytes, but the file has " + std::to_string(layout.file_bytes) + " [claimed-count]");
  }
}

}  // namespace

void require_binary_claim_fits(const VtuBinaryLayout& layout, const std::string& format, std::int64_t element_at,
                               const char* offset, const std::string& label) {
  const int words = layout.compressed ? 3 : 1;
  const size_t n = static_cast<size_t>(words * layout.word_bytes);
  const std::vector<unsigned char> bytes = header_bytes(layout, format, element_at, offset, n);
  if (bytes.size() < n || layout.file_bytes == 0) return;
  const std::uintmax_t limit = layout.compressed ? kMaxCompression * layout.file_bytes : layout.file_bytes;
  std::uintmax_t claimed = word(bytes, 0, layout);
  if (layout.compressed) {  // blocks, the size of each, the size of the last (0: a whole block)
    const std::uintmax_t blocks = claimed, block = word(bytes, 1, layout), last = word(bytes, 2, layout);
    const std::uintmax_t most = std::numeric_limits<std::uintmax_t>::max();
    const std::uintmax_t full = blocks < 2 ? 0 : block > most / (blocks - 1) ? most : (blocks - 1) * block;
    const std::uintmax_t tail = last ? last : block;
    claimed = blocks == 0 ? 0 : std::max(block, full > most - tail ? most : full + tail);
  }
  if (claimed <= limit) {
    if (layout.compressed) require_compressed_blocks_fit(layout, format, element_at, offset, label, bytes);
    return;
  }
  throw InputError("claimed-count", label,
                   layout.path + ": " + label + " claims " + std::to_string(claimed) + " bytes" +
                       (layout.compressed ? " once uncompressed" : "") + ", but the file's " +
                       std::to_string(layout.file_bytes) + " bytes cannot hold more than " + std::to_string(limit) +
                       " [claimed-count]");
}

}  // namespace delpsc
