#pragma once
/// Parameters and factories of the baseline optimisers (one Params struct each, JSON keys = field
/// names, unknown keys rejected, bounds checked by read()). Every optimiser takes a seed; the same
/// seed gives the same sequence of asks.
///
///  * CanonicalPso — gbest PSO with constriction (Clerc & Kennedy 2002; Eqs. 19-20 with
///    chi = 0.7298, c1 = c2 = 1.49618), |v_d| <= vmax_fraction range_d, a particle outside the box
///    is not evaluated (same boundary rule as CLPSO).
///  * Cmaes — (mu/mu_w, lambda)-CMA-ES of Hansen's tutorial (2016), own implementation on Eigen:
///    pagmo2's cmaes evolves a whole pagmo::population inside evolve() and cannot be driven
///    ask-tell or by external (remote) evaluators. Samples are clipped into the box.
///  * BinaryGa — the paper's standard binary-coded GA: population 40, bits per variable 16,
///    binary tournament selection, one-point crossover with probability 0.7, bitwise mutation 0.05,
///    one elite.
///  * Cfo — deterministic central force optimisation (Formato 2007/2009): probes on lines
///    parallel to the axes through the diagonal point at gamma, alpha = beta = 0.3 (paper),
///    G = 2, dt = 1, errant probes repositioned with Frep; runs gamma = 0, 0.1, ..., 1 and keeps
///    the best. Deterministic: the seed is unused.

#include <cstdint>
#include <memory>

#include "gaitswarm/optim/optimizer.hpp"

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
  double sigma_fraction = 0.3;  ///< initial step size / mean box range, (0, 1]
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

/// `max_evaluations` sets the iteration schedules (GA generations, CFO steps per gamma).
/// Every optimiser searches `box` and starts in `init_box` (inside `box`): PSO's and GA's first
/// points uniform in it, CMA-ES's first mean uniform in it, CFO's initial probe lines across it.
/// All throw std::invalid_argument on a bad box or bad parameters.
std::unique_ptr<Optimizer> make_pso(const PsoParams& p, const SearchBox& box,
                                    const SearchBox& init_box, std::uint64_t seed);
std::unique_ptr<Optimizer> make_cmaes(const CmaesParams& p, const SearchBox& box,
                                      const SearchBox& init_box, std::uint64_t seed);
std::unique_ptr<Optimizer> make_ga(const GaParams& p, const SearchBox& box, const SearchBox& init_box,
                                   std::uint64_t seed);
std::unique_ptr<Optimizer> make_cfo(const CfoParams& p, const SearchBox& box, const SearchBox& init_box,
                                    std::int64_t max_evaluations);

}  // namespace gaitswarm::optim
