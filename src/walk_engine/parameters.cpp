#include "gaitswarm/walk_engine/parameters.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "gaitswarm/common/error.hpp"

namespace gaitswarm::walk_engine {

namespace {

using Field = double WalkParameters::*;

/// THE mapping between Table-1 names and struct fields.
const std::vector<std::pair<std::string, Field>>& optimised_fields() {
  static const std::vector<std::pair<std::string, Field>> f{
      {"step_length", &WalkParameters::step_length},   {"step_width", &WalkParameters::step_width},
      {"swing_height", &WalkParameters::swing_height}, {"turn_per_step", &WalkParameters::turn_per_step},
      {"step_time", &WalkParameters::step_time},       {"body_height", &WalkParameters::body_height},
      {"leg_length", &WalkParameters::leg_length},     {"hip_height", &WalkParameters::hip_height},
      {"com_offset", &WalkParameters::com_offset},     {"com_max", &WalkParameters::com_max},
      {"com_next", &WalkParameters::com_next},         {"arm_swing", &WalkParameters::arm_swing},
      {"zmp_offset", &WalkParameters::zmp_offset},
  };
  return f;
}

/// The fixed (double) parameters with the ranges read_walk_parameters() accepts; the optimisable
/// ones may also be extension rows of a table after the 13 (docs/training.md, "Extension rows").
struct ExtensionField {
  const char* name;
  Field field;
  double lo, hi;
  bool optimisable;
};
const std::vector<ExtensionField>& fixed_fields() {
  using P = WalkParameters;
  static const std::vector<ExtensionField> f{
      {"double_support_time", &P::double_support_time, 0.02, 0.5, true},
      {"torso_pitch", &P::torso_pitch, -0.5, 0.5, true},
      {"position_gain", &P::position_gain, 0.05, 1.0, true},
      {"velocity_feedforward", &P::velocity_feedforward, 0.0, 1.0, true},
      {"swing_linear_share", &P::swing_linear_share, 0.0, 1.0, true},
      {"joint_speed_share", &P::joint_speed_share, 0.0, 4.0, true},
      {"gyro_pitch_gain", &P::gyro_pitch_gain, -1.0, 1.0, true},
      {"gyro_roll_gain", &P::gyro_roll_gain, -1.0, 1.0, true},
      {"start_time", &P::start_time, 0.02, 2.0, true},
      {"stop_time", &P::stop_time, 0.02, 2.0, false},
      {"zmp_heel", &P::zmp_heel, -0.08, 0.08, false},
      {"zmp_toe", &P::zmp_toe, -0.08, 0.08, false},
      {"max_side_step", &P::max_side_step, 0.0, 0.1, false},
      {"max_forward_change", &P::max_forward_change, 0.001, 0.2, true},
      {"max_forward_decrease", &P::max_forward_decrease, 0.001, 0.2, false},
      {"max_side_change", &P::max_side_change, 0.001, 0.1, false},
      {"max_turn_change", &P::max_turn_change, 0.001, 1.0, false},
      {"zmp_gain", &P::zmp_gain, -2.0, 2.0, false},
      {"shoulder_pitch", &P::shoulder_pitch, -2.09, 2.09, false},
      {"shoulder_roll", &P::shoulder_roll, 0.0, 1.5, false},
      {"elbow_roll", &P::elbow_roll, 0.0, 1.5, false},
  };
  return f;
}
const ExtensionField* find_extension(const std::string& name) {
  for (const auto& e : fixed_fields())
    if (e.optimisable && name == e.name) return &e;
  return nullptr;
}
/// The field of any name a table may hold; throws std::invalid_argument for others.
Field field_of(const std::string& name) {
  for (const auto& [n, f] : optimised_fields())
    if (n == name) return f;
  if (const auto* e = find_extension(name)) return e->field;
  throw std::invalid_argument("\"" + name + "\" is not an optimisable walk parameter");
}

const ParameterSpec& spec_of(const std::vector<ParameterSpec>& table, const std::string& name) {
  for (const auto& s : table)
    if (s.name == name) return s;
  throw ConfigError("walk parameter table has no row \"" + name + "\"");
}

}  // namespace

const std::vector<std::string>& optimised_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, field] : optimised_fields()) n.push_back(name);
    return n;
  }();
  return names;
}

std::vector<ParameterSpec> load_parameter_table(const std::filesystem::path& file) {
  ConfigReader r = ConfigReader::from_file(file);
  std::vector<ParameterSpec> table;
  std::vector<std::string> allowed = optimised_names();
  for (const auto& e : fixed_fields())
    if (e.optimisable) allowed.emplace_back(e.name);
  for (ConfigReader& row : r.children("parameters")) {
    ParameterSpec s;
    row.require("name", s.name, allowed);
    row.require("unit", s.unit);
    row.require("lower", s.lower, -1e3, 1e3);
    row.require("upper", s.upper, -1e3, 1e3);
    row.require("default", s.default_value, -1e3, 1e3);
    row.require("meaning", s.meaning);
    row.finish();
    if (s.lower > s.upper) row.fail("lower", "is above upper");
    if (s.default_value < s.lower || s.default_value > s.upper) row.fail("default", "is outside [lower, upper]");
    if (const auto* e = find_extension(s.name); e && (s.lower < e->lo || s.upper > e->hi))
      row.fail("lower", "the range of \"" + s.name + "\" must lie within [" + std::to_string(e->lo) + ", " +
                            std::to_string(e->hi) + "]");
    for (const auto& t : table)
      if (t.name == s.name) row.fail("name", "\"" + s.name + "\" appears twice");
    table.push_back(std::move(s));
  }
  r.finish();
  if (table.size() < optimised_fields().size())
    throw ConfigError(file.string() + ": expected the " + std::to_string(optimised_fields().size()) +
                      " parameters of Table 1, found " + std::to_string(table.size()) + " rows");
  // Table order defines the vector order: the 13 of Table 1 in the canonical order, then the
  // extensions in the table's order.
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i < optimised_names().size() && table[i].name != optimised_names()[i])
      throw ConfigError(file.string() + ": row " + std::to_string(i) + " must be \"" + optimised_names()[i] + "\"");
    if (i >= optimised_names().size() && !find_extension(table[i].name))
      throw ConfigError(file.string() + ": row " + std::to_string(i) + " (\"" + table[i].name +
                        "\") is a Table 1 parameter out of place");
  }
  return table;
}

WalkParameters read_walk_parameters(ConfigReader& r, const std::vector<ParameterSpec>& table) {
  WalkParameters p;
  for (const auto& [name, field] : optimised_fields()) p.*field = spec_of(table, name).default_value;
  ConfigReader opt = r.child("optimised");
  for (const auto& [name, field] : optimised_fields()) {
    const auto& s = spec_of(table, name);
    opt.read(name, p.*field, s.lower, s.upper);
  }
  opt.finish();
  // An extension row's default stands in for the struct default; "fixed" may still set it.
  for (const auto& s : table)
    if (const auto* e = find_extension(s.name)) p.*(e->field) = s.default_value;
  ConfigReader f = r.child("fixed");
  f.read("robot_type", p.robot_type, 0, 4);
  for (const auto& e : fixed_fields()) f.read(e.name, p.*(e.field), e.lo, e.hi);
  f.finish();
  if (p.zmp_heel > p.zmp_toe) f.fail("zmp_heel", "must not be above zmp_toe");
  r.finish();
  return p;
}

WalkParameters load_walk_parameters(const std::filesystem::path& file, const std::vector<ParameterSpec>& table) {
  ConfigReader r = ConfigReader::from_file(file);
  return read_walk_parameters(r, table);
}

std::vector<double> to_vector(const WalkParameters& p) {
  std::vector<double> x;
  for (const auto& [name, field] : optimised_fields()) x.push_back(p.*field);
  return x;
}

std::vector<double> to_vector(const WalkParameters& p, const std::vector<ParameterSpec>& table) {
  std::vector<double> x;
  for (const auto& s : table) x.push_back(p.*field_of(s.name));
  return x;
}

std::vector<std::string> table_names(const std::vector<ParameterSpec>& table) {
  std::vector<std::string> n;
  for (const auto& s : table) n.push_back(s.name);
  return n;
}

bool is_extension_parameter(const std::string& name, double* lo, double* hi) {
  const auto* e = find_extension(name);
  if (e && lo) *lo = e->lo;
  if (e && hi) *hi = e->hi;
  return e != nullptr;
}

void set_parameter(WalkParameters& p, const std::string& name, double value) { p.*field_of(name) = value; }

WalkParameters from_vector(const WalkParameters& base, const std::vector<double>& x,
                           const std::vector<ParameterSpec>& table) {
  if (x.size() != table.size())
    throw std::invalid_argument("walk parameter vector has " + std::to_string(x.size()) + " values, expected " +
                                std::to_string(table.size()));
  WalkParameters p = base;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const auto& s = table[i];
    if (!(x[i] >= s.lower && x[i] <= s.upper))
      throw std::invalid_argument("walk parameter " + s.name + " = " + std::to_string(x[i]) + " is outside [" +
                                  std::to_string(s.lower) + ", " + std::to_string(s.upper) + "]");
    p.*field_of(s.name) = x[i];
  }
  return p;
}

}  // namespace gaitswarm::walk_engine

namespace gaitswarm::walk_engine {

WalkParameters blend(const WalkParameters& a, const WalkParameters& b, double alpha) {
  if (a.robot_type != b.robot_type)
    throw std::invalid_argument("cannot blend walk parameters of robot types " + std::to_string(a.robot_type) +
                                " and " + std::to_string(b.robot_type));
  if (!(alpha >= 0.0 && alpha <= 1.0)) throw std::invalid_argument("blend factor outside [0, 1]");
  using P = WalkParameters;
  static constexpr double P::*kFields[] = {
      &P::step_length, &P::step_width, &P::swing_height, &P::turn_per_step, &P::step_time,
      &P::body_height, &P::leg_length, &P::hip_height, &P::com_offset, &P::com_max,
      &P::com_next, &P::arm_swing, &P::zmp_offset, &P::double_support_time, &P::start_time,
      &P::stop_time, &P::zmp_heel, &P::zmp_toe, &P::max_side_step, &P::max_forward_change,
      &P::max_forward_decrease, &P::max_side_change, &P::max_turn_change, &P::torso_pitch, &P::position_gain, &P::velocity_feedforward, &P::swing_linear_share,
      &P::joint_speed_share,
      &P::gyro_pitch_gain, &P::gyro_roll_gain, &P::zmp_gain, &P::shoulder_pitch,
      &P::shoulder_roll, &P::elbow_roll};
  // Every field but robot_type is listed: a field added to WalkParameters must be added here.
  static_assert(sizeof(P) == (std::size(kFields) + 1) * sizeof(double), "blend(): a WalkParameters field is missing");
  WalkParameters out = a;
  for (auto f : kFields) out.*f = a.*f + alpha * (b.*f - a.*f);
  return out;
}

}  // namespace gaitswarm::walk_engine
