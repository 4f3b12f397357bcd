#pragma once
// The walk engine's input from an in-process sim::World robot, as the walk tests drive it.
#include <deque>

#include "gaitswarm/nao/robot_model.hpp"
#include "gaitswarm/sim/world.hpp"
#include "gaitswarm/walk_engine/walk_engine.hpp"

namespace gaitswarm::test {

/// Joints, gyro, accelerometer and both feet of `sense` at time `t` (s).
inline walk_engine::SensorData sensor_data(const sim::RobotSense& sense, double t) {
  walk_engine::SensorData s;
  s.time = t;
  s.joints = sense.joint_angle;
  s.gyro = sense.gyro;
  s.acc = sense.acc;
  const auto& lf = sense.feet[static_cast<std::size_t>(sim::Foot::Left)];
  const auto& rf = sense.feet[static_cast<std::size_t>(sim::Foot::Right)];
  s.left_foot = {lf.touching, lf.centre, lf.force};
  s.right_foot = {rf.touching, rf.centre, rf.force};
  return s;
}

/// One world step with the joint velocities of the reply two frames back (as a server in sync
/// mode applies them): the oldest of `pending` once it holds two.
inline void step_replying_late(sim::World& world, int id, std::deque<walk_engine::JointArray>& pending) {
  if (pending.size() == 2) {
    for (const auto& ji : nao::joints())
      world.set_joint_velocity(id, ji.joint, pending.front()[static_cast<std::size_t>(nao::index(ji.joint))]);
    pending.pop_front();
  }
  world.step();
}

}  // namespace gaitswarm::test
