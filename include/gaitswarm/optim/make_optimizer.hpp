#pragma once
/// The optimisers a run config (run_config.hpp) names, behind the ask-tell seam (optimizer.hpp);
/// each one's own factory is in algorithms.hpp.

#include <cstdint>
#include <memory>
#include <string>

#include "gaitswarm/optim/algorithms.hpp"
#include "gaitswarm/optim/optimizer.hpp"
#include "gaitswarm/optim/run_config.hpp"
#include "gaitswarm/pso/swarm.hpp"

namespace gaitswarm::optim {

/// The swarm engine configuration of a clpso/pclpso run over `box`/`init_box`.
pso::SwarmConfig swarm_config(const RunConfig& c, const SearchBox& box, const SearchBox& init_box);

/// The optimiser the config names, over `box` (init_box may equal box).
std::unique_ptr<Optimizer> make_optimizer(const RunConfig& c, const SearchBox& box,
                                          const SearchBox& init_box);

/// Ask-tell adapter of pso::PclpsoEngine (clpso = 1 group).
std::unique_ptr<Optimizer> make_clpso(const pso::SwarmConfig& c, std::uint64_t seed,
                                      std::string name = "pclpso");

}  // namespace gaitswarm::optim
