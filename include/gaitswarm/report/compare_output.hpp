#pragma once
/// The files of `gaitswarm compare` (experiment::run_compare) from plain records: curves.csv,
/// the mean curves and their figure (curves_mean.csv, curves_mean.dat, compare_fitness.gp/.png),
/// best_<algorithm>.json, tables.md and summary.json. Costs are minimised; fitness values are
/// written in the objective's own sense (a gait's fitness maximised, pso::from_cost).
///
///   report::CompareSetup s{.source = "compare.json", .algorithms = {"pclpso", "cmaes"}, ...};
///   report::write_compare_curves(dir, s, runs);
///   report::write_compare_tables(dir, s, runs, nullptr, /*interrupted=*/false);

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitswarm/pso/types.hpp"

namespace gaitswarm::report {

/// What the comparison is: the tables' and the figure's headings.
struct CompareSetup {
  std::string source;                   ///< the config file (tables.md names its file name)
  nlohmann::json raw;                   ///< the config as read (summary.json "config")
  std::vector<std::string> algorithms;  ///< in table order
  std::size_t seeds = 0;                ///< runs per algorithm
  std::int64_t max_evaluations = 0;     ///< budget per run
  int population = 0;
  std::string function;                 ///< objective.function
  std::string fitness;                  ///< gait: the fitness named in the figure's title
  bool gait = false;                    ///< a maximised gait fitness, else a benchmark cost
  pso::Sense sense() const { return gait ? pso::Sense::maximise : pso::Sense::minimise; }
};

/// One optimisation run's record.
struct CompareRun {
  std::string algorithm;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::int64_t, double>> trace;  ///< (evaluations, best cost)
  pso::PbestEntry best;
  std::int64_t evaluations = 0;
  double wall_s = 0;
  bool complete = false;
  int failed_evaluations = 0;  ///< scored as the failed fitness (no result)
};

/// A walk's test protocol summary, one row per angle (one row for the straight protocol).
struct ProtocolRow {
  int trials = 0, errors = 0, falls = 0, finished = 0;
  double mean_time_s = 0, mean_speed_mps = 0;  ///< over finished trials
  std::optional<double> x_f_min, x_f_max;      ///< m
};

/// How a test protocol was run (the tables' headings).
struct ProtocolSetup {
  double distance = 0;         ///< m: the straight distance, or the turn's target distance
  int trials = 0;              ///< per angle
  std::uint64_t seed = 0;      ///< of the trial seeds
  std::vector<double> angles;  ///< rad; the turn protocol's
};

/// The test protocols on each algorithm's best walk (and the base walk).
struct CompareTests {
  std::vector<std::string> labels;  ///< in table order
  std::map<std::string, std::vector<ProtocolRow>> straight, turn;
  std::map<std::string, nlohmann::json> straight_json, turn_json;  ///< summary.json "protocols"
  ProtocolSetup straight_setup, turn_setup;
};

/// Fixed-point text of `v` with `prec` decimals; "-" when not finite.
std::string fixed(double v, int prec);

/// curves.csv: every run's best-so-far fitness after each batch, round-trip precision.
void write_compare_curves(const std::filesystem::path& dir, const CompareSetup& setup, const std::vector<CompareRun>& runs);
/// Mean / min / max over seeds on a common grid, one gnuplot data block per algorithm; runs the
/// plot (run_gnuplot; a failure is logged, the data stays). Returns the algorithms plotted.
std::vector<std::string> write_compare_plot(const std::filesystem::path& dir, const CompareSetup& setup,
                                            const std::vector<CompareRun>& runs);
/// best_<algorithm>.json: the best run over the seeds, in the shape of train's best.json;
/// `run_config(algorithm, seed)` is its "config", `describe(position)` its "describe" (if not null).
void write_compare_best(const std::filesystem::path& dir, const CompareSetup& setup, const std::vector<CompareRun>& runs,
                        const std::vector<std::string>& names,
                        const std::function<nlohmann::json(const std::string&, std::uint64_t)>& run_config,
                        const std::function<nlohmann::json(const std::vector<double>&)>& describe);
/// best_so_far/<algorithm>_seed<S>_e<N>.json: the best walk of a gait run after an improvement,
/// N the evaluations so far, with the wall time and the fitness; `describe` (if not null) is its
/// "describe", so that eval and walk read it on the run's base like best_<algorithm>.json.
void write_compare_best_so_far(const std::filesystem::path& dir, const std::string& algorithm, std::uint64_t seed,
                               std::int64_t evaluations, double elapsed_s, const pso::PbestEntry& best,
                               const std::vector<std::string>& names, const nlohmann::json& describe);
/// tables.md: the optimisation table, and with `tests` Tables 2 and 3 beside the paper's figures.
void write_compare_tables(const std::filesystem::path& dir, const CompareSetup& setup, const std::vector<CompareRun>& runs,
                          const CompareTests* tests, bool interrupted);
/// summary.json: the config, every run, per-algorithm statistics and the protocols' JSON.
void write_compare_summary(const std::filesystem::path& dir, const CompareSetup& setup, const std::vector<CompareRun>& runs,
                           const CompareTests* tests, bool interrupted, double elapsed_s, int failures);

}  // namespace gaitswarm::report
