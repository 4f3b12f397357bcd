#pragma once
/// Factories of the baseline optimisers (their parameters: params.hpp). Every optimiser takes a
/// seed; the same seed gives the same sequence of asks.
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
#include "gaitswarm/optim/params.hpp"

namespace gaitswarm::optim {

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
