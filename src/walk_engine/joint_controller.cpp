#include "gaitswarm/walk_engine/joint_controller.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace gaitswarm::walk_engine {

namespace {
constexpr double kMargin = 0.5 * std::numbers::pi / 180;  // stay 0.5 deg inside the stops
}

JointController::JointController(int robot_type, double gain, double feedforward)
    : type_(&nao::robot_type(robot_type)), gain_(gain) {
  if (!(gain > 0 && gain <= 1)) throw std::invalid_argument("joint controller gain must be in (0, 1]");
  set_feedforward(feedforward);
}

void JointController::set_feedforward(double feedforward) {
  if (!(feedforward >= 0 && feedforward <= 1))
    throw std::invalid_argument("joint controller feed-forward must be in [0, 1]");
  feedforward_ = feedforward;
}

void JointController::set_gain(double gain) {
  if (!(gain > 0 && gain <= 1)) throw std::invalid_argument("joint controller gain must be in (0, 1]");
  gain_ = gain;
}

JointArray JointController::command(const JointArray& measured, const JointArray& target) {
  JointArray v{};
  constexpr double deg = std::numbers::pi / 180;
  for (const auto& ji : nao::joints()) {
    const auto i = static_cast<std::size_t>(nao::index(ji.joint));
    if (!type_->has_joint(ji.joint)) continue;
    const double lo = ji.min_deg * deg + kMargin, hi = ji.max_deg * deg - kMargin;
    const double goal = std::clamp(target[i], std::min(lo, hi), std::max(lo, hi));
    const double predicted = measured[i] + last_[i] * nao::kCycle;  // the step k -> k+1 still runs last_
    const double max_speed = type_->max_speed(ji.joint);
    const double planned_move = has_goal_ ? feedforward_ * (goal - last_goal_[i]) : 0.0;
    v[i] = std::clamp((planned_move + gain_ * (goal - planned_move - predicted)) / nao::kCycle, -max_speed, max_speed);
    last_goal_[i] = goal;
  }
  has_goal_ = true;
  last_ = v;
  return v;
}

}  // namespace gaitswarm::walk_engine
