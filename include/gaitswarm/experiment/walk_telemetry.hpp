#pragma once
/// The walk telemetry of `gaitswarm walk --telemetry` that `gaitswarm report` plots
/// (docs/report.md: walk_telemetry.csv): the engine's plan-frame values mapped to the field
/// with the pose sensed before the first step.

#include <Eigen/Core>
#include <fstream>
#include <optional>
#include <string>

#include "gaitswarm/walk_engine/walk_engine.hpp"

namespace gaitswarm::experiment {

class WalkTelemetryWriter {
 public:
  /// Creates `file` with its header. Throws std::runtime_error when it cannot be written.
  explicit WalkTelemetryWriter(const std::string& file);
  /// The field pose of the plan frame's origin (the first call wins).
  void anchor(const Eigen::Vector2d& pos, double yaw);
  /// One row at `t` s (nothing before anchor()).
  void row(double t, const walk_engine::Telemetry& tel, const std::optional<Eigen::Vector2d>& torso);

 private:
  std::ofstream out_;
  bool anchored_ = false;
  Eigen::Vector2d origin_{0, 0};
  Eigen::Matrix2d rot_ = Eigen::Matrix2d::Identity();
};

}  // namespace gaitswarm::experiment
