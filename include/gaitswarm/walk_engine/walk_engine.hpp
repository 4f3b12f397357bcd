#pragma once
/// The walk engine: 3D-LIPM natural-ZMP omnidirectional walk (Tao et al. 2021, Algorithm 1) for
/// the SimSpark NAO. Independent of networking: plain sensor data in, joint velocities out.
///
/// Per 0.02 s cycle: footholds (Eq. 18) -> COM plan (Eqs. 1-15) -> swing foot (Eqs. 16-17) ->
/// torso and feet poses -> leg IK -> joint targets for frame k+2 -> velocity commands, with gyro
/// damping and ZMP feedback for balance.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>

#include "gaitswarm/nao/kinematics.hpp"
#include "gaitswarm/walk_engine/clock.hpp"
#include "gaitswarm/walk_engine/com_planner.hpp"
#include "gaitswarm/walk_engine/footstep_planner.hpp"
#include "gaitswarm/walk_engine/joint_controller.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::walk_engine {

/// One foot's force resistance perceptor reading (frame of the foot or toe box, SI).
struct FootSensor {
  bool present = false;               ///< the FRP predicate was in the frame (foot touching)
  Eigen::Vector3d centre{0, 0, 0};    ///< m
  Eigen::Vector3d force{0, 0, 0};     ///< N
};

/// Everything the engine reads in one cycle.
struct SensorData {
  double time = 0;                    ///< s (perceptor `time`)
  JointArray joints{};                ///< rad, nao::Joint order
  Eigen::Vector3d gyro{0, 0, 0};      ///< rad/s, torso frame (x right, y forward, z up)
  Eigen::Vector3d acc{0, 0, 0};       ///< m/s^2, torso frame
  FootSensor left_foot, right_foot, left_toe, right_toe;
  std::optional<Eigen::Vector3d> torso_position;  ///< world, m (if known: trainer/vision/sim)
  std::optional<double> torso_yaw;                ///< world, rad
};

enum class WalkPhase { Standing, Starting, SingleSupport, DoubleSupport, Stopping };

/// Telemetry of one cycle (plan frame: origin at the first stance's midpoint, x forward, y left).
struct Telemetry {
  double time = 0;
  WalkPhase phase = WalkPhase::Standing;
  nao::Side support = nao::Side::Right;
  int step = 0;                        ///< index of the current step
  Eigen::Vector2d com_planned{0, 0};   ///< planned COM, m
  Eigen::Vector2d zmp_planned{0, 0};   ///< planned ZMP, m
  std::optional<Eigen::Vector2d> cop_measured;  ///< COP of the foot sensors on the measured feet, m
  std::optional<Eigen::Vector2d> com_measured;  ///< whole-body COM from FK (nao::body_com), m
  Pose2 left_measured, right_measured;          ///< feet from FK, anchored on the support foot
  double left_measured_z = 0, right_measured_z = 0;  ///< sole heights from FK (same anchor), m
  double swing_x = 0;                  ///< swing foot progress along the step (support-foot x), m
  double swing_z = 0;                  ///< swing foot height, m
  Pose2 left_foot, right_foot;         ///< planned feet
  bool ik_ok = true;                   ///< both legs reached their targets
  double time_scale = 1;               ///< plan time advanced per real time this cycle (joint_speed_share)
};

/// Start of every double support (paper Eq. 25): COM and both feet.
struct DoubleSupportEvent {
  double time = 0;
  int step = 0;
  Eigen::Vector2d com_planned{0, 0};
  Pose2 left_foot, right_foot;
  double x_f = 0;   ///< Eq. (25): measured COM (FK) ahead of the feet midpoint, m (planned if unknown)
  double x_f_planned = 0;  ///< Eq. (25) with the planned COM, m
  std::optional<Eigen::Vector3d> torso_position;  ///< as given in SensorData
};

struct WalkOutput {
  JointArray velocity{};   ///< rad/s per joint (0 for joints the type lacks)
  JointArray target{};     ///< joint targets for frame k+2, rad
  Telemetry telemetry;
  std::optional<DoubleSupportEvent> event;
};

class WalkEngine {
 public:
  /// Throws std::invalid_argument / std::out_of_range on a bad robot type or gains.
  explicit WalkEngine(const WalkParameters& params);

  /// One cycle. The first call defines the stance (feet at step_width, standing).
  WalkOutput update(const SensorData& sensors, const WalkRequest& request);

  /// Switches to another parameter set (for instance from the straight-walk set to the turning
  /// set of layered learning) without a jump: every parameter moves linearly from its value now
  /// to `next`'s over `blend_s` seconds of walking. Each step is planned (footholds Eq. 18, COM
  /// Eqs. 2-15) with the values at the moment it is planned and keeps its own single-support time
  /// and swing height (Eqs. 16-17) to its end; the per-cycle terms (hip height, COM offset, arm
  /// swing, feedback gains) follow the blend every cycle. Standing, or blend_s = 0: at once.
  /// Calling it again during a blend starts a new blend from the current values.
  /// Throws std::invalid_argument for another robot type or blend_s < 0.
  void set_parameters(const WalkParameters& next, double blend_s = 0.5);
  /// The values in use this cycle (during a blend: between the old and the new set).
  const WalkParameters& parameters() const { return params_; }
  /// The set being switched to (the current one when no switch is under way).
  const WalkParameters& target_parameters() const { return blend_to_; }
  bool switching() const { return blend_s_ > 0; }
  WalkPhase phase() const { return phase_; }

 private:
  struct Step {
    Footstep support, from, to;
    double t0 = 0;  ///< start of its single support, s
    int index = 0;
    double step_time = 0;     ///< its single-support time T_s (the value when it was planned), s
    double swing_height = 0;  ///< its swing height H_sw, m
    double linear_share = 0;  ///< its swing time scaling (swing_progress)
  };
  Step make_step(const Footstep& support, const Footstep& from, const Footstep& to, double t0, int index) const {
    return Step{support, from, to, t0, index, params_.step_time, params_.swing_height,
                params_.swing_linear_share};
  }
  void apply_blend();
  void start_walking(double t, const WalkRequest& request);
  void plan_ahead(const WalkRequest& request);
  void advance(double t, const WalkRequest& request);
  Pose2 foot_at(nao::Side side, double t, double* height, double* swing_x) const;
  JointArray joint_targets(double t, const SensorData& s, Telemetry& tel);
  /// The plan time of the target for frame k+2 and the targets there, with the time scaling of
  /// joint_speed_share (docs/walk_engine.md "Joint-speed time scaling").
  JointArray scaled_targets(double elapsed, const SensorData& s, Telemetry& tel);
  /// Largest leg-joint target speed from last_target_ to `target` over `dt`, in shares of each
  /// joint's max speed.
  double speed_demand(const JointArray& target, double dt) const;
  /// Measured feet, COM and COP (telemetry fields *_measured, cop_measured). The support foot
  /// (more vertical force; the planned one when unloaded) is taken at its planned pose, the
  /// torso and the other foot follow from the measured joint angles by FK.
  void measure(const SensorData& s, Telemetry& tel) const;

  WalkParameters params_;
  FootstepPlanner footsteps_;
  ComTrajectory com_;
  JointController controller_;
  std::array<nao::LegGeometry, 2> legs_;
  WalkPhase phase_ = WalkPhase::Standing;
  Footstep left_, right_;            ///< feet at rest (standing) / last landed
  std::optional<Step> current_, next_;
  double stop_end_ = 0;              ///< end of the final double support
  double t0_ = -1;                   ///< time of the first update
  double clock_ = 0;                 ///< plan time of this frame
  // Time scaling (joint_speed_share > 0): the plan times of the last two targets (frames k, k+1),
  // the real time of the last update and the last target.
  double target_time_[2] = {0, 0};
  double last_elapsed_ = 0;
  bool has_target_ = false;
  JointArray last_target_{};
  Eigen::Vector2d zmp_error_{0, 0};  ///< low-passed measured-minus-planned ZMP
  WalkPhase last_phase_ = WalkPhase::Standing;
  WalkParameters blend_from_, blend_to_;  ///< parameter switch: from -> to over blend_s_
  double blend_start_ = 0, blend_s_ = 0;  ///< plan time of the switch, its duration (0: none)
};

}  // namespace gaitswarm::walk_engine
