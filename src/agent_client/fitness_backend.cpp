#include "gaitswarm/agent_client/fitness_backend.hpp"

#include <chrono>

#include "agent_client/nao_backend.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/pso/benchmark_functions.hpp"

namespace gaitswarm::agent_client {

namespace {

/// A benchmark function of gaitswarm::pso, optionally with an artificial CPU cost (busy loop,
/// like a simulator step would be) so that scaling over agents can be measured.
class FunctionBackend final : public FitnessBackend {
 public:
  FunctionBackend(const optim::ObjectiveConfig& o, double cost_ms)
      : f_(pso::parse_function_kind(o.function), static_cast<std::size_t>(o.dimension), o.rotated,
           o.rotation_seed),
        box_(f_.box()),
        init_box_(f_.init_box()),
        cost_(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double, std::milli>(cost_ms))) {}

  const pso::SearchBox& box() const override { return box_; }
  const pso::SearchBox& init_box() const override { return init_box_; }
  std::vector<std::string> parameter_names() const override { return problem::default_names(f_.dimension()); }
  Evaluation evaluate(std::span<const double> x, std::uint64_t) override {
    const auto start = std::chrono::steady_clock::now();
    Evaluation e;
    e.cost = f_(x);
    if (cost_.count() > 0) {
      volatile double sink = 0.0;
      while (std::chrono::steady_clock::now() - start < cost_) sink = sink + 1.0;
    }
    return e;
  }

 private:
  pso::BenchmarkFunction f_;
  pso::SearchBox box_, init_box_;
  std::chrono::nanoseconds cost_;
};

}  // namespace

std::unique_ptr<FitnessBackend> make_backend(const problem::TrainConfig& config, const SimulatorEndpoint& sim) {
  const auto& o = config.run.objective;
  if (o.is_gait()) {
    return make_nao_backend(config, sim);
  }
  try {
    return std::make_unique<FunctionBackend>(o, config.distributed.eval_cost_ms);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("objective: ") + e.what());
  }
}

std::optional<problem::Description> describe_problem(const problem::TrainConfig& config) noexcept {
  if (!config.run.objective.is_gait()) return problem::describe_benchmark(config);
  try {
    return describe_gait(config);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace gaitswarm::agent_client
