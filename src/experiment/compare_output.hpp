#pragma once
// The records and writers of `gaitswarm compare` (private to src/experiment): curves.csv, the
// mean-curve figure, best_<algorithm>.json, tables.md and summary.json.
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "gaitswarm/agent_client/fitness_backend.hpp"
#include "gaitswarm/experiment/compare_config.hpp"
#include "gaitswarm/fitness/protocol.hpp"
#include "gaitswarm/optim/optimizer.hpp"
#include "gaitswarm/pso/types.hpp"

namespace gaitswarm::experiment::detail {

/// One optimisation run's record.
struct RunRecord {
  optim::Algorithm algorithm{};
  std::uint64_t seed = 0;
  std::vector<std::pair<std::int64_t, double>> trace;  ///< (evaluations, best cost)
  optim::PbestEntry best;
  std::int64_t evaluations = 0;
  double wall_s = 0;
  bool complete = false;
  int failed_evaluations = 0;  ///< scored as failed_fitness (no result)
};

struct TestResults {
  std::vector<std::string> labels;  ///< in table order
  std::map<std::string, std::vector<fitness::ProtocolSummary>> straight, turn;
  std::map<std::string, nlohmann::json> straight_json, turn_json;
  fitness::ProtocolParams straight_params, turn_params;
};

/// Fixed-point text of `v` with `prec` decimals; "-" when not finite.
std::string fmt(double v, int prec);
inline pso::Sense sense_of(bool gait) { return gait ? pso::Sense::maximise : pso::Sense::minimise; }
inline double to_fitness(double cost, bool gait) { return pso::from_cost(sense_of(gait), cost); }

void write_curves(const std::filesystem::path& dir, const std::vector<RunRecord>& runs, bool gait);
/// Mean / min / max over seeds on a common grid, one gnuplot data block per algorithm; runs the
/// plot (report::run_gnuplot). Returns the algorithms plotted.
std::vector<std::string> write_plot(const std::filesystem::path& dir, const CompareConfig& cfg,
                                    const std::vector<RunRecord>& runs, bool gait);
/// best_<algorithm>.json: the best run over the seeds, in the shape of train's best.json.
void write_best(const std::filesystem::path& dir, const CompareConfig& cfg, const std::vector<RunRecord>& runs,
                const std::vector<std::string>& names, const agent_client::FitnessBackend& backend, bool gait);
void write_tables(const std::filesystem::path& dir, const CompareConfig& cfg, const std::vector<RunRecord>& runs,
                  const TestResults* t, bool gait, bool interrupted);
void write_summary(const std::filesystem::path& dir, const CompareConfig& cfg, const std::vector<RunRecord>& runs,
                   const TestResults* t, bool gait, bool interrupted, double wall_s, int failures);

}  // namespace gaitswarm::experiment::detail
