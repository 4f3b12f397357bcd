#include "gaitswarm/walk_engine/footstep_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gaitswarm::walk_engine {

namespace {

double approach(double value, double target, double max_change) {
  return value + std::clamp(target - value, -max_change, max_change);
}

double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

}  // namespace

Pose2 compose(const Pose2& f, const Pose2& l) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  return {f.x + c * l.x - s * l.y, f.y + s * l.x + c * l.y, wrap(f.yaw + l.yaw)};
}

Pose2 relative(const Pose2& f, const Pose2& g) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  const double dx = g.x - f.x, dy = g.y - f.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrap(g.yaw - f.yaw)};
}

StepCommand FootstepPlanner::target(const WalkRequest& r) const {
  const double period = params_.step_period();
  StepCommand t;
  t.dx = std::clamp(r.forward * period, -params_.step_length / 2, params_.step_length);
  // A sideways (or turning) displacement happens only on every second step, so a per-step
  // command of 2 v T gives the requested speed.
  t.dy = std::clamp(2 * r.side * period, -params_.max_side_step, params_.max_side_step);
  t.turn = std::clamp(2 * r.turn * period, -params_.turn_per_step, params_.turn_per_step);
  return t;
}

std::optional<Footstep> FootstepPlanner::next(const Footstep& support, const Footstep& swing_from,
                                              const WalkRequest& request) {
  const StepCommand goal = target(request);
  // The forward step grows by at most max_forward_change and shrinks (toward zero, or through
  // zero to a step of the other sign) by at most max_forward_decrease per step.
  const bool shrinking = std::abs(goal.dx) < std::abs(command_.dx) || goal.dx * command_.dx < 0;
  command_.dx = approach(command_.dx, goal.dx, shrinking ? params_.max_forward_decrease : params_.max_forward_change);
  command_.dy = approach(command_.dy, goal.dy, params_.max_side_change);
  command_.turn = approach(command_.turn, goal.turn, params_.max_turn_change);

  const double sigma = support.side == nao::Side::Right ? 1.0 : -1.0;  // swing side: +1 = left
  const Pose2 from = relative(support.pose, swing_from.pose);
  const bool parallel = std::abs(from.yaw) < 1e-6 && std::abs(from.x) < 1e-6 &&
                        std::abs(std::abs(from.y) - params_.step_width) < 1e-6;
  const bool idle = std::abs(command_.dx) < 1e-6 && std::abs(command_.dy) < 1e-6 && std::abs(command_.turn) < 1e-6;
  if (request.is_zero() && idle && parallel) return std::nullopt;

  // Opening only for the foot on the outside of the turn; the other closes to parallel. Keeps the
  // relative foot yaw inside the hip yaw-pitch range (toes can only turn outward).
  const double turn = sigma * command_.turn > 0 ? command_.turn : 0.0;
  const double side = sigma * command_.dy > 0 ? command_.dy : 0.0;
  const double heading = turn / 2;
  const double lx = command_.dx;
  const double ly = sigma * params_.step_width + side;
  Pose2 local;
  local.x = std::cos(heading) * lx - std::sin(heading) * ly;
  local.y = std::sin(heading) * lx + std::cos(heading) * ly;
  local.yaw = turn;
  return Footstep{support.side == nao::Side::Right ? nao::Side::Left : nao::Side::Right,
                  compose(support.pose, local)};
}

}  // namespace gaitswarm::walk_engine
