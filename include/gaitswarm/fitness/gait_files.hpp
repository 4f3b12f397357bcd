#pragma once
/// The one way to find a config file and to read a gait parameter file with its base, for the
/// training backend, `gaitswarm eval`, `walk`, `compare` and `validate` alike.
///
///   const auto table = walk_engine::load_parameter_table(resolve_config_path("configs/walk/parameters.json"));
///   const walk_engine::WalkParameters w = load_gait_file("configs/walk/layered_turn.json", table);

#include <filesystem>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::fitness {

/// Where a config path points: as given if it exists (absolute or relative to the working
/// directory), else inside walk_engine::find_config_dir() (a leading "configs/" removed).
/// Throws ConfigError ("PATH: cannot open file", naming both places) if neither exists.
std::filesystem::path resolve_config_path(const std::string& path);

/// The walk a gait parameter file describes (file found by resolve_config_path):
/// - a walk config ({optimised, fixed}) as it is;
/// - a training result ({parameters, describe.base}) overlays its parameters on the walk of its
///   describe.base, read by this same rule (so layered learning keeps stage 1's fixed
///   parameters in stage 2); without describe.base on configs/walk/default.json;
/// - a plain {name: value} overlay on configs/walk/default.json.
/// Throws ConfigError for a missing or bad file and for a base chain longer than 8 (a loop).
walk_engine::WalkParameters load_gait_file(const std::string& path, const std::vector<walk_engine::ParameterSpec>& table);

/// describe.switch {turn_rate, blend_s} of a training result (the gait switch it was trained
/// with), if the file has one; std::nullopt for an empty name, a missing file or no switch.
/// Throws ConfigError for a switch outside turn_rate [0, 10], blend_s [0, 5].
std::optional<std::pair<double, double>> read_gait_switch(const std::string& file);

}  // namespace gaitswarm::fitness
