#include "gaitswarm/walk_engine/parameters.hpp"

#include <gtest/gtest.h>

#include "gaitswarm/common/error.hpp"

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
}

// docs/walk_engine.md "What changed": the double support carries the COM at the single-support
// mean speed when com_next = T_s / (2 (T_s + T_d)); the default keeps that relation.
TEST(WalkParameters, DefaultComNextMatchesTheTiming) {
  const auto table = we::load_parameter_table(kDir + "parameters.json");
  const auto p = we::load_walk_parameters(kDir + "default.json", table);
  EXPECT_NEAR(p.com_next, p.step_time / (2 * (p.step_time + p.double_support_time)), 0.005);
}

}  // namespace
