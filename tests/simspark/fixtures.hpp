#pragma once
// Loading the recorded rcssserver3d fixtures (GAITSWARM_FIXTURES_DIR) for the simspark tests.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/traces.hpp"

namespace gaitswarm::simspark::testing {

inline std::filesystem::path fixtures_dir() { return GAITSWARM_FIXTURES_DIR; }

/// Frames of a messages/*.txt file (header lines starting with '#' skipped).
inline std::vector<std::string> message_frames(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    out.push_back(line);
  }
  return out;
}

inline std::vector<std::string> messages(const std::string& name) {
  return message_frames(fixtures_dir() / "messages" / name);
}

using test::TraceRecord;

inline std::vector<TraceRecord> trace(const std::filesystem::path& file) { return test::read_trace_file(file); }

inline std::vector<TraceRecord> named_trace(const std::string& name) {
  return trace(fixtures_dir() / "traces" / (name + ".jsonl"));
}

/// Every trace file (traces/*.jsonl and traces/repeats/*.jsonl), sorted.
inline std::vector<std::filesystem::path> trace_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& dir : {fixtures_dir() / "traces", fixtures_dir() / "traces" / "repeats"})
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".jsonl") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// Every messages/*.txt file, sorted.
inline std::vector<std::filesystem::path> message_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(fixtures_dir() / "messages"))
    if (e.path().extension() == ".txt") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace gaitswarm::simspark::testing
