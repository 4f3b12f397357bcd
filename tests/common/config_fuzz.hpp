#pragma once
// One input through one config loader, shared by the bounded GoogleTest (config_fuzz_test.cpp)
// and the libFuzzer target (libfuzzer/fuzz_config.cpp). The property: every input is either
// accepted or refused with a ConfigError (what the CLI turns into exit code 2 and one message);
// any other exception escapes to the caller (a finding), and a crash is a crash.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gaitswarm/experiment/compare_config.hpp"
#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/fitness/config.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::test {

enum class ConfigKind : std::uint8_t { train, fitness, walk, compare, count };

inline const char* to_string(ConfigKind k) {
  switch (k) {
    case ConfigKind::train: return "train";
    case ConfigKind::fitness: return "fitness";
    case ConfigKind::walk: return "walk";
    case ConfigKind::compare: return "compare";
    case ConfigKind::count: break;
  }
  return "?";
}

/// The walk parameter table of the source tree (the walk loader checks values against it).
inline const std::vector<walk_engine::ParameterSpec>& fuzz_table() {
  static const auto t = walk_engine::load_parameter_table(std::string(GAITSWARM_SOURCE_DIR) + "/configs/walk/parameters.json");
  return t;
}

/// Returns true if accepted, false if refused with ConfigError; anything else propagates.
inline bool load_config_text(ConfigKind kind, std::string_view text) {
  try {
    ConfigReader r = ConfigReader::from_string(text, "fuzz.json");
    switch (kind) {
      case ConfigKind::train: problem::parse_train_config(r.json(), "fuzz.json"); break;
      case ConfigKind::fitness: fitness::read_fitness_config(r); break;
      case ConfigKind::walk: walk_engine::read_walk_parameters(r, fuzz_table()); break;
      case ConfigKind::compare: experiment::parse_compare_config(r.json(), "fuzz.json"); break;
      case ConfigKind::count: break;
    }
    return true;
  } catch (const ConfigError&) {
    return false;
  }
}

}  // namespace gaitswarm::test
