#pragma once
/// Parameters of the baseline optimisers, one struct each (JSON keys = field names, unknown keys
/// rejected, bounds checked by read()): the sections "pso", "cmaes", "ga" and "cfo" of a run
/// config (run_config.hpp). Plain values, read without the optimisers (algorithms.hpp).

namespace gaitswarm {
class ConfigReader;
}

namespace gaitswarm::optim {

struct PsoParams {
  int swarm_size = 10;          ///< [1, 100000]
  double chi = 0.7298;          ///< constriction / inertia, [0, 2]
  double c1 = 1.49618;          ///< cognitive, [0, 4]
  double c2 = 1.49618;          ///< social, [0, 4]
  double vmax_fraction = 0.2;   ///< (0, 1]
  void read(ConfigReader& r);
};

struct CmaesParams {
  int lambda = 0;               ///< population; 0 = 4 + floor(3 ln n); [0, 100000]
  double sigma_fraction = 0.3;  ///< initial step size, a fraction of each variable's box range, (0, 1]
  /// Generations without a new best after which the search restarts at its best point with the
  /// initial step size and covariance (the restart-from-best of a staged run); 0 = never, [0, 100000].
  int restart_generations = 0;
  /// Each restart's initial step size is the previous one's times this, (0, 1]: 1 restarts as
  /// wide as the start, 0.5 halves it each time (a staged refinement).
  double restart_sigma_factor = 1.0;
  void read(ConfigReader& r);
};

struct GaParams {
  int population = 40;          ///< [2, 100000], even
  int bits_per_variable = 16;   ///< [2, 30]
  double crossover = 0.7;       ///< [0, 1]
  double mutation = 0.05;       ///< per bit, [0, 1]
  int elites = 1;               ///< [0, population)
  void read(ConfigReader& r);
};

struct CfoParams {
  int probes_per_dimension = 4;  ///< [2, 1000]
  double alpha = 0.3;            ///< mass exponent, [0, 10]
  double beta = 0.3;             ///< distance exponent, [0, 10]
  double g = 2.0;                ///< gravitational constant, (0, 100]
  double gamma_start = 0.0;      ///< [0, 1]
  double gamma_stop = 1.0;       ///< [gamma_start, 1]
  double gamma_step = 0.1;       ///< (0, 1]
  void read(ConfigReader& r);
};

}  // namespace gaitswarm::optim
