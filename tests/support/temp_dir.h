// A fresh empty folder for a test's files.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>

namespace delpsc::testing {

// NAME-XXXXXX under gtest's temporary folder, made new (mkdtemp).
inline std::string fresh_dir(const std::string& name) {
  std::string templ = ::testing::TempDir() + "/" + name + "-XXXXXX";
  return ::mkdtemp(templ.data());
}

}  // namespace delpsc::testing
