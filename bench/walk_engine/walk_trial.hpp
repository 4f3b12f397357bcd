#pragma once
/// One walk trial of the bench programs (walk_harness, physics_transfer): the walk engine
/// in-process against its own sim::World with the server's timing (the reply to frame k is
/// applied before the step producing frame k+2). The robot stands for `settle` s, then walks the
/// plan; the trial ends when it falls, has moved `distance`, walked `max_time` or finished its
/// waypoints. One trial loop for every bench program, so their numbers stay comparable.
///
///   std::mt19937 rng(seed);
///   bench::TrialParams trial;
///   trial.start = bench::noisy_start(rng, 0.05, 0.17);
///   const bench::TrialResult r = bench::run_trial(params, bench::WalkPlan{}, trial);
///   r.forward_speed();  // m/s along the start line
///
/// Run trials on one thread: sim::World is not thread-safe across instances (all ODE worlds share
/// ODE's process-wide default stepping threading; see physics_transfer.cpp).

#include <Eigen/Core>
#include <functional>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "gaitswarm/sim/world.hpp"
#include "gaitswarm/walk_engine/navigation.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"
#include "gaitswarm/walk_engine/walk_engine.hpp"

namespace gaitswarm::bench {

/// The engine's sensor input from the World's reading of one robot at `time` (s); torso_yaw is
/// the world yaw of the torso's forward axis (body y), rad.
walk_engine::SensorData to_sensors(const sim::RobotSense& r, double time);

/// One timed piece of an open-loop path.
struct Segment {
  char kind;     ///< 'f' forward, 's' side, 't' turn (WalkPlan::turn), 'r' turn back (-turn), 'w' wait
  double value;  ///< s
};

/// What the robot is asked to do once it has settled. Priority: waypoints, then steer, then
/// path, else the constant request (forward, side, turn).
struct WalkPlan {
  double forward = 1.0;  ///< requested forward speed, m/s (the planner clamps to step_length)
  double side = 0;       ///< requested sideways speed, m/s
  double turn = 0;       ///< requested turn rate, rad/s
  std::vector<Segment> path;                     ///< open loop, from the walk start
  std::vector<walk_engine::Waypoint> waypoints;  ///< relative to the walk start (start heading = +x)
  /// Straight walk: steer onto the start line (world +x) with follow_line().
  bool steer = true;
  /// Feed the sim's torso yaw to the HeadingEstimator every cycle (like myorien); otherwise only
  /// on the first cycle, then gyro yaw alone.
  bool absolute_yaw = false;
  /// Gait switch: at walk time switch_at (s) the engine blends to switch_params over
  /// switch_blend s (WalkEngine::set_parameters). None when switch_params is empty.
  std::optional<walk_engine::WalkParameters> switch_params;
  double switch_at = 0;
  double switch_blend = 0.5;
};

/// Torso start pose (World::place_robot).
struct StartPose {
  Eigen::Vector3d position{-10, 0, 0.40};  ///< m
  double yaw = -std::numbers::pi / 2;      ///< rad, -pi/2 = facing world +x
};

/// The harness's start noise, like beam noise: position uniform within +-noise_xy (m) of
/// (-10, 0), yaw within +-noise_yaw (rad) of facing +x. Draws three numbers from `rng`.
StartPose noisy_start(std::mt19937& rng, double noise_xy, double noise_yaw);

/// The world and the limits of one trial.
struct TrialParams {
  sim::PhysicsMode physics = sim::PhysicsMode::Exact;
  StartPose start;
  double distance = 15;     ///< stop once the torso is this far from the walk start, m
  double max_time = 60;     ///< stop after this walking time, s
  double settle = 1.0;      ///< standing time before the walk starts, s
  double fall_height = 0.25;  ///< fallen when the torso centre is below this height, m
};

/// Outcome of one trial; all measures of the torso from the walk start (t = settle) on.
struct TrialResult {
  double distance = 0;  ///< horizontal distance from the walk start, m
  double forward = 0;   ///< displacement along the start line (world +x), m
  double time = 0;      ///< walking time, s
  double yaw = 0;       ///< torso yaw at the end, rad
  double lateral = 0;   ///< world y displacement, m
  double turned = 0;    ///< torso yaw change since the walk start, unwrapped, rad
  double path = 0;      ///< length of the torso path sampled every 0.2 s, m
  bool fell = false;

  /// distance / time, m/s (0 before the walk starts).
  double speed() const { return time > 0 ? distance / time : 0; }
  /// forward / time, m/s: speed along the start heading.
  double forward_speed() const { return time > 0 ? forward / time : 0; }
};

/// One control cycle as an observer sees it (after the engine's update, before the stop test).
struct CycleView {
  int cycle;                            ///< 0, 1, ...
  double time;                          ///< world time, s
  const sim::RobotSense& sense;         ///< state after this cycle's step
  const walk_engine::WalkOutput& output;  ///< the engine's reply to it
  double yaw_est;                       ///< HeadingEstimator yaw, rad
  double yaw_true;                      ///< the sim's torso yaw, rad
  bool walking;                         ///< past the settle time
};
using CycleObserver = std::function<void(const CycleView&)>;

/// Runs one trial in a new World (physics per `trial`) with one robot of params.robot_type.
/// `observe` (optional) sees every cycle, e.g. for telemetry.
TrialResult run_trial(const walk_engine::WalkParameters& params, const WalkPlan& plan,
                      const TrialParams& trial, const CycleObserver& observe = {});

}  // namespace gaitswarm::bench
