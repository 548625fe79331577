// SHA-256 of a file's bytes, as 64 lowercase hex digits: what a certificate
// names its input and its mesh by.
#pragma once

#include <string>

namespace delpsc {

// Throws InputError("file-readable") when the file cannot be read.
std::string sha256_file(const std::string& path);

// Of a string's bytes (for tests and small texts).
std::string sha256_bytes(const std::string& bytes);

}  // namespace delpsc
