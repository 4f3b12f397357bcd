#pragma once
/// Footstep planner, Tao et al. 2021 Eq. (18): walk request -> next foothold, with the per-step
/// limits of the paper (lateral 0.04 m, turn 15 deg per step by default) and rate limits so that a
/// change of request never jumps (straight -> turn -> stop ramp over steps).
///
/// Plan frame: on the ground, x forward, y left, z up (the engine's odometry frame; the SimSpark
/// body frame x = right, y = forward is used only at the kinematics boundary).

#include <optional>

#include "gaitswarm/nao/kinematics.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::walk_engine {

/// A foot pose on the ground: sole centre (m) and yaw (rad), plan frame.
struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

/// `local` (given in the frame of `frame`) expressed in the plan frame, and the inverse.
Pose2 compose(const Pose2& frame, const Pose2& local);
Pose2 relative(const Pose2& frame, const Pose2& global);

struct Footstep {
  nao::Side side = nao::Side::Left;
  Pose2 pose;
};

/// Walk request in the body frame: forward (m/s), sideways (m/s, + = left), turn (rad/s, + = left).
struct WalkRequest {
  double forward = 0, side = 0, turn = 0;
  bool is_zero() const { return forward == 0 && side == 0 && turn == 0; }
};

/// Per-step command of Eq. (18): forward dx (m), lateral dy (m, + = left) and s_theta (rad).
struct StepCommand {
  double dx = 0, dy = 0, turn = 0;
};

class FootstepPlanner {
 public:
  explicit FootstepPlanner(const WalkParameters& params) : params_(params) {}

  /// The target per-step command of a request: speed x step period, clamped to step_length,
  /// max_side_step and turn_per_step.
  StepCommand target(const WalkRequest& request) const;

  /// Next foothold of the swing foot (the other side than `support`), Eq. (18):
  /// p_new = p_support + R(yaw_s + s_theta/2) [dx, sigma (step_width + max(0, sigma dy))], yaw_new =
  /// yaw_s + s_theta, where the foot on the outside of the turn opens (s_theta has the sign of
  /// the turn only when the swing foot is on that side; the other foot closes to parallel).
  /// The command moves toward target(request) by at most the max_*_change per step.
  /// Returns nullopt when the request is zero, the command has decayed to zero and the feet are
  /// parallel at step_width: the walk may stop with the swing foot where it is.
  std::optional<Footstep> next(const Footstep& support, const Footstep& swing_from, const WalkRequest& request);

  const StepCommand& command() const { return command_; }
  void reset() { command_ = {}; }
  /// New limits (step length, width, turn, change limits) for the following steps; the command
  /// so far is kept, so the step size still changes by at most the max_*_change per step.
  void set_parameters(const WalkParameters& params) { params_ = params; }

 private:
  WalkParameters params_;
  StepCommand command_;
};

}  // namespace gaitswarm::walk_engine
