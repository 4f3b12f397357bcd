#include "gaitswarm/sim/world.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "sim/world_test_util.hpp"

namespace gaitswarm::sim {
namespace {

using test::fast_params;
using test::kDeg;
using test::lean_forward_command;
using test::standing_robot;

TEST(World, BadRobotTypeThrows) {
  World w;
  EXPECT_THROW(w.add_robot(5), std::out_of_range);
  EXPECT_THROW(w.add_robot(-1), std::out_of_range);
}

TEST(World, CreationPoseAndFreeFall) {
  World w;
  const int id = w.add_robot(0);
  const auto s0 = w.sense(id);
  EXPECT_NEAR(s0.torso.translation().z(), 1.5, 1e-6);
  EXPECT_NEAR(s0.torso.translation().y(), -1.0, 1e-6);
  EXPECT_NEAR(s0.head.translation().z(), 1.655, 1e-6);
  w.step();
  w.step();
  const auto s = w.sense(id);
  // Two semi-implicit Euler steps of free fall: z = 1.5 - 3 g dt^2.
  EXPECT_NEAR(s.torso.translation().z(), 1.5 - 3 * 9.81 * 0.02 * 0.02, 1e-4);
  EXPECT_NEAR(s.acc.norm(), 0.0, 0.05);  // free fall reads ~0
  for (double a : s.joint_angle) EXPECT_NEAR(a, 0.0, 1e-9);
  for (const auto& f : s.feet) EXPECT_FALSE(f.touching);
}

TEST(World, StandsAndFallsAsleep) {
  World w;
  const int id = standing_robot(w);
  const auto s = w.sense(id);
  ASSERT_TRUE(s.feet[0].touching);
  ASSERT_TRUE(s.feet[1].touching);
  EXPECT_NEAR(s.feet[0].force.z(), 22.59, 0.1);
  EXPECT_NEAR(s.feet[1].force.z(), 22.59, 0.1);
  EXPECT_NEAR(s.feet[0].force.z() + s.feet[1].force.z(), 4.6071 * 9.81, 0.05);
  EXPECT_NEAR(s.acc.z(), 9.81, 0.02);
  EXPECT_NEAR(s.head.translation().z(), 0.54, 0.005);
  EXPECT_TRUE(s.resting);
}

TEST(World, StaysStandingSixtySeconds) {
  World w;
  const int id = standing_robot(w);
  for (int i = 0; i < 3000; ++i) w.step();
  const auto s = w.sense(id);
  EXPECT_NEAR(s.head.translation().z(), 0.54, 0.005);
  EXPECT_NEAR(s.head.translation().x(), -3.0, 0.005);
  EXPECT_NEAR(s.feet[0].force.z(), 22.59, 0.1);
  EXPECT_NEAR(s.feet[1].force.z(), 22.59, 0.1);
  EXPECT_NEAR(s.acc.z(), 9.81, 0.02);
}

TEST(World, ForwardLeanFallsForwardAndLiesFaceDown) {
  // fall_forward script: both ankle pitches +1 rad/s for 15 cycles, then 0.
  World w;
  const int id = standing_robot(w);
  for (int k = 0; k < 250; ++k) {
    lean_forward_command(w, id, k);
    w.step();
  }
  const auto s = w.sense(id);
  EXPECT_NEAR(s.head.translation().x(), -2.42, 0.02);
  EXPECT_NEAR(s.head.translation().y(), 0.0, 0.02);
  EXPECT_NEAR(s.head.translation().z(), 0.21, 0.02);
  EXPECT_LT(s.acc.y(), -9.0);  // lying face down: gravity along the torso's -y (forward) axis
  EXPECT_TRUE(s.resting);
}

TEST(World, HingeSpeedIsClamped) {
  World w;
  const int id = standing_robot(w);
  w.set_joint_velocity(id, nao::Joint::HeadYaw, 100.0);
  w.step();
  w.step();
  const double a = w.sense(id).joint_angle[0];
  // Two steps at the 6.1395 rad/s limit (the motor needs part of the first step to accelerate).
  EXPECT_GT(a, 0.2);
  EXPECT_LT(a, 2 * 0.02 * 6.14 + 1e-3);
}

TEST(World, VelocityPersistsAndIsIgnoredAtAStop) {
  World w;
  const int id = standing_robot(w);
  w.set_joint_velocity(id, nao::Joint::HeadYaw, 1.0);
  for (int i = 0; i < 10; ++i) w.step();
  const double a10 = w.sense(id).joint_angle[0];
  for (int i = 0; i < 10; ++i) w.step();
  const double a20 = w.sense(id).joint_angle[0];
  EXPECT_NEAR(a20 - a10, 10 * 0.02 * 1.0, 0.01);  // keeps moving without new commands
  // Drive the neck yaw into its low stop (-120 deg): with stop bounce 1 it oscillates around the
  // stop. A command given while the angle is at/beyond the stop is ignored (spec 4.1 step 4), so
  // the old -6.14 rad/s stays in force; one given inside the range is taken.
  const double lo = -120.0 * kDeg;
  w.set_joint_velocity(id, nao::Joint::HeadYaw, -100.0);
  int guard = 0;
  while (w.sense(id).joint_angle[0] > lo && guard++ < 200) w.step();
  ASSERT_LE(w.sense(id).joint_angle[0], lo);
  w.set_joint_velocity(id, nao::Joint::HeadYaw, 1.0);  // ignored
  w.step();
  w.step();
  EXPECT_LT(w.sense(id).joint_angle[0], lo + 5 * kDeg);
  while (w.sense(id).joint_angle[0] <= lo && guard++ < 400) w.step();
  w.set_joint_velocity(id, nao::Joint::HeadYaw, 1.0);  // inside the range: taken
  for (int i = 0; i < 20; ++i) w.step();
  EXPECT_GT(w.sense(id).joint_angle[0], lo + 10 * kDeg);
}

/// An agent's position controller (v = 0.6 (target - angle) / cycle, like the walk engine's)
/// pushes a joint of the standing robot past a stop for a second, then asks for a target inside
/// the range. The joint must leave the stop: a command is taken as soon as the angle is strictly
/// inside the range. (Fast mode once pinned a loaded joint exactly onto its stop from outside, so
/// every later command was ignored: after a fall the robot kept a stuck ankle roll through every
/// following episode.)
void check_leaves_a_stop(PhysicsMode mode, nao::Joint joint, double beyond_deg, double stop_deg, double back_deg) {
  World w(WorldParams{.physics = mode});
  const int id = standing_robot(w);
  const auto k = static_cast<std::size_t>(nao::index(joint));
  auto drive = [&](double target_deg, int cycles) {
    for (int i = 0; i < cycles; ++i) {
      const double a = w.sense(id).joint_angle[k];
      w.set_joint_velocity(id, joint, 0.6 * (target_deg * kDeg - a) / 0.02);
      w.step();
    }
  };
  drive(beyond_deg, 50);
  EXPECT_NEAR(w.sense(id).joint_angle[k], stop_deg * kDeg, 6.0 * kDeg);  // on (or pushed past) the stop
  drive(back_deg, 50);
  EXPECT_NEAR(w.sense(id).joint_angle[k], back_deg * kDeg, 1.0 * kDeg);
}

TEST(World, PositionControlledJointLeavesItsStop) {
  check_leaves_a_stop(PhysicsMode::Exact, nao::Joint::HeadYaw, -130, -120, -90);
  check_leaves_a_stop(PhysicsMode::Exact, nao::Joint::LAnkleRoll, 40, 25, 0);
}
TEST(WorldFast, PositionControlledJointLeavesItsStop) {
  check_leaves_a_stop(PhysicsMode::Fast, nao::Joint::HeadYaw, -130, -120, -90);
  check_leaves_a_stop(PhysicsMode::Fast, nao::Joint::LAnkleRoll, 40, 25, 0);
}

TEST(World, RestingRobotMovedStaysFrozenUntilAJointMoves) {
  World w;
  const int id = standing_robot(w);
  ASSERT_TRUE(w.sense(id).resting);
  w.place_robot(id, {-3.0, 2.0, 0.4}, 45.0 * kDeg);
  for (int i = 0; i < 10; ++i) {
    w.set_joint_velocity(id, nao::Joint::HeadYaw, 0.0);  // zero velocities do not wake it
    w.step();
  }
  auto s = w.sense(id);
  EXPECT_TRUE(s.resting);
  EXPECT_NEAR(s.head.translation().z(), 0.555, 1e-3);  // hangs in the air
  EXPECT_FALSE(s.feet[0].touching);
  EXPECT_NEAR(s.acc.z(), 9.81, 0.02);
  const Eigen::Vector3d fwd = s.head.linear().col(1);
  EXPECT_NEAR(std::atan2(fwd.y(), fwd.x()), 135.0 * kDeg, 1e-6);
  w.set_joint_velocity(id, nao::Joint::HeadYaw, 0.01);
  for (int i = 0; i < 3; ++i) w.step();
  s = w.sense(id);
  EXPECT_FALSE(s.resting);
  EXPECT_LT(s.head.translation().z(), 0.55);  // falling
  EXPECT_LT(s.acc.norm(), 1.0);              // free fall
}

TEST(World, MovingRobotMovedDropsAtOnce) {
  World w;
  const int id = w.add_robot(0);
  for (int i = 0; i < 5; ++i) w.step();
  w.place_robot(id, {1.0, 1.0, 0.4}, 0.0);
  w.step();
  w.step();
  const auto s = w.sense(id);
  EXPECT_FALSE(s.resting);
  EXPECT_LT(s.torso.translation().z(), 0.4 - 0.005);
  EXPECT_NEAR(s.torso.translation().x(), 1.0, 1e-6);
}

TEST(World, TranslateKeepsOrientationAndBeamRunsAfterTheAccelerometer) {
  World a;
  World b;
  const int ia = a.add_robot(0);
  const int ib = b.add_robot(0);
  for (int i = 0; i < 4; ++i) {
    a.step();
    b.step();
  }
  a.place_robot(ia, {-3, 0, 0.4}, -90 * kDeg);
  b.place_robot(ib, {-3, 0, 0.4}, -90 * kDeg, World::PlaceTiming::AfterSensors);
  a.step();
  b.step();
  // Immediate: the accelerometer sees the velocity jump now; deferred (beam): one step later.
  EXPECT_GT(a.sense(ia).acc.z(), 25.0);
  EXPECT_LT(std::abs(b.sense(ib).acc.z()), 0.5);
  b.step();
  EXPECT_GT(b.sense(ib).acc.z(), 25.0);
  EXPECT_NEAR(a.sense(ia).torso.translation().x(), -3.0, 1e-9);
  b.translate_robot(ib, {0, 0, 2.0});
  const auto s = b.sense(ib);
  EXPECT_NEAR(s.torso.translation().z(), 2.0, 1e-12);
  EXPECT_NEAR(s.torso.linear().col(1).x(), 1.0, 1e-9);  // still facing +x
}

TEST(World, BodyPosesAndRemoval) {
  World w;
  const int id = w.add_robot(4);
  const auto poses = w.body_poses(id);
  EXPECT_EQ(poses.size(), 25u);
  EXPECT_EQ(poses.front().name, "torso");
  EXPECT_EQ(poses.back().name, "ltoe");
  EXPECT_TRUE(w.has_robot(id));
  EXPECT_EQ(w.robot_type(id), 4);
  w.remove_robot(id);
  EXPECT_FALSE(w.has_robot(id));
  w.remove_robot(id);  // unknown ids are ignored
  w.step();
  EXPECT_EQ(w.body_poses(w.add_robot(0)).size(), 23u);
}

TEST(World, TotalMassAndStandingHeightsPerType) {
  const double expected_z[] = {0.54, 0.58, 0.54, 0.59, 0.54};  // fixtures: standing mypos z per type
  for (int type = 0; type < 5; ++type) {
    World w;
    const int id = standing_robot(w, type);
    for (int i = 0; i < 100; ++i) w.step();
    const auto s = w.sense(id);
    double fz = 0;
    for (const auto& f : s.feet) fz += f.touching ? f.force.z() : 0.0;
    EXPECT_NEAR(fz, 4.6071 * 9.81, 0.1) << "type " << type;
    EXPECT_NEAR(s.head.translation().z(), expected_z[type], 0.006) << "type " << type;
  }
}

TEST(WorldFast, StaysStandingSixtySeconds) {
  World w(fast_params());
  const int id = standing_robot(w);
  ASSERT_TRUE(w.sense(id).resting);  // auto-disable as in Exact mode
  w.set_joint_velocity(id, nao::Joint::HeadYaw, 0.0);
  for (int i = 0; i < 3000; ++i) {
    // keep it awake: the whole minute is stepped by the joint-space solver
    if (i % 5 == 0) w.set_joint_velocity(id, nao::Joint::HeadYaw, i % 10 == 0 ? 0.05 : -0.05);
    w.step();
  }
  const auto s = w.sense(id);
  EXPECT_FALSE(s.resting);
  EXPECT_NEAR(s.head.translation().z(), 0.54, 0.005);
  EXPECT_NEAR(s.head.translation().x(), -3.0, 0.005);
  EXPECT_NEAR(s.feet[0].force.z() + s.feet[1].force.z(), 4.6071 * 9.81, 1.0);
  EXPECT_NEAR(s.feet[0].force.z(), 22.59, 2.0);
  EXPECT_NEAR(s.acc.z(), 9.81, 0.2);
}

TEST(WorldFast, ForwardLeanFallsForwardAndLiesFaceDown) {
  World w(fast_params());
  const int id = standing_robot(w);
  for (int k = 0; k < 250; ++k) {
    lean_forward_command(w, id, k);
    w.step();
  }
  const auto s = w.sense(id);
  EXPECT_NEAR(s.head.translation().x(), -2.42, 0.03);
  EXPECT_NEAR(s.head.translation().z(), 0.21, 0.03);
  EXPECT_LT(s.acc.y(), -9.0);
  EXPECT_TRUE(s.resting);
}

TEST(WorldFast, RestingRobotMovedStaysFrozenUntilAJointMoves) {
  World w(fast_params());
  const int id = standing_robot(w);
  ASSERT_TRUE(w.sense(id).resting);
  w.place_robot(id, {-3.0, 2.0, 0.4}, 45.0 * kDeg);
  for (int i = 0; i < 10; ++i) w.step();
  EXPECT_TRUE(w.sense(id).resting);
  EXPECT_NEAR(w.sense(id).head.translation().z(), 0.555, 1e-3);
  w.set_joint_velocity(id, nao::Joint::HeadYaw, 0.01);
  for (int i = 0; i < 3; ++i) w.step();
  const auto s = w.sense(id);
  EXPECT_FALSE(s.resting);
  EXPECT_LT(s.head.translation().z(), 0.55);
  EXPECT_LT(s.acc.norm(), 1.0);
}

TEST(WorldFast, BallKickedAtTheFeetJoinsTheRobotsIsland) {
  // Robot and ball in contact form one island (two trees, one LCP): the ball bounces off the
  // foot and the robot stays up.
  World w(fast_params());
  const int id = standing_robot(w);
  const Eigen::Vector3d foot = w.body_poses(id)[16].pose.translation();  // rfoot
  w.set_ball({foot.x() - 0.3, foot.y(), 0.042}, {3.0, 0.0, 0.0});
  double min_x_speed = 1e9;
  Eigen::Vector3d last = w.ball_position();
  for (int i = 0; i < 50; ++i) {
    w.step();
    const Eigen::Vector3d p = w.ball_position();
    min_x_speed = std::min(min_x_speed, (p.x() - last.x()) / 0.02);
    last = p;
    ASSERT_TRUE(p.allFinite());
  }
  EXPECT_LT(min_x_speed, 0.0);  // came back
  EXPECT_GT(w.sense(id).head.translation().z(), 0.5);
}

// A diverged state (here: a non-finite position, as an unstable step under absurd joint
// commands leaves) must not reach ODE's collision pass, which aborts the process on it: the
// guard puts the robot back upright at its last finite position, in both physics modes.
void check_divergence_guard(PhysicsMode mode) {
  World w(WorldParams{.physics = mode});
  const int id = standing_robot(w);
  EXPECT_EQ(w.divergence_resets(), 0);
  w.translate_robot(id, {std::nan(""), 0.0, 0.4});
  w.step();
  EXPECT_EQ(w.divergence_resets(), 1);
  for (int i = 0; i < 100; ++i) w.step();
  const auto s = w.sense(id);
  EXPECT_NEAR(s.torso.translation().x(), -3.0, 0.05);
  EXPECT_NEAR(s.torso.translation().y(), 0.0, 0.05);
  EXPECT_GT(s.torso.translation().z(), 0.3);  // standing on its feet again
  for (double a : s.joint_angle) EXPECT_TRUE(std::isfinite(a));
  EXPECT_TRUE(s.gyro.allFinite());
  EXPECT_EQ(w.divergence_resets(), 1);

  // the same for an absurd velocity
  w.set_joint_velocity(id, nao::Joint::LKneePitch, 1e9);
  for (int i = 0; i < 50; ++i) w.step();
  EXPECT_TRUE(w.sense(id).torso.translation().allFinite());
}

TEST(World, DivergenceGuardExact) { check_divergence_guard(PhysicsMode::Exact); }
TEST(World, DivergenceGuardFast) { check_divergence_guard(PhysicsMode::Fast); }

// The hinge angles are read from ODE once per state (a step or a placement moves the bodies) and
// shared by the effectors, the fast stepper and the perceptors; a stale copy would show up here:
// a rigid move keeps them, the divergence guard's reset to the zero pose clears them at once, and
// a joint driven across a step moves by its commanded rate.
void check_angles_follow_the_state(PhysicsMode mode) {
  World w(WorldParams{.physics = mode});
  const int id = standing_robot(w);
  const auto arm = static_cast<std::size_t>(nao::index(nao::Joint::LShoulderPitch));
  w.set_joint_velocity(id, nao::Joint::LShoulderPitch, -2.0);
  for (int i = 0; i < 20; ++i) w.step();
  const double raised = w.sense(id).joint_angle[arm];
  EXPECT_LT(raised, -0.5);
  w.translate_robot(id, {-2.0, 1.0, 0.5});
  EXPECT_NEAR(w.sense(id).joint_angle[arm], raised, 1e-9);
  w.set_joint_velocity(id, nao::Joint::LShoulderPitch, 1.0);
  w.step();
  EXPECT_NEAR(w.sense(id).joint_angle[arm], raised + 0.02, 0.01);
  w.set_joint_velocity(id, nao::Joint::LShoulderPitch, 0.0);
  w.translate_robot(id, {std::nan(""), 0.0, 0.4});
  w.step();  // guard: back to the zero pose before this step
  EXPECT_EQ(w.divergence_resets(), 1);
  EXPECT_NEAR(w.sense(id).joint_angle[arm], 0.0, 0.02);
}

TEST(World, SensedAnglesFollowTheStateExact) { check_angles_follow_the_state(PhysicsMode::Exact); }
TEST(World, SensedAnglesFollowTheStateFast) { check_angles_follow_the_state(PhysicsMode::Fast); }

// A robot's physics does not depend on the worlds and robots that were stepped before in the
// process (the fast stepper keeps per-thread scratch between steps): the same script in a fresh
// world gives bit-identical poses whatever ran before it.
std::vector<double> scripted_poses(PhysicsMode mode) {
  World w(WorldParams{.physics = mode});
  const int id = standing_robot(w);
  std::vector<double> out;
  for (int k = 0; k < 100; ++k) {
    w.set_joint_velocity(id, nao::Joint::LKneePitch, k < 50 ? -0.5 : 0.5);
    w.set_joint_velocity(id, nao::Joint::RShoulderPitch, 1.0);
    w.step();
    for (const auto& b : w.body_poses(id))
      for (int i = 0; i < 3; ++i) out.push_back(b.pose.translation()[i]);
  }
  return out;
}

TEST(World, SameScriptSamePosesWhateverRanBefore) {
  for (const PhysicsMode mode : {PhysicsMode::Fast, PhysicsMode::Exact}) {
    const auto first = scripted_poses(mode);
    {
      World other(WorldParams{.physics = mode});  // a different robot history in between
      const int a = standing_robot(other, 2);
      const int b = other.add_robot(0);
      other.set_joint_velocity(a, nao::Joint::LHipPitch, 1.0);
      for (int i = 0; i < 30; ++i) other.step();
      other.remove_robot(b);
      for (int i = 0; i < 5; ++i) other.step();
    }
    const auto second = scripted_poses(mode);
    ASSERT_EQ(second.size(), first.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < first.size(); ++i) differ += first[i] != second[i];
    EXPECT_EQ(differ, 0u) << (mode == PhysicsMode::Fast ? "fast" : "exact") << ": " << differ << " of "
                          << first.size() << " coordinates differ";
  }
}

}  // namespace
}  // namespace gaitswarm::sim
