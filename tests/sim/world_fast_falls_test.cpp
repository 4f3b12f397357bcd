// Fast mode hands falling robots to ODE's dWorldStep (WorldParams::fast_exact_falls).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "gaitswarm/sim/world.hpp"
#include "sim/world_test_util.hpp"

namespace gaitswarm::sim {
namespace {

using test::kDeg;
using test::lean_forward_command;
using test::standing_robot;

WorldParams fast_params(bool exact_falls = true) {
  WorldParams p = test::fast_params();
  p.fast_exact_falls = exact_falls;
  return p;
}

void lean_forward(World& w, int id, int cycles) {
  for (int k = 0; k < cycles; ++k) {
    lean_forward_command(w, id, k);
    w.step();
  }
}

double tilt_of(const World& w, int id) {
  return std::acos(std::clamp(w.torso_pose(id).linear()(2, 2), -1.0, 1.0));
}

TEST(WorldFastFalls, AStandingRobotIsSteppedByTheFastStepperOnly) {
  World w(fast_params());
  const int id = standing_robot(w);
  for (int i = 0; i < 200; ++i) {
    if (i % 5 == 0) w.set_joint_velocity(id, nao::Joint::HeadYaw, i % 10 == 0 ? 0.05 : -0.05);
    w.step();
  }
  EXPECT_EQ(w.exact_fall_steps(), 0);
}

TEST(WorldFastFalls, AFallIsSteppedExactlyFromThirtyDegreesAndEndsAsInExactMode) {
  World fast(fast_params()), exact;
  const int f = standing_robot(fast), e = standing_robot(exact);
  // Step by step: the hand-off starts with the first step after the tilt passed 30 deg.
  int first_exact = -1;
  for (int k = 0; k < 250; ++k) {
    const double tilt_before = tilt_of(fast, f);
    const long before = fast.exact_fall_steps();
    lean_forward_command(fast, f, k);
    fast.step();
    const bool was_exact = fast.exact_fall_steps() > before;
    if (was_exact && first_exact < 0) {
      first_exact = k;
      EXPECT_GT(tilt_before, 30.0 * kDeg);
    }
    if (first_exact < 0) {
      EXPECT_FALSE(was_exact) << "step " << k;
    }
  }
  lean_forward(exact, e, 250);
  ASSERT_GT(first_exact, 15);
  EXPECT_EQ(fast.exact_fall_steps(), 250 - first_exact);  // lying face down: it stays exact
  const auto sf = fast.sense(f), se = exact.sense(e);
  EXPECT_LT((sf.head.translation() - se.head.translation()).norm(), 0.01);
  EXPECT_NEAR(sf.head.translation().z(), 0.21, 0.02);
  EXPECT_TRUE(sf.resting);
}

TEST(WorldFastFalls, APlacedRobotGoesBackToTheFastStepper) {
  World w(fast_params());
  const int id = standing_robot(w);
  lean_forward(w, id, 150);
  ASSERT_GT(w.exact_fall_steps(), 0);
  for (int k = 0; k < 16; ++k) {  // ankles back to 0 while lying (15 cycles at -1 rad/s)
    const double v = k < 15 ? -1.0 : 0.0;
    w.set_joint_velocity(id, nao::Joint::LAnklePitch, v);
    w.set_joint_velocity(id, nao::Joint::RAnklePitch, v);
    w.step();
  }
  w.place_robot(id, {-3.0, 0.0, 0.4}, -90.0 * kDeg);
  const long at_place = w.exact_fall_steps();
  for (int i = 0; i < 100; ++i) {
    if (i % 5 == 0) w.set_joint_velocity(id, nao::Joint::HeadYaw, i % 10 == 0 ? 0.05 : -0.05);
    w.step();
  }
  EXPECT_EQ(w.exact_fall_steps(), at_place);
  EXPECT_NEAR(w.sense(id).head.translation().z(), 0.54, 0.01);  // standing again
}

TEST(WorldFastFalls, UprightForTheSetStepsHandsBackWithoutAPlacement) {
  // A robot leaning 1.7 deg on its ankles, with the hand-off at 0.5 deg: it is handed to
  // dWorldStep, counts as upright (within 20 deg) for 25 steps, goes back for one fast step, and
  // so on: 25 of every 26 steps exact.
  WorldParams p = fast_params();
  p.exact_fall_tilt = 0.5 * kDeg;
  p.fast_upright_tilt = 20 * kDeg;
  p.fast_upright_steps = 25;
  World w(p);
  const int id = standing_robot(w);
  for (int k = 0; k < 3; ++k) {
    w.set_joint_velocity(id, nao::Joint::LAnklePitch, 0.5);
    w.set_joint_velocity(id, nao::Joint::RAnklePitch, 0.5);
    w.step();
  }
  w.set_joint_velocity(id, nao::Joint::LAnklePitch, 0.0);
  w.set_joint_velocity(id, nao::Joint::RAnklePitch, 0.0);
  w.set_joint_velocity(id, nao::Joint::HeadYaw, 0.02);  // awake
  ASSERT_GT(tilt_of(w, id), 1.0 * kDeg);
  const long start = w.exact_fall_steps();
  for (int i = 0; i < 260; ++i) w.step();  // ten whole periods, whatever the phase
  EXPECT_EQ(w.exact_fall_steps() - start, 250);
  EXPECT_GT(tilt_of(w, id), 0.5 * kDeg);
  EXPECT_LT(tilt_of(w, id), 20.0 * kDeg);
}

TEST(WorldFastFalls, OffTheFastStepperStepsTheFallItself) {
  World w(fast_params(false));
  const int id = standing_robot(w);
  lean_forward(w, id, 250);
  EXPECT_EQ(w.exact_fall_steps(), 0);
  EXPECT_NEAR(w.sense(id).head.translation().z(), 0.21, 0.03);  // it still falls face down
}

}  // namespace
}  // namespace gaitswarm::sim
