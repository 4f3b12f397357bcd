#pragma once
/// The paper's test protocols (Tao et al. 2021, Tables 2 and 3) on top of the episode runner:
/// `straight` walks `distance` (15 m) along the start heading; `turn` walks to a target
/// `turn_distance` away at `angle` from the initial heading. Summaries per angle.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "gaitswarm/fitness/episode.hpp"

namespace gaitswarm::fitness {

enum class Protocol { Straight, Turn };

struct ProtocolParams {
  Protocol protocol = Protocol::Straight;
  int trials = 100;
  std::vector<double> angles{0.5236, 0.7854, 1.0472, 1.5708};  ///< rad (turn: 30, 45, 60, 90 deg)
  double distance = 15.0;        ///< m, straight
  double turn_distance = 15.0;   ///< m, start to the turn target
  double time_limit = 60.0;      ///< s per trial
  Eigen::Vector3d straight_start{-7.5, 0.0, 0.0};  ///< team frame x, y, heading rad
  Eigen::Vector3d turn_start{-7.5, -7.5, 0.0};
  std::uint64_t seed = 1;        ///< trial seeds are derived from it
};

/// The goal and start of one trial (angle ignored for straight).
EpisodeGoal protocol_goal(const ProtocolParams& p, double angle);
Eigen::Vector3d protocol_start(const ProtocolParams& p);

/// One trial's record.
struct TrialRecord {
  int index = 0;
  double angle = 0;  ///< rad (0 for straight)
  std::uint64_t seed = 0;
  EpisodeOutcome outcome;
};

/// ProtocolParams in the user's units: `angles_deg` in degrees (turn), `distance` the straight
/// distance and the turn target's distance, m.
ProtocolParams protocol_params(Protocol protocol, int trials, const std::vector<double>& angles_deg, double distance,
                               double time_limit, std::uint64_t seed);

/// The angles a protocol walks: {0} for straight, p.angles for turn.
std::vector<double> protocol_angles(const ProtocolParams& p);

/// The protocol's trials in order, angle by angle, p.trials each, outcome empty. Trial k's seed
/// is the k-th Rng(p.seed).split(): the same trial gets the same seed in eval, compare and
/// validate, whichever worker runs it.
std::vector<TrialRecord> protocol_trials(const ProtocolParams& p);

/// Walks one trial: rec.outcome from `walk` on `runner` at rec.angle with rec.seed.
void run_trial(EpisodeRunner& runner, const walk_engine::WalkParameters& walk, const ProtocolParams& p, TrialRecord& rec);

/// Whether an outcome means the simulator is gone (connection lost or timed out), so the
/// trials after it need a new one.
bool simulator_lost(const EpisodeOutcome& outcome);

/// Per-angle (or the single straight) summary.
struct ProtocolSummary {
  double angle = 0;
  int trials = 0;
  int errors = 0;        ///< trials with no result (reset failed, connection)
  int falls = 0;
  int finished = 0;      ///< reached the distance / target
  double mean_time_s = 0;    ///< over finished trials
  double mean_speed_mps = 0; ///< over finished trials
  std::optional<double> x_f_min, x_f_max;  ///< m, over all double-support starts
  double max_switch_rotation = 0;          ///< rad, max |roll| or |pitch| at support switches
  std::optional<double> min_zmp_margin;    ///< m
  double mean_zmp_margin = 0;              ///< m
};

std::vector<ProtocolSummary> summarise_trials(const ProtocolParams& p, const std::vector<TrialRecord>& records);

/// JSON report: protocol, trials, falls, mean_time_s, mean_speed_mps (straight) or per-angle
/// entries (turn), plus the stability measures.
nlohmann::json protocol_json(const ProtocolParams& p, const std::vector<ProtocolSummary>& s);
/// The summary as the text table `gaitswarm eval` prints: a title line, a header, one row per angle.
std::string protocol_table(const ProtocolParams& p, const std::vector<ProtocolSummary>& s);
/// CSV header and one line per trial.
std::string trial_csv_header();
std::string trial_csv_line(const TrialRecord& r);

}  // namespace gaitswarm::fitness
