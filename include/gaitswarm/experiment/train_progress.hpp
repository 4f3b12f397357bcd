#pragma once
/// The progress line of `gaitswarm train`: evaluations, best cost, rate and ETA from the
/// master's progress.json; a live line on a terminal (every second), log lines otherwise
/// (every 5 s).

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

namespace gaitswarm::experiment {

/// "12m05s" for 725 s; "?" for a negative or non-finite value.
std::string format_minutes(double seconds);

class TrainProgress {
 public:
  using Clock = std::chrono::steady_clock;
  explicit TrainProgress(std::filesystem::path progress_file);

  /// Shows the line when its period has passed (nothing before the first exchange).
  void poll();
  /// Ends a live line.
  void end();

  /// The line for `evaluations` of `budget` with `best_cost` (empty: none yet) at `now`; the
  /// rate counts from the first reading this object saw.
  std::string line(double evaluations, double budget, const std::string& best_cost, Clock::time_point now);

 private:
  std::filesystem::path file_;
  bool live_;
  Clock::time_point last_print_;
  // Rate over everything this process has seen (progress.json moves at exchanges only, so a
  // short window swings between 0 and bursts): first reading, then the latest.
  std::optional<std::pair<double, Clock::time_point>> first_evals_;
  double rate_ = 0;
};

}  // namespace gaitswarm::experiment
