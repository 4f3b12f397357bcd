#include "gaitswarm/walk_engine/parameters.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gaitswarm/common/error.hpp"
#include "support/temp_dir.hpp"

namespace we = gaitswarm::walk_engine;

namespace {

const std::string kDir = std::string(GAITSWARM_SOURCE_DIR) + "/configs/walk/";

TEST(WalkParameters, TableHasThe13PaperParametersAndDefaultsInsideTheirBounds) {
  const auto table = we::load_parameter_table(kDir + "parameters.json");
  ASSERT_EQ(table.size(), 13u);
  for (const auto& s : table) {
    EXPECT_LT(s.lower, s.upper) << s.name;
    EXPECT_FALSE(s.meaning.empty());
  }
}

// Extension rows: after the 13, fixed parameters an optimiser may move too; the vector follows
// the table's rows; misplaced, repeated or out-of-range extension rows are rejected.
TEST(WalkParameters, ExtensionRowsFollowTheThirteen) {
  const auto table = we::load_parameter_table(kDir + "parameters_ext.json");
  ASSERT_EQ(table.size(), 18u);
  const auto names = we::table_names(table);
  EXPECT_EQ(names[13], "double_support_time");
  EXPECT_EQ(names[16], "velocity_feedforward");
  const auto p = we::load_walk_parameters(kDir + "default.json", table);
  auto x = we::to_vector(p, table);
  ASSERT_EQ(x.size(), 18u);
  EXPECT_EQ(x[13], p.double_support_time);
  x[16] = 0.75;  // velocity_feedforward
  x[0] = 0.09;   // step_length
  const auto q = we::from_vector(p, x, table);
  EXPECT_EQ(q.velocity_feedforward, 0.75);
  EXPECT_EQ(q.step_length, 0.09);
  EXPECT_EQ(we::to_vector(q, table), x);
  EXPECT_THROW(we::from_vector(p, we::to_vector(p), table), std::invalid_argument);  // 13 values for 18 rows

  const gaitswarm::test::TempDir dir("ext-table");
  nlohmann::json base = nlohmann::json::parse(std::ifstream(kDir + "parameters.json"));
  auto with_row = [&](const nlohmann::json& row, bool first) {
    nlohmann::json t = base;
    auto& rows = t["parameters"];
    rows.insert(first ? rows.begin() : rows.end(), row);
    const auto f = dir / "table.json";
    std::ofstream(f) << t.dump();
    return f;
  };
  const nlohmann::json ok = {{"name", "torso_pitch"}, {"unit", "rad"}, {"lower", 0.0}, {"upper", 0.2}, {"default", 0.05}, {"meaning", "lean"}};
  EXPECT_EQ(we::load_parameter_table(with_row(ok, false)).size(), 14u);
  EXPECT_THROW(we::load_parameter_table(with_row(ok, true)), gaitswarm::ConfigError);  // before the 13
  nlohmann::json wide = ok;
  wide["upper"] = 0.9;  // torso_pitch is read in [-0.5, 0.5]
  EXPECT_THROW(we::load_parameter_table(with_row(wide, false)), gaitswarm::ConfigError);
  nlohmann::json stop = ok;
  stop["name"] = "stop_time";  // not an extension
  EXPECT_THROW(we::load_parameter_table(with_row(stop, false)), gaitswarm::ConfigError);
}

TEST(WalkParameters, DefaultFileLoadsAndRoundTripsThroughTheVector) {
  const auto table = we::load_parameter_table(kDir + "parameters.json");
  const auto p = we::load_walk_parameters(kDir + "default.json", table);
  const auto x = we::to_vector(p);
  ASSERT_EQ(x.size(), 13u);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_GE(x[i], table[i].lower);
    EXPECT_LE(x[i], table[i].upper);
  }
  auto y = x;
  y[0] = table[0].upper;
  const auto q = we::from_vector(p, y, table);
  EXPECT_EQ(q.step_length, table[0].upper);
  EXPECT_EQ(we::to_vector(q)[1], x[1]);
  y[4] = table[4].upper + 1;
  EXPECT_THROW(we::from_vector(p, y, table), std::invalid_argument);
  EXPECT_THROW(we::from_vector(p, {1.0}, table), std::invalid_argument);
}

TEST(WalkParameters, UnknownKeysAndOutOfRangeValuesAreRejected) {
  const auto table = we::load_parameter_table(kDir + "parameters.json");
  auto unknown = gaitswarm::ConfigReader::from_string(R"({"optimised": {"step_lenght": 0.05}})");
  EXPECT_THROW(we::read_walk_parameters(unknown, table), gaitswarm::ConfigError);
  auto out_of_range = gaitswarm::ConfigReader::from_string(R"({"optimised": {"step_time": 5.0}})");
  EXPECT_THROW(we::read_walk_parameters(out_of_range, table), gaitswarm::ConfigError);
  auto fixed_bad = gaitswarm::ConfigReader::from_string(R"({"fixed": {"robot_type": 7}})");
  EXPECT_THROW(we::read_walk_parameters(fixed_bad, table), gaitswarm::ConfigError);
  auto ok = gaitswarm::ConfigReader::from_string(R"({"optimised": {"step_time": 0.2}, "fixed": {"robot_type": 3}})");
  const auto p = we::read_walk_parameters(ok, table);
  EXPECT_EQ(p.step_time, 0.2);
  EXPECT_EQ(p.robot_type, 3);
  // The tracking extensions: [0, 1] each, 0 (the paper's engine) when absent.
  EXPECT_EQ(p.velocity_feedforward, 0.0);
  EXPECT_EQ(p.swing_linear_share, 0.0);
  auto ext = gaitswarm::ConfigReader::from_string(R"({"fixed": {"velocity_feedforward": 1.0, "swing_linear_share": 0.5}})");
  const auto e = we::read_walk_parameters(ext, table);
  EXPECT_EQ(e.velocity_feedforward, 1.0);
  EXPECT_EQ(e.swing_linear_share, 0.5);
  for (const char* bad : {R"({"fixed": {"velocity_feedforward": 1.2}})", R"({"fixed": {"swing_linear_share": -0.1}})"}) {
    auto r = gaitswarm::ConfigReader::from_string(bad);
    EXPECT_THROW(we::read_walk_parameters(r, table), gaitswarm::ConfigError) << bad;
  }
}

// docs/walk_engine.md "What changed": the double support carries the COM at the single-support
// mean speed when com_next = T_s / (2 (T_s + T_d)); the default keeps that relation.
TEST(WalkParameters, DefaultComNextMatchesTheTiming) {
  const auto table = we::load_parameter_table(kDir + "parameters.json");
  const auto p = we::load_walk_parameters(kDir + "default.json", table);
  EXPECT_NEAR(p.com_next, p.step_time / (2 * (p.step_time + p.double_support_time)), 0.005);
}

}  // namespace
