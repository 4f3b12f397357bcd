// The optimiser a run config names (optim/make_optimizer.hpp).
#include "gaitswarm/optim/make_optimizer.hpp"

#include <stdexcept>

#include "gaitswarm/optim/algorithms.hpp"

namespace gaitswarm::optim {

pso::SwarmConfig swarm_config(const RunConfig& c, const SearchBox& box, const SearchBox& init_box) {
  pso::SwarmConfig s;
  s.box = box;
  s.init_box = init_box;
  s.params = c.clpso;
  s.topology = c.topology;
  if (c.algorithm == Algorithm::clpso) s.topology.groups = 1;
  s.max_evaluations = c.max_evaluations;
  s.pool_update = c.pool_update;
  return s;
}

std::unique_ptr<Optimizer> make_optimizer(const RunConfig& c, const SearchBox& box,
                                          const SearchBox& init_box) {
  switch (c.algorithm) {
    case Algorithm::clpso: return make_clpso(swarm_config(c, box, init_box), c.seed, "clpso");
    case Algorithm::pclpso: return make_clpso(swarm_config(c, box, init_box), c.seed, "pclpso");
    case Algorithm::pso: return make_pso(c.pso, box, init_box, c.seed);
    case Algorithm::cmaes: return make_cmaes(c.cmaes, box, init_box, c.seed);
    case Algorithm::ga: return make_ga(c.ga, box, init_box, c.seed);
    case Algorithm::cfo: return make_cfo(c.cfo, box, init_box, c.max_evaluations);
  }
  throw std::invalid_argument("make_optimizer: bad algorithm");
}

}  // namespace gaitswarm::optim
