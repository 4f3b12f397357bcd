#pragma once
// Reading the files a test's code or child process wrote.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

namespace gaitswarm::test {

/// The whole file; empty when it cannot be read.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The file as JSON; std::nullopt when it is missing or not (yet completely) written.
inline std::optional<nlohmann::json> read_json(const std::filesystem::path& p) {
  auto j = nlohmann::json::parse(slurp(p), nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

}  // namespace gaitswarm::test
