// The bytes of a Gmsh .msh file and a cursor over them, for the reader
// (msh_read.cpp): ASCII tokens and binary values behind one interface, so
// that the sections whose binary layout mirrors their ASCII one (every
// section of format 4.1) are parsed by one piece of code. Errors name the
// file, the line and the rule.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "psc/errors.h"

namespace delpsc {

class MshInput {
 public:
  MshInput(std::string bytes, std::string source) : data_(std::move(bytes)), source_(std::move(source)) {}

  bool binary = false;  // values are raw little-endian (ints 4 bytes, size_t and doubles 8)
  size_t bytes() const { return data_.size(); }
  bool at_end() {
    skip_space();
    return pos_ >= data_.size();
  }

  // The next whitespace-separated word (a quoted name with its quotes).
  std::string word(const std::string& what);
  // The next word if it starts with '$' (a section mark), else fails.
  std::string mark(const std::string& what);
  // "name" (quoted, may hold spaces), quotes removed.
  std::string quoted(const std::string& what);
  long long ascii_integer(const std::string& what);
  double ascii_real(const std::string& what);
  // An int, a size_t or a double: ASCII words, or raw values in binary mode.
  long long int32(const std::string& what) { return binary ? raw<std::int32_t>(what) : ascii_integer(what); }
  long long size(const std::string& what);
  double real(const std::string& what);
  // Skips to just past the line that is exactly `end_mark` (a section's end).
  void skip_section(const std::string& end_mark);
  // Skips the one newline that follows the ASCII line before binary data.
  void skip_line_end();

  int line() const;
  [[noreturn]] void fail(const std::string& message, const std::string& rule = "msh-syntax") const;

 private:
  template <typename T>
  T raw(const std::string& what) {
    if (pos_ + sizeof(T) > data_.size()) fail(what + ": the binary block ends early (truncated file?)", "msh-truncated");
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void skip_space();

  std::string data_;
  std::string source_;
  size_t pos_ = 0;
};

}  // namespace delpsc
