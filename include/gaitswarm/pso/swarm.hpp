#pragma once
/// Single-process CLPSO and PCLPSO: the whole topology (agents, swap pools, master elite pool) in
/// one process over the same particle/pool code the daemons use. Used by tests, by the benchmark
/// driver and as baselines.
///
///   PclpsoEngine e(config, seed);            // ask-tell
///   while (!e.done()) { auto xs = e.ask(); e.tell(costs_of(xs)); }
///   RunResult r = run_pclpso(objective, config, seed);   // or the same loop, done for you
///
/// Iteration structure: every iteration each particle steps once (Eq. 21); particles outside the
/// box are not evaluated. Evaluation order is group 0 slots 0..K-1, group 1, ... The run stops
/// when `max_evaluations` evaluations were made or `max_iterations` iterations passed
/// (max_iterations = max_evaluations / total particles, as in Liang et al.'s code, which sets the
/// inertia schedule). Every `exchange_period` iterations each group's lbest goes to the elite pool
/// and the gbest taken from it is put into a random slot of every group's pool (Algorithms 2-3).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/pso/params.hpp"
#include "gaitswarm/pso/particle.hpp"
#include "gaitswarm/pso/pools.hpp"
#include "gaitswarm/pso/types.hpp"

namespace gaitswarm::pso {

/// Cost of a point (lower is better).
using Objective = std::function<double(std::span<const double>)>;

/// When a particle's new pbest becomes visible to the others.
enum class PoolUpdate {
  immediate,      ///< right after its evaluation (Liang et al.'s sequential reference code)
  per_iteration,  ///< after the whole group was evaluated (the daemons: Algorithm 3 lines 8, 15)
};

/// How the particles are arranged. groups == 1 is plain CLPSO.
struct Topology {
  int groups = 1;            ///< number of swap groups, >= 1
  int agents_per_group = 10; ///< particles (agents) per group, >= 1 (ps of Eq. 22)
  /// P: iterations between lbest/gbest exchanges, >= 1. 50 rather than 10: injecting gbest every
  /// 10 iterations collapses the groups onto one basin (docs/results.md).
  int exchange_period = 50;
  bool operator==(const Topology&) const = default;
};

/// Everything a single-process run needs besides the objective and the seed.
struct SwarmConfig {
  SearchBox box;       ///< search box (boundary rule)
  SearchBox init_box;  ///< initialisation range (inside box); empty lower/upper = box
  ClpsoParams params;
  Topology topology;
  std::int64_t max_evaluations = 30000;
  PoolUpdate pool_update = PoolUpdate::per_iteration;
  /// Throws std::invalid_argument on any inconsistency.
  void validate() const;
};

struct RunResult {
  PbestEntry best;               ///< best point and cost found
  std::int64_t evaluations = 0;  ///< objective calls made
  std::int64_t iterations = 0;   ///< iterations completed
  std::vector<double> history;   ///< best cost after each iteration
};

/// Ask-tell engine for CLPSO (1 group) / PCLPSO (several groups).
class PclpsoEngine {
 public:
  /// Throws std::invalid_argument from config.validate().
  PclpsoEngine(SwarmConfig config, std::uint64_t seed);

  /// The points to evaluate next, in order: per_iteration -> every in-box particle of the
  /// current iteration; immediate -> one point. Empty only when done().
  std::vector<Point> ask();
  /// Costs of the points of the last ask(), same order. Throws std::logic_error on a size
  /// mismatch or without a pending ask().
  void tell(std::span<const double> costs);
  bool done() const;

  const PbestEntry& best() const { return best_; }
  std::int64_t evaluations() const { return evaluations_; }
  std::int64_t iterations() const { return iteration_; }
  std::int64_t max_iterations() const { return max_iterations_; }
  const std::vector<double>& history() const { return history_; }
  const SwarmConfig& config() const { return config_; }
  /// Particles of group g (slots 0..K-1).
  std::span<const Particle> particles(std::size_t g) const { return groups_.at(g).particles; }
  const LocalPool& pool(std::size_t g) const { return groups_.at(g).pool; }

 private:
  struct Group {
    std::vector<Particle> particles;
    std::vector<Rng> rngs;  // one stream per particle, as one agent process each
    LocalPool pool;
    Rng swap_rng;
  };
  void end_iteration();
  bool step_particle(std::size_t g, std::size_t s);

  SwarmConfig config_;
  std::vector<Group> groups_;
  ElitePool elite_;
  PbestEntry best_;
  std::int64_t evaluations_ = 0;
  std::int64_t iteration_ = 0;  // iterations completed
  std::int64_t max_iterations_ = 0;
  bool initialised_ = false;
  std::size_t cursor_ = 0;                               // immediate mode: next flat index
  std::vector<std::pair<std::size_t, std::size_t>> pending_;  // (group, slot) of the last ask
  std::vector<double> history_;
};

/// Runs the engine to the end with `objective`.
RunResult run_swarm(const Objective& objective, const SwarmConfig& config, std::uint64_t seed);

}  // namespace gaitswarm::pso
