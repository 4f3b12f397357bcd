#pragma once
/// Parameters of the fitness functions F1/F2 and of an episode (configs/fitness/f1.json, f2.json),
/// one struct with defaults, loaded with gaitswarm::ConfigReader (unknown keys rejected, every
/// bound checked). Every value is documented in docs/fitness.md. Angles are radians inside; the
/// files give them in degrees (keys ending in `_deg`).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/fitness/fall.hpp"
#include "gaitswarm/fitness/terms.hpp"

namespace gaitswarm::fitness {

/// Which evaluation function an episode computes.
enum class FitnessFunction { F1, F2 };

/// Go-to-target steering (F2 and the eval protocols): walk request from the bearing error.
struct SteeringParams {
  double forward_speed = 1.0;   ///< m/s requested when facing the target (the planner clamps it)
  double turn_gain = 2.0;       ///< 1/s: turn rate request per rad of bearing error
  double max_turn_rate = 1.5;   ///< rad/s: cap of the turn request (planner clamps to s_theta per step)
  double side_gain = 0.5;       ///< 1/s: sideways request per m of lateral error (small errors only)
  double max_side_speed = 0.2;  ///< m/s: cap of the side request (planner: 0.04 m per step)
  double slow_angle = 0.3491;   ///< rad (20 deg): turn on the spot (no forward request) while the bearing error exceeds this
  double slow_radius = 0.4;     ///< m: closer to a target, the forward request ramps down and side steps remove the lateral error
  double arrive_radius = 0.08;  ///< m: the follower stops requesting steps this close to a target
};

/// Reset and trial settings shared by F1 and F2.
struct EpisodeParams {
  Eigen::Vector3d start{-7.5, 0.0, 0.0};  ///< start pose in the team frame: x, y (m), heading (rad)
  double jitter_xy = 0.05;        ///< m: start position jitter, uniform in [-j, j] per axis (seeded)
  double jitter_yaw = 0.0873;     ///< rad (5 deg): start heading jitter, uniform in [-j, j]
  double duration = 10.0;         ///< s: walking time of an F1 episode (F2: targets.time_limit)
  double stop_hold = 0.0;         ///< s: an F1 episode's last stop_hold s request a stop (0: it walks to the end)
  double settle_time = 1.0;       ///< s: standing after the reset before the walk starts
  double prepose_time = 0.3;      ///< s: joints driven to the stance before the robot is moved
  int trials = 1;                 ///< trials averaged per evaluation (different seeds)
  int reset_attempts = 2;         ///< a reset failing this many times is an error, not a fitness
  double reset_tolerance_xy = 0.08;    ///< m: the head must be this close to the start (x, y)
  double reset_tolerance_yaw = 0.0524; ///< rad (3 deg): torso heading tolerance
  double still_gyro = 0.0873;     ///< rad/s (5 deg/s): "standing still" gyro bound
  double max_standing_tilt = 0.1745;   ///< rad (10 deg): "standing" tilt bound after settling
  double wake_velocity = 0.01;    ///< rad/s: tiny head-yaw velocity that wakes a frozen robot
  double drop_height = 0.005;     ///< m: torso centre placed this much above its standing height
  Eigen::Vector3d ball_park{14.0, 9.5, 0.042};  ///< m, world: ball kept out of the way
  double frame_timeout = 5.0;     ///< s: a sense frame not arriving within this is an error
  double tilt_gain = 0.05;        ///< TiltEstimator gain
  double tilt_acc_tolerance = 2.0;  ///< m/s^2, TiltEstimator accelerometer window
};

/// Complete fitness configuration.
struct FitnessConfig {
  FitnessFunction function = FitnessFunction::F1;
  // F1 (Eq. 27)
  double distance_weight = 1.0;               ///< a1 of Eq. (23)
  DistanceMode distance_mode = DistanceMode::Norm;
  ZmpParams zmp;
  ShakeParams shake;
  FallParams fall;
  // F2 (Eq. 28): targets relative to the start pose (x forward, y left), m
  std::vector<Eigen::Vector2d> targets{{2.5, 1.5}, {4.5, -0.5}};
  TargetParams target;
  SteeringParams steering;
  EpisodeParams episode;
};

/// Reads a fitness configuration (see configs/fitness/f1.json for the layout). Throws
/// ConfigError naming the file, key and allowed range; unknown keys throw.
FitnessConfig read_fitness_config(ConfigReader& reader);
FitnessConfig load_fitness_config(const std::filesystem::path& file);
/// The configuration as JSON (same layout; degrees for `_deg` keys); read(write(c)) == c.
nlohmann::json to_json(const FitnessConfig& c);

}  // namespace gaitswarm::fitness
