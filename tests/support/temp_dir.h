// A fresh empty folder for a test's files.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <string>

namespace delpsc::testing {

// NAME-XXXXXX under gtest's temporary folder, made new (mkdtemp).
inline std::string fresh_dir(const std::string& name) {
  std::string templ = ::testing::TempDir() + "/" + name + "-XXXXXX";
  return ::mkdtemp(templ.data());
}

// `text` written to NAME under gtest's temporary folder; returns its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace delpsc::testing
