#pragma once
/// Joint control at the 0.02 s server cycle: joint targets -> velocity commands (rad/s).
///
/// Server timing (spec 2.2): a command sent in reply to the frame of step k acts during the step
/// producing frame k+2; during the step producing k+1 the previous command still acts. The
/// controller therefore predicts q(k+1) = q(k) + v_prev * dt and commands
///   v = gain * (target(k+2) - q(k+1)) / dt,
/// clamped to the joint's max speed, with targets clamped just inside the joint stops (the server
/// ignores commands for a joint sitting at a stop).
///
/// Velocity feed-forward (`feedforward` f in [0, 1]): the planned motion of the target between the
/// previous call's target (for frame k+1) and this one (for k+2) is commanded directly and the
/// feedback acts on the error left at k+1:
///   v = f (target(k+2) - target(k+1)) / dt + gain (r - q(k+1)) / dt,  r = target(k+2) - f (target(k+2) - target(k+1)).
/// f = 0 is the proportional law above; with f = 1 a target moving at constant rate w is tracked
/// with no steady lag, against (1 - gain) / gain * w * dt for f = 0 (tests/walk_engine).

#include <array>

#include "gaitswarm/nao/robot_model.hpp"

namespace gaitswarm::walk_engine {

using JointArray = std::array<double, nao::kJointCount>;

class JointController {
 public:
  /// `robot_type` 0..4 (max speeds, which joints exist), `gain` in (0, 1]. Throws on bad values.
  JointController(int robot_type, double gain, double feedforward = 0.0);

  /// Velocities for the targets at frame k+2 given the measured angles of frame k (rad).
  /// Joints the type lacks get 0.
  JointArray command(const JointArray& measured, const JointArray& target);
  /// Forget the previous command and target (after a reset/beam, when all joints were stopped).
  void reset() {
    last_.fill(0);
    has_goal_ = false;
  }
  /// New gain in (0, 1] (a parameter switch); throws std::invalid_argument outside.
  void set_gain(double gain);
  /// New feed-forward fraction in [0, 1]; throws std::invalid_argument outside.
  void set_feedforward(double feedforward);
  const JointArray& last_command() const { return last_; }

 private:
  const nao::RobotType* type_;
  double gain_;
  double feedforward_ = 0.0;
  JointArray last_{};
  JointArray last_goal_{};  ///< the previous call's clamped targets (frame k+1 now)
  bool has_goal_ = false;
};

}  // namespace gaitswarm::walk_engine
