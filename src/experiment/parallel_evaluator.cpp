#include "gaitswarm/experiment/parallel_evaluator.hpp"

#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/fitness/backend.hpp"
#include "gaitswarm/experiment/own_simulator.hpp"
#include "gaitswarm/fitness/episode.hpp"

namespace gaitswarm::experiment {

struct ParallelEvaluator::Worker {
  int index = 0;
  std::unique_ptr<OwnSimulator> sim;
  std::unique_ptr<agent_client::FitnessBackend> backend;
};

ParallelEvaluator::ParallelEvaluator(const problem::TrainConfig& config, int workers, double failed_cost,
                                     const std::atomic<bool>& stop)
    : config_(config), stop_(stop), failed_cost_(failed_cost) {
  // Benchmark functions are microseconds each: threads would cost more than they save.
  const int n = config_.run.objective.is_gait() ? std::max(workers, 1) : 1;
  for (int i = 0; i < n; ++i) {
    auto w = std::make_unique<Worker>();
    w->index = i;
    rebuild(*w);
    workers_.push_back(std::move(w));
  }
}

ParallelEvaluator::~ParallelEvaluator() = default;

void ParallelEvaluator::rebuild(Worker& w) {
  w.backend.reset();  // disconnect before the simulator goes
  w.sim.reset();
  agent_client::SimulatorEndpoint ep;
  if (config_.run.objective.is_gait()) {
    w.sim = std::make_unique<OwnSimulator>(config_.simulator.physics);
    ep.port = w.sim->agent_port();
    ep.monitor_port = w.sim->monitor_port();
  }
  w.backend = agent_client::make_backend(config_, ep);
}

const agent_client::FitnessBackend& ParallelEvaluator::backend() const { return *workers_.front()->backend; }

void ParallelEvaluator::begin_run(std::uint64_t run_seed) {
  run_seed_ = run_seed;
  evaluations_ = 0;
  failed_evaluations_ = 0;
  trace_.clear();
  best_ = optim::PbestEntry{};
}

std::vector<double> ParallelEvaluator::evaluate(std::span<const optim::Point> batch) {
  auto log = logger("compare");
  const std::size_t n = batch.size();
  std::vector<double> costs(n, pso::kUnevaluated);
  std::atomic<std::size_t> next{0};
  std::atomic<int> failed{0};
  std::mutex err_mutex;
  std::exception_ptr fatal;

  auto work = [&](Worker& w) {
    while (!stop_) {
      const std::size_t k = next++;
      if (k >= n) return;
      const std::uint64_t seed = gaitswarm::derive_seed(run_seed_, static_cast<std::uint64_t>(evaluations_) + k);
      bool scored = false;
      for (int attempt = 0; attempt < 3 && !stop_ && !scored; ++attempt) {
        std::string why;
        bool parameters_suspect = false;
        try {
          costs[k] = w.backend->evaluate(batch[k], seed).cost;
          scored = true;
          break;
        } catch (const std::invalid_argument&) {
          std::lock_guard lock(err_mutex);
          fatal = std::current_exception();  // a wrong point is a bug, not bad luck
          return;
        } catch (const fitness::EvaluationError& e) {
          why = e.what();
          // A stance the robot cannot be reset into is (nearly always) the parameters' doing:
          // one more try on the same simulator, then the point is scored as failed.
          parameters_suspect = e.kind() == fitness::EpisodeErrorKind::ResetFailed;
        } catch (const std::exception& e) {
          why = e.what();
        }
        if (stop_) return;
        ++failures_;
        const auto index = evaluations_ + static_cast<std::int64_t>(k);
        if (attempt == 2 || (parameters_suspect && attempt == 1)) {
          log->warn("worker {}: evaluation {} failed {} times ({}); scored as the failed-evaluation cost {}", w.index, index,
                    attempt + 1, why, failed_cost_);
          costs[k] = failed_cost_;
          ++failed;
          break;
        }
        log->debug("worker {}: evaluation {} failed (attempt {}): {}", w.index, index, attempt + 1, why);
        if (parameters_suspect) continue;
        try {
          rebuild(w);  // a fresh simulator and backend
        } catch (const std::exception& e2) {
          std::lock_guard lock(err_mutex);
          fatal = std::make_exception_ptr(std::runtime_error(std::string("worker restart failed: ") + e2.what()));
          return;
        }
      }
    }
  };
  if (workers_.size() == 1) {
    work(*workers_.front());
  } else {
    std::vector<std::jthread> threads;
    for (auto& w : workers_) threads.emplace_back([&work, &w] { work(*w); });
  }
  if (stop_) throw CompareInterrupted();
  if (fatal) std::rethrow_exception(fatal);
  failed_evaluations_ += failed.load();

  for (std::size_t k = 0; k < n; ++k) {
    if (costs[k] < best_.cost) best_ = optim::PbestEntry{batch[k], costs[k], evaluations_ + static_cast<std::int64_t>(k)};
  }
  evaluations_ += static_cast<std::int64_t>(n);
  trace_.emplace_back(evaluations_, best_.cost);
  if (on_batch) on_batch(evaluations_, best_.cost);
  return costs;
}

}  // namespace gaitswarm::experiment
