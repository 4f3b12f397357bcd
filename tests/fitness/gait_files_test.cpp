// The one config-path resolver and the gait parameter file rule (describe.base chains).
#include "gaitswarm/fitness/gait_files.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gaitswarm/common/error.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::fitness {
namespace {

namespace fs = std::filesystem;
namespace we = walk_engine;

class GaitFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("GAITSWARM_CONFIG_DIR", GAITSWARM_SOURCE_DIR "/configs", 1);
    table_ = we::load_parameter_table(GAITSWARM_SOURCE_DIR "/configs/walk/parameters.json");
    default_ = we::load_walk_parameters(GAITSWARM_SOURCE_DIR "/configs/walk/default.json", table_);
  }
  std::vector<we::ParameterSpec> table_;
  we::WalkParameters default_;
};

TEST_F(GaitFiles, ConfigPathsResolveInTheConfigDirectory) {
  // from another working directory, "configs/..." is found in GAITSWARM_CONFIG_DIR
  test::TempDir dir("gait_files");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir.path());
  EXPECT_TRUE(fs::exists(resolve_config_path("configs/walk/default.json")));
  EXPECT_TRUE(fs::exists(resolve_config_path("walk/parameters.json")));
  EXPECT_THROW(resolve_config_path("configs/walk/no-such-file.json"), ConfigError);
  EXPECT_THROW(resolve_config_path("/no/such/file.json"), ConfigError);
  fs::current_path(cwd);
}

TEST_F(GaitFiles, CommittedResultsAreTheSameOnTheirBaseAsOnTheDefaultWalk) {
  // Every committed training result sets all optimised parameters, so its describe.base (a
  // straight stage under a turn stage) changes nothing: eval and walk, which used to overlay
  // on default.json, read the same walk as training does.
  int results = 0;
  for (const auto& e : fs::directory_iterator(GAITSWARM_SOURCE_DIR "/configs/walk")) {
    std::ifstream in(e.path());
    const auto j = nlohmann::json::parse(in);
    if (!j.contains("parameters") || !j.at("parameters").is_object()) continue;  // walk configs, parameter tables
    ++results;
    const auto on_base = load_gait_file(e.path().string(), table_);
    const auto on_default = we::load_walk_parameter_file(e.path(), default_, table_);
    EXPECT_EQ(we::to_vector(on_base), we::to_vector(on_default)) << e.path();
    EXPECT_EQ(on_base.robot_type, on_default.robot_type) << e.path();
  }
  EXPECT_GE(results, 5);
}

TEST_F(GaitFiles, AResultOverlaysTheWalkOfItsBase) {
  test::TempDir dir("gait_files");
  we::WalkParameters stage1 = default_;
  std::vector<double> x = we::to_vector(stage1);
  const auto names = we::optimised_names();
  // stage 1: one optimised value moved; stage 2 names stage 1 as its base and moves another
  const auto spec = [&](std::size_t i) {
    return *std::find_if(table_.begin(), table_.end(), [&](const auto& s) { return s.name == names[i]; });
  };
  const double v0 = 0.5 * (spec(0).lower + spec(0).upper), v1 = 0.25 * spec(1).lower + 0.75 * spec(1).upper;
  const fs::path s1 = dir.path() / "stage1.json", s2 = dir.path() / "stage2.json";
  std::ofstream(s1) << nlohmann::json{{"parameters", {{names[0], v0}}}, {"describe", {{"base", "configs/walk/default.json"}}}};
  std::ofstream(s2) << nlohmann::json{{"parameters", {{names[1], v1}}}, {"describe", {{"base", s1.string()}}}};
  const auto w = we::to_vector(load_gait_file(s2.string(), table_));
  x[0] = v0;
  x[1] = v1;
  EXPECT_EQ(w, x);
  // a plain overlay goes on the default walk
  const fs::path plain = dir.path() / "plain.json";
  std::ofstream(plain) << nlohmann::json{{names[1], v1}};
  x[0] = we::to_vector(default_)[0];
  EXPECT_EQ(we::to_vector(load_gait_file(plain.string(), table_)), x);
}

TEST_F(GaitFiles, TheSwitchATurnSetWasTrainedWith) {
  const auto sw = read_gait_switch("configs/walk/layered_turn.json");
  ASSERT_TRUE(sw);
  EXPECT_DOUBLE_EQ(sw->first, 0.3);   // turn_rate, rad/s
  EXPECT_DOUBLE_EQ(sw->second, 0.5);  // blend_s
  EXPECT_FALSE(read_gait_switch("configs/walk/layered_straight.json"));
  EXPECT_FALSE(read_gait_switch(""));
  EXPECT_FALSE(read_gait_switch("configs/walk/no-such-file.json"));
  test::TempDir dir("gait_files");
  std::ofstream(dir / "bad.json") << nlohmann::json{{"describe", {{"switch", {{"turn_rate", 20.0}, {"blend_s", 0.5}}}}}};
  EXPECT_THROW(read_gait_switch((dir / "bad.json").string()), ConfigError);
}

TEST_F(GaitFiles, ABaseLoopIsAnError) {
  test::TempDir dir("gait_files");
  const fs::path a = dir.path() / "a.json";
  std::ofstream(a) << nlohmann::json{{"parameters", nlohmann::json::object()}, {"describe", {{"base", a.string()}}}};
  EXPECT_THROW(load_gait_file(a.string(), table_), ConfigError);
}

}  // namespace
}  // namespace gaitswarm::fitness
