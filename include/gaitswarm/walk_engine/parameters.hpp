#pragma once
/// Walk parameters: the 13 optimised parameters of Tao et al. 2021 Table 1 plus the fixed ones.
///
/// The optimised ones are described by ONE table, configs/walk/parameters.json (name, unit,
/// lower, upper, default, meaning), which every optimiser uses as its search box. The mapping
/// between names and the fields of WalkParameters lives in one place (parameters.cpp,
/// `optimised_fields()`); docs/walk_engine.md says how each one enters the equations.

#include <filesystem>
#include <string>
#include <vector>

#include "gaitswarm/common/config.hpp"

namespace gaitswarm::walk_engine {

struct WalkParameters {
  // --- Table 1 (optimised). Units SI, angles rad. ---
  double step_length = 0.08;    ///< FootLength / D_sw: max forward step per step (Eq. 18 dx), m
  double step_width = 0.11;     ///< FootWidth: lateral distance between the sole centres, m
  double swing_height = 0.025;  ///< FootHeight / H_sw of Eq. (16), m
  double turn_per_step = 0.2618;  ///< s_theta: max opening between the feet per step (Eq. 18), rad
  double step_time = 0.16;      ///< T_s: single-support time (Eqs. 2-8, 16-17), s
  double body_height = 0.24;    ///< BodyHeight: LIPM COM height z_s (Eq. 1), m
  double leg_length = 0.215;    ///< Thigh: max hip-to-ankle distance; the hip is lowered to keep it, m
  double hip_height = 0.245;    ///< Hip: hip-joint height above the sole plane while walking, m
  double com_offset = 0.01;     ///< Com_off: forward offset of the real COM from the hip centre, m
  double com_max = 0.008;       ///< Com_max: lateral distance from the midline at peak sway, m
  double com_next = 0.4;        ///< Com_next: COM ahead of the support foot at SS end, x step length
  double arm_swing = 0.25;      ///< Arm: shoulder-pitch swing amplitude, rad
  double zmp_offset = 0.01;     ///< Zmp_off: lateral ZMP offset inward of the support foot centre, m

  // --- Fixed parameters. ---
  int robot_type = 0;                  ///< 0..4
  double double_support_time = 0.04;   ///< T_d (Eqs. 9-13), s
  double start_time = 0.3;             ///< weight shift from standing to the first step, s
  double stop_time = 0.3;              ///< final double support back to a stand, s
  double zmp_heel = -0.02;             ///< p_sx,min of Eq. (2), m from the foot centre
  double zmp_toe = 0.02;               ///< p_sx,max of Eq. (2), m
  double max_side_step = 0.04;         ///< lateral step limit per step (paper: 0.04), m
  double max_forward_change = 0.02;    ///< max growth of the forward step per step, m
  /// Max shrink of the forward step per step (slowing down and stopping), m. Slower than the
  /// growth: a fast gait that stops in a few steps keeps momentum its LIPM plan does not have
  /// and falls forward (docs/walk_engine.md, "Stopping a fast gait").
  double max_forward_decrease = 0.003;
  double max_side_change = 0.02;       ///< max change of the side step per step, m
  double max_turn_change = 0.0873;     ///< max change of the turn per step, rad
  double torso_pitch = 0.0;            ///< forward lean of the torso, rad
  double position_gain = 0.9;          ///< fraction of the joint error removed per cycle (0..1]
  double velocity_feedforward = 0.0;   ///< fraction of the planned joint motion commanded directly [0..1]
  double swing_linear_share = 0.0;     ///< time scaling of Eq. (17) toward a constant rate [0..1]
  double joint_speed_share = 0.0;      ///< plan time slows so no leg target moves faster than this share of max speed (0: off) [0..1]
  double gyro_pitch_gain = 0.0;        ///< ankle pitch += gain * pitch rate, s
  double gyro_roll_gain = 0.0;         ///< ankle/hip roll += gain * roll rate, s
  double zmp_gain = 0.0;               ///< COM shift per m of measured-minus-planned ZMP error
  double shoulder_pitch = -1.5;        ///< arm pitch at rest (-pi/2 = arms down), rad
  double shoulder_roll = 0.15;         ///< arm roll outward, rad
  double elbow_roll = 0.4;             ///< elbow bend, rad

  /// Full cycle of one step (T_s + T_d), s.
  double step_period() const { return step_time + double_support_time; }
};

/// Every field of `a` moved linearly toward `b`: a + alpha (b - a), alpha in [0, 1]. The robot
/// type must be the same (std::invalid_argument otherwise). Used to switch parameter sets while
/// walking (WalkEngine::set_parameters).
WalkParameters blend(const WalkParameters& a, const WalkParameters& b, double alpha);

/// One row of configs/walk/parameters.json.
struct ParameterSpec {
  std::string name;
  std::string unit;
  double lower = 0;
  double upper = 0;
  double default_value = 0;
  std::string meaning;
};

/// The optimised parameters' table. Throws ConfigError on unknown names, missing rows (all 13
/// names must appear exactly once, first, in optimised_names() order), lower > upper or a default
/// outside its bounds. After the 13 a table may add extension rows: fixed parameters optimised too
/// (double_support_time, torso_pitch, position_gain, velocity_feedforward, swing_linear_share,
/// gyro_pitch_gain, gyro_roll_gain), each at most once and within its documented range.
std::vector<ParameterSpec> load_parameter_table(const std::filesystem::path& file);

/// The 13 names in table order (the order of an optimiser's vector).
const std::vector<std::string>& optimised_names();

/// Reads a walk configuration: {"optimised": {name: value}, "fixed": {...}}; optimised values are
/// bound-checked against `table`, fixed ones against their documented ranges. Unknown keys throw.
WalkParameters read_walk_parameters(ConfigReader& reader, const std::vector<ParameterSpec>& table);
WalkParameters load_walk_parameters(const std::filesystem::path& file, const std::vector<ParameterSpec>& table);

/// Optimiser vector (the table's row order: optimised_names(), then its extension rows) <->
/// parameters. from_vector throws std::invalid_argument on a wrong size or a value outside the
/// table's bounds. The one-argument to_vector gives the 13 of Table 1.
std::vector<double> to_vector(const WalkParameters& p);
std::vector<double> to_vector(const WalkParameters& p, const std::vector<ParameterSpec>& table);
/// The table's names in row order (optimiser vector order).
std::vector<std::string> table_names(const std::vector<ParameterSpec>& table);
/// True for the names an extension row may carry; `lo`/`hi` (optional) get its allowed range.
bool is_extension_parameter(const std::string& name, double* lo = nullptr, double* hi = nullptr);
/// Sets a Table-1 or extension parameter by name; std::invalid_argument for other names.
void set_parameter(WalkParameters& p, const std::string& name, double value);
WalkParameters from_vector(const WalkParameters& base, const std::vector<double>& x,
                           const std::vector<ParameterSpec>& table);

}  // namespace gaitswarm::walk_engine
