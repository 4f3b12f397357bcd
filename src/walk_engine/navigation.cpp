#include "gaitswarm/walk_engine/navigation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "gaitswarm/walk_engine/clock.hpp"

namespace gaitswarm::walk_engine {

double wrap_angle(double a) { return std::remainder(a, 2 * std::numbers::pi); }

HeadingEstimator::HeadingEstimator(double absolute_gain) : gain_(absolute_gain) {
  if (!(gain_ >= 0 && gain_ <= 1)) throw std::invalid_argument("HeadingEstimator: absolute_gain must be in [0, 1]");
}

double HeadingEstimator::update(double time, double gyro_z, std::optional<double> absolute) {
  if (started_) {
    const double dt = std::clamp(elapsed_time(last_time_, time), 0.0, 0.1);
    yaw_ = wrap_angle(yaw_ + gyro_z * dt);
  }
  started_ = true;
  last_time_ = time;
  if (absolute) {
    yaw_ = have_absolute_ ? wrap_angle(yaw_ + gain_ * wrap_angle(*absolute - yaw_)) : wrap_angle(*absolute);
    have_absolute_ = true;
  }
  return yaw_;
}

void HeadingEstimator::reset(double yaw) {
  yaw_ = wrap_angle(yaw);
  started_ = false;
}

namespace {

void check(const FollowerParams& p) {
  if (p.forward_speed < 0 || p.turn_gain < 0 || p.max_turn_rate < 0 || p.walk_angle <= 0 || p.side_gain < 0 ||
      p.max_side_speed < 0 || p.slow_radius < 0 || p.arrive_radius <= 0 || p.heading_tolerance <= 0)
    throw std::invalid_argument("FollowerParams: gains, speeds and radii must be >= 0 (radii, angles > 0)");
}

double turn_rate(const FollowerParams& p, double error) {
  return std::clamp(p.turn_gain * error, -p.max_turn_rate, p.max_turn_rate);
}

}  // namespace

WaypointFollower::WaypointFollower(std::vector<Waypoint> path, FollowerParams params)
    : path_(std::move(path)), params_(params) {
  check(params_);
}

WalkRequest WaypointFollower::update(const Pose2& pose) {
  while (index_ < path_.size()) {
    const Waypoint& w = path_[index_];
    const double dx = w.x - pose.x, dy = w.y - pose.y;
    const double dist = std::hypot(dx, dy);
    if (!arrived_ && dist < params_.arrive_radius) arrived_ = true;
    if (arrived_) {
      if (!w.heading) {
        ++index_;
        arrived_ = false;
        continue;
      }
      const double err = wrap_angle(*w.heading - pose.yaw);
      if (std::abs(err) < params_.heading_tolerance) {
        ++index_;
        arrived_ = false;
        continue;
      }
      return {0, 0, turn_rate(params_, err)};
    }
    const double bearing = wrap_angle(std::atan2(dy, dx) - pose.yaw);
    WalkRequest r;
    r.turn = turn_rate(params_, bearing);
    const bool last = index_ + 1 == path_.size();
    // Slow down only for the last waypoint or one with a heading to turn to; pass through others.
    const double ramp = (last || w.heading) && params_.slow_radius > 0 ? std::min(1.0, dist / params_.slow_radius) : 1.0;
    if (std::abs(bearing) < params_.walk_angle) {
      r.forward = params_.forward_speed * std::cos(bearing) * std::max(ramp, 0.25);
      // Close to the target: remove the lateral error sideways rather than by turning.
      if (dist < params_.slow_radius) {
        const double lateral = dist * std::sin(bearing);
        r.side = std::clamp(params_.side_gain * lateral, -params_.max_side_speed, params_.max_side_speed);
        r.turn *= ramp;
      }
    }
    return r;
  }
  return {};
}

WalkRequest follow_line(const Pose2& pose, const Pose2& line, double forward_speed, double lookahead,
                        const FollowerParams& params) {
  const Pose2 rel = relative(line, pose);  // pose in the line's frame
  const Pose2 target = compose(line, Pose2{rel.x + lookahead, 0, 0});
  const double bearing = wrap_angle(std::atan2(target.y - pose.y, target.x - pose.x) - pose.yaw);
  WalkRequest r;
  r.turn = turn_rate(params, bearing);
  r.forward = std::abs(bearing) < params.walk_angle ? forward_speed * std::cos(bearing) : 0.0;
  return r;
}

}  // namespace gaitswarm::walk_engine
