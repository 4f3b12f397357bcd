#pragma once
/// Episode runner (agent side): reset one NAO with trainer commands, check that the reset took,
/// walk a gait in sync mode and collect the measures of F1/F2 (docs/fitness.md, "Episodes").
///
/// Reset: the joints are first driven to the walk engine's stance (prepose_time), then
/// `(time 0)`, the ball parked, `(playMode PlayOn)` and `(agent (unum N) (team T) (move x y z yaw))`
/// with z from the legs' forward kinematics (feet drop_height above the ground). When the new
/// pose shows in mypos, a tiny head-yaw velocity pulse wakes a robot that the server froze in
/// place (fixtures README 6.4). After settle_time standing the reset is checked: not fallen,
/// both feet loaded, tilt and gyro small, head within reset_tolerance_xy of the commanded
/// position and torso heading (myorien - hj1) within reset_tolerance_yaw. A reset that fails
/// reset_attempts times is an error (ResetFailed), never a fitness.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gaitswarm/fitness/config.hpp"
#include "gaitswarm/fitness/terms.hpp"
#include "gaitswarm/simspark/connection.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::fitness {

/// What an episode is asked to do.
struct EpisodeGoal {
  enum class Kind {
    Duration,  ///< walk straight ahead for `time_limit` s (F1)
    Straight,  ///< walk until `distance` m covered along the start heading (Table 2)
    Targets,   ///< walk to `targets` in turn (F2, Table 3)
  };
  Kind kind = Kind::Duration;
  double time_limit = 10.0;              ///< s
  double distance = 15.0;                ///< m (Straight)
  std::vector<Eigen::Vector2d> targets;  ///< team frame, m (Targets); relative_targets: start frame
  bool relative_targets = true;          ///< targets given in the start pose's frame (x ahead, y left)
};

/// Everything measured in one episode.
struct EpisodeResult {
  std::uint64_t seed = 0;
  double fitness = 0;            ///< F1 or F2 of this episode
  FitnessTerms terms;
  GroundPose start;              ///< measured at the start of the walk (head position, torso heading)
  GroundPose end;
  double distance = 0;           ///< m, |end - start|
  double progress = 0;           ///< m along the start heading (Straight/Duration) or toward targets
  double time = 0;               ///< s walked (to the finish / arrival / fall / time limit)
  double speed = 0;              ///< m/s, distance (Straight: the finish distance) / time
  bool fell = false;
  std::optional<double> fall_time;  ///< s after the walk started
  bool finished = false;         ///< Straight: distance covered; Targets: all reached
  std::vector<double> arrival_times;  ///< s, per reached target
  std::vector<double> x_f;            ///< Eq. (25) measured at each double-support start, m
  std::vector<double> x_f_planned;    ///< the walk engine's planned x_f, m
  std::vector<double> switch_roll;    ///< torso roll at each support switch, rad
  std::vector<double> switch_pitch;   ///< torso pitch at each support switch, rad
  double zmp_mean_ratio = 0;          ///< mean normalised COP radius (0 centre, 1 edge)
  std::optional<double> zmp_min_margin;  ///< m, smallest COP margin to the polygon edge
  double zmp_mean_margin = 0;         ///< m
  double zmp_edge_share = 0;          ///< share of samples with margin < zmp.min_margin
  int cycles = 0;                     ///< walk cycles
  int reset_attempts = 0;             ///< resets needed (1 = first try)
  int non_finite_commands = 0;        ///< non-finite walk-engine velocities replaced by 0
  int gait_switches = 0;              ///< parameter-set switches (RunnerOptions::gait_switch)
};

/// Why an episode could not produce a result.
/// ServerProfile: the server lacks ground truth or sync mode (simspark/server_check.hpp); every
/// further episode on it would fail the same way, so callers stop instead of retrying.
enum class EpisodeErrorKind { ResetFailed, Connection, Timeout, Protocol, ServerProfile };

struct EpisodeError {
  EpisodeErrorKind kind = EpisodeErrorKind::Connection;
  std::string message;
};

/// The result, or the error.
struct EpisodeOutcome {
  std::optional<EpisodeResult> result;
  std::optional<EpisodeError> error;
  bool ok() const { return result.has_value(); }
};

/// Two parameter sets in one walk (layered learning): the episode walks with `straight` while
/// the steering asks for little turning and with the episode's own parameters (the turning set)
/// while it turns, switched by WalkEngine::set_parameters (no jump), so the transition is part of
/// what the episode measures.
struct GaitSwitch {
  walk_engine::WalkParameters straight;  ///< used while |turn request| <= turn_threshold
  double turn_threshold = 0.15;          ///< rad/s: above it the turning set; back below half of it
  double blend_s = 0.5;                  ///< s of blending at each switch
};

/// Connections and config of a runner.
struct RunnerOptions {
  simspark::ConnectionOptions agent;     ///< host, port, robot type, team; sync mode required
  simspark::TrainerOptions trainer;      ///< monitor port
  FitnessConfig fitness;
  std::optional<GaitSwitch> gait_switch;  ///< if set, episodes switch between the two sets
  /// connect() checks the server's first frames for ground truth and sync mode.
  bool check_server = true;
};

/// The options every client uses: `fitness`, one NAO of `robot_type` as team "gaitswarm" in sync
/// mode at host:agent_port, trainer at host:monitor_port, read deadline episode.frame_timeout.
RunnerOptions make_runner_options(const FitnessConfig& fitness, int robot_type, const std::string& host,
                                  int agent_port, int monitor_port);

/// Runs episodes on one connected NAO. Not thread-safe.
class EpisodeRunner {
 public:
  /// Does not connect yet. Throws std::invalid_argument on an invalid option (via Connection).
  explicit EpisodeRunner(RunnerOptions options);
  ~EpisodeRunner();
  EpisodeRunner(const EpisodeRunner&) = delete;
  EpisodeRunner& operator=(const EpisodeRunner&) = delete;

  /// Connects both ports (idempotent). Returns an error description or nullopt.
  std::optional<EpisodeError> connect();
  void disconnect();

  /// One episode: reset to `start` (team frame x, y, heading rad) plus the seeded jitter, then
  /// walk `params` toward `goal`. The fitness is F1 for Duration/Straight goals and F2 for Targets.
  EpisodeOutcome run(const walk_engine::WalkParameters& params, const EpisodeGoal& goal,
                     const Eigen::Vector3d& start, std::uint64_t seed);

  const RunnerOptions& options() const { return opt_; }

 private:
  struct State;
  RunnerOptions opt_;
  simspark::Connection agent_;
  simspark::TrainerConnection trainer_;
  bool connected_ = false;
};

}  // namespace gaitswarm::fitness
