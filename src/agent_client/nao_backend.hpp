#pragma once
// The NAO episode backend of the agent's fitness seam (objective.function = "gait"): the
// particle's 13 values overlay the base walk config, fitness::NaoFitnessBackend walks them
// through the F1/F2 episode of the fitness config on the simulator at `sim`, cost = -fitness.
#include <memory>

#include "gaitswarm/agent_client/fitness_backend.hpp"

namespace gaitswarm::agent_client {

/// Throws ConfigError when a file of the objective cannot be found or read.
std::unique_ptr<FitnessBackend> make_nao_backend(const TrainConfig& config, const SimulatorEndpoint& sim);

/// Where a config path of a run config points: as given if it exists (absolute or relative to
/// the working directory), else inside walk_engine::find_config_dir() (a leading "configs/"
/// removed). Throws ConfigError naming both places if neither exists.
std::filesystem::path resolve_config_path(const std::string& path);

}  // namespace gaitswarm::agent_client
