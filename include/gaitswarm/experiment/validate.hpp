#pragma once
/// Validation of a gait stage's result (layered learning, docs/training.md "Validation").
///
/// A training evaluation is a few noisy episodes, and the best of a thousand noisy evaluations is
/// mostly the luckiest: a gait that falls in one episode of five can come out on top. The
/// validation re-runs the stage's best distinct candidates (from history.csv) on the paper's
/// protocol with many trials each and keeps the one with the fewest falls (then errors, then the
/// highest mean speed), written as validated.json beside best.json.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "gaitswarm/fitness/protocol.hpp"

namespace gaitswarm::experiment {

struct ValidateOptions {
  int candidates = 12;   ///< distinct parameter vectors, best training fitness first
  int trials = 50;       ///< per candidate (per angle for the turn protocol)
  fitness::Protocol protocol = fitness::Protocol::Straight;
  std::string physics = "exact";
  int workers = 2;       ///< parallel simulators
  std::uint64_t seed = 1;
  /// The straight set to switch to while walking straight (stage 2 of layered learning with
  /// "switch_from_base"): the candidates are then the turning set.
  std::optional<std::filesystem::path> straight_params;
  /// With straight_params: the straight set is a candidate for turning too (the table's last row,
  /// rank -1), so the stage's result never turns worse than its base.
  bool include_base = false;
  double switch_turn_rate = 0.3;  ///< the switch of the stage's objective (fitness::GaitSwitch)
  double switch_blend_s = 0.5;
  std::filesystem::path executable;  ///< the gaitswarm whose `sim` the trials run on; empty: this one
};

/// Reads "validate" of a layered stage: {"candidates": N, "trials": N, "protocol":
/// "straight"|"turn", "workers": N, "seed": N, "include_base": bool}. Throws ConfigError naming `where` and the key.
ValidateOptions parse_validate_options(const nlohmann::json& j, const std::string& where);

/// Validates the finished stage in `stage_dir` (best.json and history.csv must exist) and writes
/// stage_dir/validated.json: best.json's content with the chosen candidate's "parameters",
/// "fitness" and "cost" from its training row, plus "validation" (the options and a table of
/// every candidate: training fitness, falls, errors, finished, mean speed). Returns the path.
/// Throws std::runtime_error if no candidate can be evaluated.
std::filesystem::path validate_stage(const std::filesystem::path& stage_dir, const ValidateOptions& o);

}  // namespace gaitswarm::experiment
