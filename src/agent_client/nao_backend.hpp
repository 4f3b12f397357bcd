#pragma once
// The NAO episode backend of the agent's fitness seam (objective.function = "gait"): the
// particle's 13 values overlay the base walk config, fitness::NaoFitnessBackend walks them
// through the F1/F2 episode of the fitness config on the simulator at `sim`, cost = -fitness.
#include <memory>

#include "gaitswarm/agent_client/fitness_backend.hpp"

namespace gaitswarm::agent_client {

/// Throws ConfigError when a file of the objective cannot be found or read.
std::unique_ptr<FitnessBackend> make_nao_backend(const problem::TrainConfig& config, const SimulatorEndpoint& sim);

/// The gait objective's description: the table's box of the optimised parameters, the init box
/// (objective.init_spread around the base walk, clipped to the box), their names and the base
/// walk as start point. Throws ConfigError when a file cannot be found or read.
problem::Description describe_gait(const problem::TrainConfig& config);

}  // namespace gaitswarm::agent_client
