// The run config of the daemons: the optional "distributed" and "simulator" sections.
#include <gtest/gtest.h>

#include "gaitswarm/agent_client/train_config.hpp"
#include "gaitswarm/common/error.hpp"

namespace gaitswarm::agent_client {
namespace {

nlohmann::json base() {
  return {{"algorithm", "pclpso"}, {"objective", {{"function", "sphere"}, {"dimension", 3}}}, {"max_evaluations", 100}};
}

TEST(TrainConfig, SimulatorSectionDefaultsAndValues) {
  EXPECT_EQ(parse_train_config(base(), "t").simulator.physics, "fast");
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

}  // namespace
}  // namespace gaitswarm::agent_client
