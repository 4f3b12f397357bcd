#include "fitness/episode_detail.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "gaitswarm/fitness/steering.hpp"
#include "gaitswarm/nao/kinematics.hpp"

namespace gaitswarm::fitness::detail {

namespace {
// Centre of mass at the zero pose relative to the torso centre, torso frame (spec 5.1 "Totals").
Eigen::Vector3d zero_pose_com(int type) {
  static const std::array<Eigen::Vector3d, 5> com{Eigen::Vector3d(0, 0.0163, -0.0788), Eigen::Vector3d(0, 0.0200, -0.0880),
                                                  Eigen::Vector3d(0, 0.0163, -0.0788), Eigen::Vector3d(0, 0.0220, -0.0928),
                                                  Eigen::Vector3d(0, 0.0155, -0.0789)};
  return com.at(static_cast<std::size_t>(type));
}

// Torso-frame vector (x right, y forward) levelled -> ground (x forward, y left).
Eigen::Vector2d to_ground(const Eigen::Vector3d& v) { return {v.y(), -v.x()}; }
}  // namespace

Eigen::Vector2d measured_shake_offset(const simspark::Perception& p, int robot_type, const Eigen::Vector3d& up) {
  const Eigen::Matrix3d level = Eigen::Quaterniond::FromTwoVectors(up.normalized(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::array<GroundPose, 2> feet;
  for (const nao::Side side : {nao::Side::Left, nao::Side::Right}) {
    nao::LegAngles q{};
    const auto ids = nao::leg_joints(side);
    for (std::size_t i = 0; i < ids.size(); ++i) q[i] = p.angle(ids[i]);
    const Eigen::Isometry3d foot = nao::foot_pose(nao::leg_geometry(robot_type, side), q);
    const Eigen::Vector2d pos = to_ground(level * foot.translation());
    const Eigen::Vector2d fwd = to_ground(level * foot.linear().col(1));
    feet[static_cast<std::size_t>(side)] = GroundPose{pos.x(), pos.y(), std::atan2(fwd.y(), fwd.x())};
  }
  const Eigen::Vector2d com = to_ground(level * zero_pose_com(robot_type));
  return shake_offset(com, feet[0], feet[1]);
}

std::optional<GroundPose> head_pose(const simspark::Perception& p, double* head_z) {
  if (!p.see || !p.see->mypos || !p.see->myorien) return std::nullopt;
  if (head_z) *head_z = p.see->mypos->z();
  return GroundPose{p.see->mypos->x(), p.see->mypos->y(), wrap_angle(*p.see->myorien - p.angle(nao::Joint::HeadYaw))};
}

}  // namespace gaitswarm::fitness::detail
