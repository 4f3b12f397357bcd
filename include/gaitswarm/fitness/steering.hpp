#pragma once
/// Steering for episodes and the eval protocols, on top of the walk engine's own navigation
/// (walk_engine/navigation.hpp), so that an episode walks exactly as `gaitswarm walk` does:
/// a straight episode follows the start line (follow_line), a target episode walks to the
/// current target (one-waypoint WaypointFollower: turn on the spot above slow_angle, steer while
/// walking, sideways only close to the target). The footstep planner then limits every step
/// (lateral 0.04 m, turn s_theta per step; Tao et al. 2021, text before Eq. 28). Pure, no I/O.

#include <Eigen/Core>

#include "gaitswarm/fitness/config.hpp"
#include "gaitswarm/fitness/terms.hpp"
#include "gaitswarm/walk_engine/footstep_planner.hpp"
#include "gaitswarm/walk_engine/navigation.hpp"

namespace gaitswarm::fitness {

/// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

/// The walk engine follower's gains from the fitness config's steering block.
walk_engine::FollowerParams follower_params(const SteeringParams& params);

/// Walk request toward `target` (team frame, m) for a robot at `pose` (team frame, heading rad):
/// turn = clamp(turn_gain * bearing, +-max_turn_rate); forward = forward_speed * cos(bearing)
/// while |bearing| < slow_angle, else 0; within slow_radius the forward request ramps down and
/// the lateral error is removed sideways (clamp(side_gain * lateral, +-max_side_speed)).
walk_engine::WalkRequest steer(const SteeringParams& params, const GroundPose& pose, const Eigen::Vector2d& target);

/// Walk request that keeps a robot at `pose` on the straight line through `line` (its x, y)
/// with direction line.yaw: the target is a point 1 m ahead of the robot's projection on it.
walk_engine::WalkRequest steer_line(const SteeringParams& params, const GroundPose& pose, const GroundPose& line);

}  // namespace gaitswarm::fitness
