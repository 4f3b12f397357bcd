// The configuration sections of the baseline optimisers (optim/params.hpp): bounds checked,
// unknown keys rejected by the caller's ConfigReader::finish.
#include "gaitswarm/optim/params.hpp"

#include "gaitswarm/common/config.hpp"

namespace gaitswarm::optim {

void PsoParams::read(ConfigReader& r) {
  r.read("swarm_size", swarm_size, 1, 100000);
  r.read("chi", chi, 0.0, 2.0);
  r.read("c1", c1, 0.0, 4.0);
  r.read("c2", c2, 0.0, 4.0);
  r.read("vmax_fraction", vmax_fraction, 1e-9, 1.0);
}

void CmaesParams::read(ConfigReader& r) {
  r.read("lambda", lambda, 0, 100000);
  r.read("sigma_fraction", sigma_fraction, 1e-9, 1.0);
  r.read("restart_generations", restart_generations, 0, 100000);
  r.read("restart_sigma_factor", restart_sigma_factor, 1e-6, 1.0);
}

void GaParams::read(ConfigReader& r) {
  r.read("population", population, 2, 100000);
  r.read("bits_per_variable", bits_per_variable, 2, 30);
  r.read("crossover", crossover, 0.0, 1.0);
  r.read("mutation", mutation, 0.0, 1.0);
  r.read("elites", elites, 0, 100000);
  if (elites >= population) r.fail("elites", "must be below population");
}

void CfoParams::read(ConfigReader& r) {
  r.read("probes_per_dimension", probes_per_dimension, 2, 1000);
  r.read("alpha", alpha, 0.0, 10.0);
  r.read("beta", beta, 0.0, 10.0);
  r.read("g", g, 1e-9, 100.0);
  r.read("gamma_start", gamma_start, 0.0, 1.0);
  r.read("gamma_stop", gamma_stop, 0.0, 1.0);
  r.read("gamma_step", gamma_step, 1e-9, 1.0);
  if (gamma_stop < gamma_start) r.fail("gamma_stop", "must be >= gamma_start");
}

}  // namespace gaitswarm::optim
