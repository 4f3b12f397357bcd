#pragma once
// The parallel evaluation of `gaitswarm compare`: N workers, each with its own simulator
// (gait objectives: a `gaitswarm sim --training` child) and its own fitness backend instance.
// A batch is split across the workers; the seed of evaluation i of a run is
// derive_seed(run seed, i), whichever worker evaluates it, so a run's episode seeds are
// reproducible. The final test protocols run on the same kind of workers (protocol_jobs.hpp).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitswarm/agent_client/fitness_backend.hpp"
#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/optim/optimizer.hpp"

namespace gaitswarm::experiment {

/// Thrown out of evaluate() once `stop` is set (Ctrl-C).
struct CompareInterrupted : std::runtime_error {
  CompareInterrupted() : std::runtime_error("interrupted") {}
};

class ParallelEvaluator final : public optim::Evaluator {
 public:
  /// `config` names the objective (run.objective) and the physics (simulator.physics).
  /// Starts `workers` simulators (gait) and backends. An evaluation that fails (reset failed
  /// twice, or three times with a fresh simulator) is scored `failed_cost` (finite: CFO's masses
  /// need finite values) and counted. Throws ConfigError / runtime_error.
  ParallelEvaluator(const problem::TrainConfig& config, int workers, double failed_cost,
                    const std::atomic<bool>& stop);
  ~ParallelEvaluator() override;

  /// Starts a new run: evaluation indices restart at 0, seeds derive from `run_seed`.
  void begin_run(std::uint64_t run_seed);
  std::vector<double> evaluate(std::span<const optim::Point> batch) override;

  /// Called on the calling thread after each batch with (evaluations of this run, best cost).
  std::function<void(std::int64_t, double)> on_batch;

  const agent_client::FitnessBackend& backend() const;
  std::int64_t evaluations() const { return evaluations_; }
  /// (evaluations, best cost) after each completed batch of the current run.
  const std::vector<std::pair<std::int64_t, double>>& trace() const { return trace_; }
  const optim::PbestEntry& best() const { return best_; }
  /// Failed attempts over all runs; evaluations of the current run scored as failed.
  int failures() const { return failures_; }
  int failed_evaluations() const { return failed_evaluations_; }

 private:
  struct Worker;
  void rebuild(Worker& w);
  problem::TrainConfig config_;
  const std::atomic<bool>& stop_;
  double failed_cost_;
  int failed_evaluations_ = 0;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::uint64_t run_seed_ = 1;
  std::int64_t evaluations_ = 0;
  std::vector<std::pair<std::int64_t, double>> trace_;
  optim::PbestEntry best_;
  std::atomic<int> failures_{0};
};

}  // namespace gaitswarm::experiment
