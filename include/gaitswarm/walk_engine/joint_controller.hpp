#pragma once
/// Joint control at the 0.02 s server cycle: joint targets -> velocity commands (rad/s).
///
/// Server timing (spec 2.2): a command sent in reply to the frame of step k acts during the step
/// producing frame k+2; during the step producing k+1 the previous command still acts. The
/// controller therefore predicts q(k+1) = q(k) + v_prev * dt and commands
///   v = gain * (target(k+2) - q(k+1)) / dt,
/// clamped to the joint's max speed, with targets clamped just inside the joint stops (the server
/// ignores commands for a joint sitting at a stop).

#include <array>

#include "gaitswarm/nao/robot_model.hpp"

namespace gaitswarm::walk_engine {

using JointArray = std::array<double, nao::kJointCount>;

class JointController {
 public:
  /// `robot_type` 0..4 (max speeds, which joints exist), `gain` in (0, 1]. Throws on bad values.
  JointController(int robot_type, double gain);

  /// Velocities for the targets at frame k+2 given the measured angles of frame k (rad).
  /// Joints the type lacks get 0.
  JointArray command(const JointArray& measured, const JointArray& target);
  /// Forget the previous command (after a reset/beam, when all joints were stopped).
  void reset() { last_.fill(0); }
  /// New gain in (0, 1] (a parameter switch); throws std::invalid_argument outside.
  void set_gain(double gain);
  const JointArray& last_command() const { return last_; }

 private:
  const nao::RobotType* type_;
  double gain_;
  JointArray last_{};
};

}  // namespace gaitswarm::walk_engine
