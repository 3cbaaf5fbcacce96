// A fresh folder of its own for one test (mkdtemp under the test temp folder), removed with the
// object. Two test runs at once (`ctest -j2` twice) never share a path. Set AIMPC_KEEP_TEST_FILES
// to keep the folders for inspection. readFile: a whole text file ("" when it cannot be read).
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace aimpc::testing {

class UniqueTempDir {
 public:
  // prefix: a readable start of the folder's name (e.g. the test's name).
  explicit UniqueTempDir(const std::string& prefix = "aimpc_test") {
    std::string pattern =
        (std::filesystem::path(::testing::TempDir()) / (prefix + "_XXXXXX")).string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for '" + pattern + "'");
    path_ = pattern;
  }
  ~UniqueTempDir() {
    if (!std::getenv("AIMPC_KEEP_TEST_FILES")) {
      std::error_code ec;
      std::filesystem::remove_all(path_, ec);
    }
  }
  UniqueTempDir(const UniqueTempDir&) = delete;
  UniqueTempDir& operator=(const UniqueTempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // Writes text into the file `name` in the folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file) << text;
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace aimpc::testing
