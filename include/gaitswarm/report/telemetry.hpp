#pragma once
/// Walk telemetry of the best gait: `walk_telemetry.csv` in the run directory (format in
/// docs/report.md). One row per control step, SI units, world frame (x forward, y left, z up).

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gaitswarm::report {

/// The columns the report knows, in the documented order. Only `t` is required; a missing
/// column only removes the curves that need it. Extra columns are ignored.
inline constexpr std::array<std::string_view, 11> kTelemetryColumns = {
    "t",                          // s, time since the start of the walk
    "com_plan_x", "com_plan_y",   // m, planned centre of mass (3D-LIPM)
    "com_x",      "com_y",        // m, measured centre of mass
    "zmp_x",      "zmp_y",        // m, measured ZMP (centre of pressure of the foot sensors)
    "swing_x",    "swing_z",      // m, sole centre of the swing foot
    "torso_x",    "torso_y",      // m, torso position (the walked path)
};

/// Telemetry values by column: `values[c][row]`, NaN where a column is absent from the file.
struct Telemetry {
  std::vector<std::vector<double>> values;  ///< kTelemetryColumns.size() columns
  std::vector<bool> present;                ///< per known column: in the file header
  std::size_t rows = 0;
  std::size_t skipped_rows = 0;  ///< wrong field count or a value that is not a number
  bool torn_last_line = false;

  /// Index of a known column in kTelemetryColumns; throws std::out_of_range for others.
  static std::size_t index(std::string_view name);
  [[nodiscard]] bool has(std::string_view name) const { return present[index(name)]; }
  [[nodiscard]] const std::vector<double>& col(std::string_view name) const { return values[index(name)]; }
};

/// Reads walk telemetry. Throws InputError if the file cannot be read or has no `t` column.
Telemetry read_telemetry(const std::filesystem::path& file);

}  // namespace gaitswarm::report
