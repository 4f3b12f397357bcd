#include "gaitswarm/fitness/backend.hpp"

#include <algorithm>
#include <cmath>

#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/fitness/protocol.hpp"

namespace gaitswarm::fitness {

std::map<std::string, double> summarise(const std::vector<EpisodeResult>& trials) {
  std::map<std::string, double> m;
  if (trials.empty()) return m;
  const double n = static_cast<double>(trials.size());
  double x_f_min = 0, x_f_max = 0, rot = 0;
  bool any_xf = false;
  for (const auto& r : trials) {
    m["fitness"] += r.fitness / n;
    m["f_dis"] += r.terms.f_dis / n;
    m["f_zmp"] += r.terms.f_zmp / n;
    m["f_falling"] += r.terms.f_falling / n;
    m["f_shake"] += r.terms.f_shake / n;
    m["f_punish"] += r.terms.f_punish / n;
    m["f_reward"] += r.terms.f_reward / n;
    m["distance_m"] += r.distance / n;
    m["progress_m"] += r.progress / n;
    m["gait_switches"] += static_cast<double>(r.gait_switches) / n;
    m["time_s"] += r.time / n;
    m["speed_mps"] += r.speed / n;
    m["fell"] += (r.fell ? 1.0 : 0.0) / n;
    m["finished"] += (r.finished ? 1.0 : 0.0) / n;
    m["zmp_mean_ratio"] += r.zmp_mean_ratio / n;
    m["zmp_edge_share"] += r.zmp_edge_share / n;
    m["zmp_mean_margin_m"] += r.zmp_mean_margin / n;
    for (const double v : r.x_f) {
      x_f_min = any_xf ? std::min(x_f_min, v) : v;
      x_f_max = any_xf ? std::max(x_f_max, v) : v;
      any_xf = true;
    }
    for (std::size_t i = 0; i < r.switch_roll.size(); ++i)
      rot = std::max({rot, std::abs(r.switch_roll[i]), std::abs(r.switch_pitch[i])});
  }
  if (any_xf) {
    m["x_f_min_m"] = x_f_min;
    m["x_f_max_m"] = x_f_max;
  }
  m["switch_rotation_max_rad"] = rot;
  return m;
}

NaoFitnessBackend::NaoFitnessBackend(RunnerOptions options, walk_engine::WalkParameters base,
                                     std::vector<walk_engine::ParameterSpec> table)
    : runner_(std::move(options)), base_(base), table_(std::move(table)) {}

NaoEvaluation NaoFitnessBackend::evaluate(std::span<const double> x, std::uint64_t seed) {
  const std::vector<double> v(x.begin(), x.end());
  return evaluate(walk_engine::from_vector(base_, v, table_), seed);
}

NaoEvaluation NaoFitnessBackend::evaluate(const walk_engine::WalkParameters& params, std::uint64_t seed) {
  const FitnessConfig& cfg = runner_.options().fitness;
  EpisodeGoal goal;
  if (cfg.function == FitnessFunction::F2) {
    goal.kind = EpisodeGoal::Kind::Targets;
    goal.targets = cfg.targets;
    goal.time_limit = cfg.target.time_limit;
  } else {
    goal.kind = EpisodeGoal::Kind::Duration;
    goal.time_limit = cfg.episode.duration;
  }
  Rng seeds(seed);
  NaoEvaluation e;
  for (int i = 0; i < cfg.episode.trials; ++i) {
    EpisodeOutcome o = runner_.run(params, goal, cfg.episode.start, seeds.split());
    if (!o.ok()) {
      // A lost or stuck simulator: connect afresh on the next evaluation (it may be restarting).
      if (simulator_lost(o)) runner_.disconnect();
      throw EvaluationError(o.error->kind, o.error->message);
    }
    e.trials.push_back(std::move(*o.result));
  }
  e.metrics = summarise(e.trials);
  e.fitness = e.metrics["fitness"];
  return e;
}

}  // namespace gaitswarm::fitness
