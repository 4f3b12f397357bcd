// The run config of the daemons: the optional "distributed" and "simulator" sections.
#include <gtest/gtest.h>

#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/common/error.hpp"

namespace gaitswarm::problem {
namespace {

nlohmann::json base() {
  return {{"algorithm", "pclpso"}, {"objective", {{"function", "sphere"}, {"dimension", 3}}}, {"max_evaluations", 100}};
}

TEST(TrainConfig, SimulatorSectionDefaultsAndValues) {
  EXPECT_EQ(parse_train_config(base(), "t").simulator.physics, "exact");  // the physics that transfers
  auto j = base();
  j["simulator"] = {{"physics", "exact"}, {"rcssserver3d", "/opt/rcss/bin/rcssserver3d"}};
  const auto c = parse_train_config(j, "t");
  EXPECT_EQ(c.simulator.physics, "exact");
  EXPECT_EQ(c.simulator.rcssserver3d, "/opt/rcss/bin/rcssserver3d");
}

TEST(TrainConfig, BadSimulatorSectionNamesTheKey) {
  auto j = base();
  j["simulator"] = {{"physics", "slow"}};
  try {
    parse_train_config(j, "cfg.json");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("simulator.physics"), std::string::npos) << e.what();
  }
  j["simulator"] = {{"phisics", "fast"}};
  EXPECT_THROW(parse_train_config(j, "cfg.json"), ConfigError);
}

TEST(TrainConfig, GaitObjectiveKeys) {
  auto j = base();
  j["objective"] = {{"function", "gait"}, {"parameter_space", "p.json"}, {"base", "b.json"}, {"fitness", "f.json"},
                    {"init_spread", 0.3}};
  const auto c = parse_train_config(j, "t");
  EXPECT_EQ(c.run.objective.base, "b.json");
  EXPECT_EQ(c.run.objective.fitness, "f.json");
  EXPECT_DOUBLE_EQ(c.run.objective.init_spread, 0.3);
  j["objective"]["init_spread"] = 2.0;
  EXPECT_THROW(parse_train_config(j, "t"), ConfigError);
}

TEST(TrainConfig, GaitSwitchKeys) {
  auto j = base();
  j["objective"] = {{"function", "gait"}, {"parameter_space", "p.json"}, {"switch_from_base", true}};
  auto c = parse_train_config(j, "t");
  EXPECT_TRUE(c.run.objective.switch_from_base);
  EXPECT_DOUBLE_EQ(c.run.objective.switch_turn_rate, 0.3);  // the defaults
  EXPECT_DOUBLE_EQ(c.run.objective.switch_blend_s, 0.5);
  j["objective"]["switch_turn_rate"] = 0.45;
  j["objective"]["switch_blend_s"] = 0.25;
  c = parse_train_config(j, "t");
  EXPECT_DOUBLE_EQ(c.run.objective.switch_turn_rate, 0.45);
  EXPECT_DOUBLE_EQ(c.run.objective.switch_blend_s, 0.25);
  for (const auto& [key, bad] : {std::pair{"switch_turn_rate", -0.1}, std::pair{"switch_blend_s", 6.0}}) {
    auto k = j;
    k["objective"][key] = bad;
    try {
      parse_train_config(k, "t");
      ADD_FAILURE() << key << " = " << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gaitswarm::problem
