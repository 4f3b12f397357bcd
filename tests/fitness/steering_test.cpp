#include "gaitswarm/fitness/steering.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fitness/episode_detail.hpp"
#include "fitness/trace_reader.hpp"

namespace gaitswarm::fitness {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Steering, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.3), 0.3, 1e-12);
}

TEST(Steering, TargetAheadLeftBehind) {
  SteeringParams p;
  const auto ahead = steer(p, {0, 0, 0}, {5, 0});
  EXPECT_NEAR(ahead.forward, p.forward_speed, 1e-12);
  EXPECT_NEAR(ahead.turn, 0.0, 1e-12);
  EXPECT_NEAR(ahead.side, 0.0, 1e-12);
  const double a15 = 15 * kPi / 180;  // under slow_angle (20 deg): walk while turning
  const auto left = steer(p, {0, 0, 0}, {3 * std::cos(a15), 3 * std::sin(a15)});
  EXPECT_NEAR(left.turn, std::min(p.max_turn_rate, p.turn_gain * a15), 1e-12);
  EXPECT_NEAR(left.forward, p.forward_speed * std::cos(a15), 1e-12);
  EXPECT_DOUBLE_EQ(left.side, 0.0);  // far from the target: turn, no side steps
  const auto wide = steer(p, {0, 0, 0}, {1, 1});  // 45 deg left, over slow_angle: turn on the spot
  EXPECT_DOUBLE_EQ(wide.forward, 0.0);
  EXPECT_NEAR(wide.turn, std::min(p.max_turn_rate, p.turn_gain * kPi / 4), 1e-12);
  const auto near_left = steer(p, {0, 0, 0}, {0.3, 0.05});  // inside slow_radius: side steps
  EXPECT_GT(near_left.side, 0.0);
  EXPECT_LE(near_left.side, p.max_side_speed);
  EXPECT_LT(near_left.forward, p.forward_speed * std::cos(std::atan2(0.05, 0.3)));  // ramped down
  const auto there = steer(p, {1, 1, 0}, {1.01, 1.0});  // within arrive_radius: stand
  EXPECT_DOUBLE_EQ(there.forward, 0.0);
  EXPECT_DOUBLE_EQ(there.turn, 0.0);
  const auto behind = steer(p, {0, 0, kPi / 2}, {0, -3});  // robot faces +y, target at -y
  EXPECT_DOUBLE_EQ(behind.forward, 0.0);
  EXPECT_NEAR(std::abs(behind.turn), p.max_turn_rate, 1e-12);
}

TEST(Steering, LineFollowingSteersBackOntoTheLine) {
  SteeringParams p;
  const GroundPose line{0, 0, 0};
  const auto on = steer_line(p, {2, 0, 0}, line);
  EXPECT_NEAR(on.forward, p.forward_speed, 1e-12);
  EXPECT_NEAR(on.turn, 0.0, 1e-12);
  const auto left_of = steer_line(p, {2, 0.3, 0}, line);  // left of the line: turn right
  EXPECT_LT(left_of.turn, 0.0);
  EXPECT_DOUBLE_EQ(left_of.side, 0.0);
  const auto backwards = steer_line(p, {2, 0, kPi}, line);  // facing back: turn on the spot
  EXPECT_DOUBLE_EQ(backwards.forward, 0.0);
  EXPECT_NEAR(std::abs(backwards.turn), p.max_turn_rate, 1e-12);
}

TEST(EpisodeDetail, RecordedFrameGivesHeadPoseAndSensors) {
  const auto frames = testing::read_trace("head_sweep");
  // find a vision frame with the head turned
  for (const auto& f : frames) {
    double z = 0;
    const auto pose = detail::head_pose(f, &z);
    if (!pose || std::abs(f.angle(nao::Joint::HeadYaw)) < 0.1) continue;
    EXPECT_NEAR(pose->yaw, 0.0, 0.01);  // myorien minus neck yaw = the torso's beamed heading 0
    EXPECT_NEAR(pose->x, -3.0, 0.02);
    EXPECT_NEAR(z, 0.54, 0.02);
    return;
  }
  FAIL() << "no vision frame with the head turned";
}

TEST(EpisodeDetail, MeasuredShakeOffsetOfAStandingRobotIsTheComOffset) {
  const auto frames = testing::read_trace("stand_idle");
  const Eigen::Vector2d x = detail::measured_shake_offset(frames.back(), 0, Eigen::Vector3d::UnitZ());
  // zero pose: COM 0.0163 ahead of the torso centre, soles 0.025 ahead -> x_f = -0.0087 m
  EXPECT_NEAR(x.x(), 0.0163 - 0.025, 2e-3);
  EXPECT_NEAR(x.y(), 0.0, 1e-3);
}

}  // namespace
}  // namespace gaitswarm::fitness
