#pragma once
// Internals of the episode runner shared with the tests: measured x_f from kinematics, head pose from the ground-truth sense.
#include <Eigen/Core>
#include <optional>

#include "gaitswarm/fitness/terms.hpp"
#include "gaitswarm/simspark/perception.hpp"
#include "gaitswarm/walk_engine/walk_engine.hpp"

namespace gaitswarm::fitness::detail {

/// Eq. (25) measured: COM (zero-pose COM offset of the type, fixed in the torso frame) minus the
/// midpoint of the soles (leg forward kinematics), levelled with the estimated world up `up`
/// (torso frame), forward component in the feet's mean heading, m. Also returns the lateral one.
Eigen::Vector2d measured_shake_offset(const simspark::Perception& p, int robot_type, const Eigen::Vector3d& up);

/// Head position (team frame) and torso heading (myorien - hj1) if this frame has a See with
/// mypos and myorien.
std::optional<GroundPose> head_pose(const simspark::Perception& p, double* head_z = nullptr);

}  // namespace gaitswarm::fitness::detail
