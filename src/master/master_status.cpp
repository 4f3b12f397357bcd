// Master::status(): what the status page (StatusServer) shows.
#include <cmath>

#include "gaitswarm/master/master.hpp"

namespace gaitswarm::master {

using nlohmann::json;

namespace {
constexpr std::size_t kMaxCurvePoints = 1000;
}

json Master::status() const {
  const auto& run = opt_.config.run;
  const pso::Sense sense = run.objective.sense();
  const auto fitness = [sense](double cost) -> json {
    if (!std::isfinite(cost) || cost >= pso::kUnevaluated) return nullptr;
    return pso::from_cost(sense, cost);
  };
  const std::uint64_t evals = evaluations();
  const double elapsed = elapsed_s();
  const double here_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at_).count();
  const double rate = started_ && here_s > 0 ? static_cast<double>(evals - evaluations_at_start_) / here_s : 0.0;
  const auto budget = static_cast<std::uint64_t>(run.max_evaluations);
  json eta = nullptr;
  if (rate > 0 && evals < budget) eta = static_cast<double>(budget - evals) / rate;
  if (evals >= budget) eta = 0.0;

  std::string state = "waiting for swap groups";
  if (stopping_) {
    state = "stopped: " + *stopping_;
  } else if (started_) {
    state = "running";
  }
  json groups = json::array();
  for (std::size_t g = 0; g < swaps_.size(); ++g) {
    const auto& s = swaps_[g];
    const bool connected = s && s->ready();
    groups.push_back({{"group", g},
                      {"connected", connected},
                      {"address", connected ? json(s->peer().address) : json(nullptr)},
                      {"agents", opt_.config.agents_per_group()},
                      {"evaluations", group_evals_[g]},
                      {"lbest_fitness", fitness(group_lbest_cost_[g])}});
  }
  json curve = json::array();
  const std::size_t stride = curve_.size() / kMaxCurvePoints + 1;
  for (std::size_t i = 0; i < curve_.size(); ++i) {
    if (i % stride != 0 && i + 1 != curve_.size()) continue;  // thin evenly, keep the last point
    curve.push_back({curve_[i].first, fitness(curve_[i].second)});
  }
  return {{"run_id", run_id_},
          {"state", state},
          {"finished", stopping_.has_value()},
          {"algorithm", optim::to_string(run.algorithm)},
          {"objective", run.objective.function},
          {"maximise", sense == pso::Sense::maximise},
          {"evaluations", evals},
          {"max_evaluations", budget},
          {"evaluations_per_s", rate},
          {"eta_s", eta},
          {"elapsed_s", elapsed},
          {"exchanges", exchange_},
          {"best_fitness", fitness(best_.cost)},
          {"best_exchange", best_exchange_},
          {"agents_per_group", opt_.config.agents_per_group()},
          {"groups", groups},
          {"curve", curve}};
}

}  // namespace gaitswarm::master
