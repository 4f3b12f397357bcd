#pragma once
// A fresh directory under the system temp directory for one test, removed with everything in
// it when the test's TempDir goes out of scope (also when an assertion returns early).
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace gaitswarm::test {

class TempDir {
 public:
  /// Creates <tmp>/gaitswarm-<name>-XXXXXX (mkdtemp: unique even for parallel test processes).
  explicit TempDir(const std::string& name = "test") {
    std::string templ = (std::filesystem::temp_directory_path() / ("gaitswarm-" + name + "-XXXXXX")).string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp " + templ + " failed");
    path_ = templ;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);  // best effort: a test must not fail in its cleanup
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// path() / relative
  std::filesystem::path operator/(const std::filesystem::path& relative) const { return path_ / relative; }
  /// Writes `text` to path() / `name`, creating its directories.
  void write(const std::string& name, const std::string& text) const {
    std::filesystem::create_directories((path_ / name).parent_path());
    std::ofstream(path_ / name, std::ios::binary) << text;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace gaitswarm::test
