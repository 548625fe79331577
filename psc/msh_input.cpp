#include "psc/msh_input.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cerrno>
#include <cstdlib>

namespace delpsc {

void MshInput::skip_space() {
  while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
}

std::string MshInput::word(const std::string& what) {
  skip_space();
  if (pos_ >= data_.size()) fail(what + " expected, but the file ends");
  const size_t start = pos_;
  while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
  return data_.substr(start, pos_ - start);
}

std::string MshInput::mark(const std::string& what) {
  const std::string w = word(what);
  if (w.empty() || w[0] != '$') fail(what + " expected, got '" + w.substr(0, 40) + "'");
  return w;
}

std::string MshInput::quoted(const std::string& what) {
  skip_space();
  if (pos_ >= data_.size() || data_[pos_] != '"') fail(what + " must be a quoted name");
  const size_t end = data_.find('"', pos_ + 1);
  const size_t line_end = data_.find('\n', pos_ + 1);
  if (end == std::string::npos || end > line_end) fail(what + ": the quoted name is not closed on its line");
  std::string name = data_.substr(pos_ + 1, end - pos_ - 1);
  pos_ = end + 1;
  return name;
}

long long MshInput::ascii_integer(const std::string& what) {
  const std::string t = word(what);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE) fail(what + " must be an integer, got '" + t.substr(0, 40) + "'");
  return v;
}

double MshInput::ascii_real(const std::string& what) {
  const std::string t = word(what);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (*end != '\0') fail(what + " must be a number, got '" + t.substr(0, 40) + "'");
  return v;
}

long long MshInput::size(const std::string& what) {
  if (!binary) return ascii_integer(what);
  const std::uint64_t v = raw<std::uint64_t>(what);
  if (v > static_cast<std::uint64_t>(1) << 62) fail(what + " is impossibly large: " + std::to_string(v));
  return static_cast<long long>(v);
}

double MshInput::real(const std::string& what) {
  const double v = binary ? raw<double>(what) : ascii_real(what);
  if (!std::isfinite(v)) fail(what + " is not finite", "msh-finite");
  return v;
}

void MshInput::skip_section(const std::string& end_mark) {
  size_t at = pos_;
  while (true) {
    at = data_.find(end_mark, at);
    if (at == std::string::npos) fail("the section has no " + end_mark + " (truncated file?)");
    const bool starts_line = at == 0 || data_[at - 1] == '\n';
    const size_t after = at + end_mark.size();
    const bool ends_line = after == data_.size() || data_[after] == '\n' || data_[after] == '\r';
    if (starts_line && ends_line) {
      pos_ = after;
      return;
    }
    at = after;
  }
}

void MshInput::skip_line_end() {
  while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\r')) ++pos_;
  if (pos_ < data_.size() && data_[pos_] == '\n') ++pos_;
}

int MshInput::line() const {
  const size_t upto = std::min(pos_, data_.size());
  return 1 + static_cast<int>(std::count(data_.begin(), data_.begin() + static_cast<long>(upto), '\n'));
}

void MshInput::fail(const std::string& message, const std::string& rule) const {
  const std::string where = binary ? " byte " + std::to_string(pos_) : " line " + std::to_string(line());
  throw InputError(rule, source_, source_ + where + ": " + message + " [" + rule + "]");
}

}  // namespace delpsc
