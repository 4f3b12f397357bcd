#include "gaitswarm/fitness/steering.hpp"

#include <cmath>
#include <numbers>

namespace gaitswarm::fitness {

namespace {
walk_engine::Pose2 pose2(const GroundPose& p) { return {p.x, p.y, p.yaw}; }
}  // namespace

double wrap_angle(double a) {
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

walk_engine::FollowerParams follower_params(const SteeringParams& p) {
  walk_engine::FollowerParams f;
  f.forward_speed = p.forward_speed;
  f.turn_gain = p.turn_gain;
  f.max_turn_rate = p.max_turn_rate;
  f.walk_angle = p.slow_angle;
  f.side_gain = p.side_gain;
  f.max_side_speed = p.max_side_speed;
  f.slow_radius = p.slow_radius;
  f.arrive_radius = p.arrive_radius;
  return f;
}

walk_engine::WalkRequest steer(const SteeringParams& p, const GroundPose& pose, const Eigen::Vector2d& target) {
  // A one-waypoint follower holds no state across calls that matters here: it is rebuilt each
  // cycle and the target switch is the TargetTask's (its arrival radius), not the follower's.
  walk_engine::WaypointFollower follower({walk_engine::Waypoint{target.x(), target.y(), std::nullopt}},
                                         follower_params(p));
  return follower.update(pose2(pose));
}

walk_engine::WalkRequest steer_line(const SteeringParams& p, const GroundPose& pose, const GroundPose& line) {
  const auto f = follower_params(p);
  return walk_engine::follow_line(pose2(pose), pose2(line), p.forward_speed, 1.0, f);
}

}  // namespace gaitswarm::fitness
