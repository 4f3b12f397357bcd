// The gait objective at the agent's backend seam: search box from the parameter table, the
// initialisation box around the base walk, the start point, best.json's description, and the
// config-path lookup. (Evaluations against a simulator: tests/integration/gait_test.cpp.)
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "agent_client/nao_backend.hpp"
#include "gaitswarm/agent_client/fitness_backend.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::agent_client {
namespace {

namespace fs = std::filesystem;

problem::TrainConfig gait_config(double spread) {
  const nlohmann::json j = {{"algorithm", "pclpso"},
                            {"objective",
                             {{"function", "gait"},
                              {"parameter_space", "configs/walk/parameters.json"},
                              {"base", "configs/walk/default.json"},
                              {"fitness", "configs/fitness/f1.json"},
                              {"init_spread", spread}}},
                            {"max_evaluations", 20},
                            {"swarm", {{"groups", 1}, {"agents_per_group", 2}}}};
  return problem::parse_train_config(j, "test");
}

class NaoBackend : public ::testing::Test {
 protected:
  void SetUp() override { ::setenv("GAITSWARM_CONFIG_DIR", GAITSWARM_SOURCE_DIR "/configs", 1); }
  void TearDown() override { ::unsetenv("GAITSWARM_CONFIG_DIR"); }
};

TEST_F(NaoBackend, BoxIsTheTableAndTheInitBoxSurroundsTheBase) {
  const auto table = walk_engine::load_parameter_table(GAITSWARM_SOURCE_DIR "/configs/walk/parameters.json");
  const auto b = make_backend(gait_config(0.1));
  ASSERT_EQ(b->box().dimension(), 13u);
  ASSERT_EQ(b->parameter_names(), walk_engine::optimised_names());
  const auto start = b->start_point();
  ASSERT_TRUE(start.has_value());
  ASSERT_EQ(start->size(), 13u);
  EXPECT_TRUE(b->box().contains(*start));
  const std::vector<std::string> names = b->parameter_names();
  for (std::size_t i = 0; i < 13; ++i) {
    const std::string& name = names[i];
    const auto spec = std::find_if(table.begin(), table.end(), [&](const auto& s) { return s.name == name; });
    ASSERT_NE(spec, table.end());
    EXPECT_DOUBLE_EQ(b->box().lower[i], spec->lower) << name;
    EXPECT_DOUBLE_EQ(b->box().upper[i], spec->upper) << name;
    const double half = 0.1 * (spec->upper - spec->lower);
    EXPECT_DOUBLE_EQ(b->init_box().lower[i], std::max(spec->lower, (*start)[i] - half)) << name;
    EXPECT_DOUBLE_EQ(b->init_box().upper[i], std::min(spec->upper, (*start)[i] + half)) << name;
    EXPECT_LE(b->init_box().lower[i], (*start)[i]);
    EXPECT_GE(b->init_box().upper[i], (*start)[i]);
  }
}

TEST_F(NaoBackend, SpreadOneIsTheWholeBox) {
  const auto b = make_backend(gait_config(1.0));
  EXPECT_EQ(b->init_box().lower, b->box().lower);
  EXPECT_EQ(b->init_box().upper, b->box().upper);
}

TEST_F(NaoBackend, DescribeGivesUnitsAndRobotType) {
  const auto b = make_backend(gait_config(0.1));
  const auto d = b->describe(*b->start_point());
  EXPECT_EQ(d.at("units").at("step_length"), "m");
  EXPECT_EQ(d.at("units").at("turn_per_step"), "rad");
  EXPECT_EQ(d.at("robot_type"), 0);
  EXPECT_TRUE(b->describe(std::vector<double>(3, 0.0)).is_null());  // wrong size: nothing
  EXPECT_FALSE(d.contains("switch"));  // no switch_from_base: no switch
}

TEST_F(NaoBackend, DescribeRecordsTheSwitchOfALayeredStage) {
  problem::TrainConfig c = gait_config(0.1);
  c.run.objective.switch_from_base = true;
  c.run.objective.switch_turn_rate = 0.4;
  c.run.objective.switch_blend_s = 0.3;
  const auto b = make_backend(c);
  const auto d = b->describe(*b->start_point());
  ASSERT_TRUE(d.contains("switch")) << d.dump();
  EXPECT_DOUBLE_EQ(d.at("switch").at("turn_rate").get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(d.at("switch").at("blend_s").get<double>(), 0.3);
  EXPECT_EQ(d.at("base"), "configs/walk/default.json");  // the straight set
}

TEST_F(NaoBackend, TheDescriptionNamesAndDescribesWithoutABackend) {
  // What master, history and train read from describe_problem is what the backend says.
  for (const bool layered : {false, true}) {
    problem::TrainConfig c = gait_config(0.1);
    c.run.objective.switch_from_base = layered;
    c.run.objective.fitness = "configs/fitness/nowhere.json";  // only an evaluation reads it
    const auto d = describe_problem(c);
    ASSERT_TRUE(d.has_value());
    c.run.objective.fitness = "configs/fitness/f1.json";
    const auto b = make_backend(c);
    EXPECT_EQ(d->names, b->parameter_names());
    EXPECT_EQ(d->describe(*b->start_point()), b->describe(*b->start_point())) << layered;
    EXPECT_EQ(d->describe(*b->start_point()).contains("switch"), layered);
    EXPECT_TRUE(d->describe(std::vector<double>(3, 0.0)).is_null());
  }
  const auto sphere = describe_problem(problem::parse_train_config(
      {{"algorithm", "pclpso"}, {"objective", {{"function", "sphere"}, {"dimension", 2}}}}, "test"));
  ASSERT_TRUE(sphere.has_value());
  EXPECT_EQ(sphere->names, (std::vector<std::string>{"x0", "x1"}));
  EXPECT_TRUE(sphere->describe(std::vector<double>(2, 0.0)).is_null());  // a benchmark has no units
}

TEST_F(NaoBackend, MissingFileIsAConfigError) {
  auto c = gait_config(0.1);
  c.run.objective.fitness = "configs/fitness/missing.json";
  EXPECT_THROW(make_backend(c), ConfigError);
}

}  // namespace
}  // namespace gaitswarm::agent_client

namespace gaitswarm::agent_client {
namespace {

TEST_F(NaoBackend, ATrainingResultAsBaseStartsAtItsParameters) {
  auto c = gait_config(0.1);
  c.run.objective.base = "configs/walk/pclpso_straight.json";  // a best.json of `gaitswarm train`
  const auto b = make_backend(c);
  std::ifstream in(GAITSWARM_SOURCE_DIR "/configs/walk/pclpso_straight.json");
  const auto best = nlohmann::json::parse(in);
  const auto start = b->start_point();
  ASSERT_TRUE(start.has_value());
  const auto names = b->parameter_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    EXPECT_DOUBLE_EQ((*start)[i], best.at("parameters").at(names[i]).get<double>()) << names[i];
}

}  // namespace
}  // namespace gaitswarm::agent_client
