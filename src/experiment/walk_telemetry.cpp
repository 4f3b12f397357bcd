#include "gaitswarm/experiment/walk_telemetry.hpp"

#include <Eigen/Geometry>
#include <limits>
#include <stdexcept>

namespace gaitswarm::experiment {

WalkTelemetryWriter::WalkTelemetryWriter(const std::string& file) : out_(file) {
  if (!out_) throw std::runtime_error("cannot write " + file);
  out_ << "t,com_plan_x,com_plan_y,com_x,com_y,zmp_x,zmp_y,swing_x,swing_z,torso_x,torso_y\n";
}

void WalkTelemetryWriter::anchor(const Eigen::Vector2d& pos, double yaw) {
  if (anchored_) return;
  anchored_ = true;
  origin_ = pos;
  rot_ = Eigen::Rotation2Dd(yaw).toRotationMatrix();
}

void WalkTelemetryWriter::row(double t, const walk_engine::Telemetry& tel, const std::optional<Eigen::Vector2d>& torso) {
  if (!anchored_) return;
  auto w = [&](const Eigen::Vector2d& v) -> Eigen::Vector2d { return origin_ + rot_ * v; };
  const auto nan2 = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const Eigen::Vector2d cp = w(tel.com_planned);
  const Eigen::Vector2d cm = tel.com_measured ? w(*tel.com_measured) : nan2;
  const Eigen::Vector2d zm = tel.cop_measured ? w(*tel.cop_measured) : nan2;
  const walk_engine::Pose2& sw = tel.support == nao::Side::Left ? tel.right_foot : tel.left_foot;
  const Eigen::Vector2d swing = w({sw.x, sw.y});
  const Eigen::Vector2d tp = torso ? *torso : nan2;
  out_ << t << ',' << cp.x() << ',' << cp.y() << ',' << cm.x() << ',' << cm.y() << ',' << zm.x() << ',' << zm.y() << ','
       << swing.x() << ',' << tel.swing_z << ',' << tp.x() << ',' << tp.y() << '\n';
}

}  // namespace gaitswarm::experiment
