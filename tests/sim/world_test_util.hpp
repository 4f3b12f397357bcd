#pragma once
// Helpers for driving sim::World directly in tests.

#include <numbers>

#include "gaitswarm/sim/world.hpp"

namespace gaitswarm::sim::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline WorldParams fast_params() {
  WorldParams p;
  p.physics = PhysicsMode::Fast;
  return p;
}

/// A NAO of `type` beamed to (-3, 0) at rest on the ground, as the fixtures' start-up sequence.
inline int standing_robot(World& w, int type = 0) {
  const int id = w.add_robot(type);
  w.step();
  w.step();
  w.place_robot(id, {-3.0, 0.0, 0.4}, -90.0 * kDeg);
  for (int i = 0; i < 60; ++i) w.step();
  return id;
}

/// Cycle k of the fixtures' fall_forward script: both ankle pitches +1 rad/s for 15 cycles, then 0.
inline void lean_forward_command(World& w, int id, int k) {
  if (k > 15) return;
  const double v = k < 15 ? 1.0 : 0.0;
  w.set_joint_velocity(id, nao::Joint::LAnklePitch, v);
  w.set_joint_velocity(id, nao::Joint::RAnklePitch, v);
}

}  // namespace gaitswarm::sim::test
