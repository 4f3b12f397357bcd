#pragma once
/// Everything the report shows, read from a `gaitswarm train` run directory
/// (docs/architecture.md, "Run directory"). Works on unfinished runs: a missing file or a torn
/// line becomes a note, not an error.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gaitswarm/report/telemetry.hpp"

namespace gaitswarm::report {

/// One completed evaluation (one row of history.csv or one evaluated journal line).
struct Evaluation {
  double time = 0;  ///< s, Unix time the swap received the result
  int group = 0;
  std::string agent;  ///< agent's address as the swap saw it
  int particle = 0;
  std::uint64_t iteration = 0;
  double fitness = 0;  ///< the user's value (gait fitness is maximised, functions minimised)
  double cost = 0;     ///< minimised value (cost = -fitness for gait runs)
  std::vector<double> params;
};

/// A log file of the run (logs/<process>.log).
struct LogFile {
  std::string name;
  std::uintmax_t bytes = 0;
};

struct RunData {
  std::filesystem::path dir;
  std::optional<nlohmann::json> best;      ///< best.json
  std::optional<nlohmann::json> progress;  ///< progress.json
  std::optional<nlohmann::json> config;    ///< config.json
  std::vector<std::string> param_names;    ///< one per parameter, in position order
  std::vector<Evaluation> evaluations;     ///< in time order
  std::string evaluations_source;          ///< the file(s) the evaluations came from
  bool maximise = false;                   ///< fitness is maximised (gait runs)
  std::size_t exchanges = 0;               ///< lines of exchanges.jsonl
  std::optional<double> last_gbest_cost;   ///< gbest cost of the last exchange
  std::vector<LogFile> logs;
  std::optional<Telemetry> telemetry;      ///< walk_telemetry.csv
  std::vector<std::string> notes;          ///< what is missing or was skipped, in plain words

  /// Index into `evaluations` of the lowest cost, or nullopt when there is none.
  [[nodiscard]] std::optional<std::size_t> best_index() const;
  /// Wall time in seconds: best.json/progress.json elapsed_s, else the span of the evaluations.
  [[nodiscard]] std::optional<double> wall_time_s() const;
};

/// Reads a run directory. Throws InputError if `dir` is not a directory, holds none of the
/// files of a run, or a file is malformed beyond a torn end (invalid JSON in best.json, a
/// history.csv header without the expected columns).
RunData load_run(const std::filesystem::path& dir);

/// Reads evaluations from history.csv text (header `time,group,agent,particle,iteration,
/// fitness,cost,<parameter names...>`). Rows that do not parse are skipped and counted in
/// `skipped`; `names` receives the parameter names. Throws InputError for a bad header.
std::vector<Evaluation> parse_history(const std::string& text, std::vector<std::string>& names,
                                      std::size_t& skipped, bool& torn);

}  // namespace gaitswarm::report
