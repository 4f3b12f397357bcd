#pragma once
// The received frames of a recorded rcssserver3d trace (support/traces.hpp), decoded.
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitswarm/simspark/perception.hpp"
#include "support/traces.hpp"

namespace gaitswarm::fitness::testing {

inline std::vector<simspark::Perception> read_trace(const std::string& name) {
  std::vector<simspark::Perception> out;
  for (const auto& r : test::fixture_trace(name)) {
    if (!r.recv) continue;
    auto p = simspark::parse_perception(*r.recv);
    if (!p) throw std::runtime_error(name + ": undecodable frame: " + p.error().to_string());
    out.push_back(std::move(*p));
  }
  return out;
}

}  // namespace gaitswarm::fitness::testing
