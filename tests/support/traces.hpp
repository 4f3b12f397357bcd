#pragma once
// The recorded rcssserver3d traces (fixtures README section 2: one JSON record per line,
// {"cycle", "phase", "recv", "sent", "trainer"}, null where nothing went that way), read once
// for every test and the fidelity report.
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitswarm::test {

struct TraceRecord {
  int cycle = 0;
  std::string phase;
  std::optional<std::string> recv;     ///< the frame the agent received; none for the connect record
  std::optional<std::string> sent;     ///< what the agent sent in reply
  std::optional<std::string> trainer;  ///< what the trainer (monitor port) sent
};

/// Every record of a trace file, empty lines skipped. Throws std::runtime_error when the file
/// cannot be opened, nlohmann::json::exception on a bad record.
inline std::vector<TraceRecord> read_trace_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open trace " + file.string());
  std::vector<TraceRecord> out;
  const auto text = [](const nlohmann::json& j, const char* key) {
    return j.contains(key) && j.at(key).is_string() ? std::optional<std::string>(j.at(key).get<std::string>()) : std::nullopt;
  };
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line);
    out.push_back({j.at("cycle").get<int>(), j.value("phase", ""), text(j, "recv"), text(j, "sent"), text(j, "trainer")});
  }
  return out;
}

/// traces/NAME.jsonl of the fixtures (GAITSWARM_FIXTURES_DIR).
inline std::vector<TraceRecord> fixture_trace(const std::string& name) {
  return read_trace_file(std::filesystem::path(GAITSWARM_FIXTURES_DIR) / "traces" / (name + ".jsonl"));
}

}  // namespace gaitswarm::test
