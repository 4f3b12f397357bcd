#include "gaitswarm/report/telemetry.hpp"

#include <limits>
#include <stdexcept>

#include "gaitswarm/report/csv.hpp"

namespace gaitswarm::report {

std::size_t Telemetry::index(std::string_view name) {
  for (std::size_t i = 0; i < kTelemetryColumns.size(); ++i)
    if (kTelemetryColumns[i] == name) return i;
  throw std::out_of_range("not a telemetry column: " + std::string(name));
}

Telemetry read_telemetry(const std::filesystem::path& file) {
  const CsvTable csv = read_csv(file);
  if (!csv.column("t"))
    throw InputError(file.string() + ": no \"t\" column in the header (expected " +
                     "t,com_plan_x,com_plan_y,com_x,com_y,zmp_x,zmp_y,swing_x,swing_z,torso_x,torso_y)");
  Telemetry tel;
  tel.values.resize(kTelemetryColumns.size());
  tel.present.resize(kTelemetryColumns.size());
  std::vector<std::optional<std::size_t>> where(kTelemetryColumns.size());
  for (std::size_t c = 0; c < kTelemetryColumns.size(); ++c) {
    where[c] = csv.column(kTelemetryColumns[c]);
    tel.present[c] = where[c].has_value();
  }
  tel.skipped_rows = csv.skipped_rows;
  tel.torn_last_line = csv.torn_last_line;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> row(kTelemetryColumns.size());
  for (const auto& fields : csv.rows) {
    bool ok = true;
    for (std::size_t c = 0; c < kTelemetryColumns.size() && ok; ++c) {
      if (!where[c]) {
        row[c] = kNaN;
        continue;
      }
      const auto v = parse_number(fields[*where[c]]);
      ok = v.has_value();
      if (ok) row[c] = *v;
    }
    if (!ok) {
      ++tel.skipped_rows;
      continue;
    }
    for (std::size_t c = 0; c < row.size(); ++c) tel.values[c].push_back(row[c]);
    ++tel.rows;
  }
  return tel;
}

}  // namespace gaitswarm::report
