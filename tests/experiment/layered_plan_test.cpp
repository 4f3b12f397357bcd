// The layered plan: stages checked as a whole before any is trained, unknown keys rejected.
#include "gaitswarm/experiment/layered.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>

#include "gaitswarm/common/error.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class LayeredPlan : public ::testing::Test {
 protected:
  void SetUp() override { ::setenv("GAITSWARM_CONFIG_DIR", GAITSWARM_SOURCE_DIR "/configs", 1); }
  static json committed() {
    std::ifstream in(GAITSWARM_SOURCE_DIR "/configs/layered.json");
    return json::parse(in);
  }
  /// The ConfigError message of parsing `j`, empty if it parses.
  static std::string error_of(const json& j) {
    try {
      parse_layered_plan(j, "plan.json", "run");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(LayeredPlan, TheCommittedPlanChainsTheValidatedStraightStageIntoTheTurn) {
  const auto plan = parse_layered_plan(committed(), "layered.json", "run");
  ASSERT_EQ(plan.size(), 2U);
  EXPECT_EQ(plan[0].name, "straight");
  ASSERT_TRUE(plan[0].validate);
  EXPECT_EQ(plan[0].validate->candidates, 12);
  EXPECT_EQ(stage_result("run", plan[0]), fs::path("run/straight/validated.json"));
  // "base": "previous" -> the turn stage trains on the straight stage's validated result
  EXPECT_EQ(plan[1].config.at("objective").at("base"), fs::absolute("run/straight/validated.json").string());
  ASSERT_TRUE(plan[1].validate);
  EXPECT_TRUE(plan[1].validate->include_base);
  EXPECT_EQ(plan[1].validate->straight_params, fs::path(fs::absolute("run/straight/validated.json")));
}

TEST_F(LayeredPlan, UnknownKeysAreErrorsNamingTheKey) {
  auto j = committed();
  j["stages"] = 1;
  EXPECT_NE(error_of(j).find("stages"), std::string::npos) << error_of(j);
  j = committed();
  j["layered"][1]["bsae"] = "previous";
  EXPECT_NE(error_of(j).find("bsae"), std::string::npos) << error_of(j);
  EXPECT_NE(error_of(j).find("layered[1]"), std::string::npos) << error_of(j);
}

TEST_F(LayeredPlan, BadStagesAreErrors) {
  auto j = committed();
  j["layered"][0]["base"] = "previous";  // no previous stage
  EXPECT_NE(error_of(j).find("from the second stage on"), std::string::npos) << error_of(j);
  j = committed();
  j["layered"][0]["name"] = "../x";
  EXPECT_NE(error_of(j).find("bad stage name"), std::string::npos) << error_of(j);
  j = committed();
  j["layered"][0].erase("config");
  EXPECT_NE(error_of(j).find("config"), std::string::npos) << error_of(j);
  EXPECT_NE(error_of(json{{"layered", json::array()}}).find("non-empty array"), std::string::npos);
  EXPECT_FALSE(error_of(committed()).size());
}

TEST_F(LayeredPlan, IsLayeredLooksForTheKey) {
  test::TempDir dir("layered");
  std::ofstream(dir / "l.json") << committed();
  std::ofstream(dir / "t.json") << json{{"algorithm", "pclpso"}};
  std::ofstream(dir / "bad.json") << "{";
  EXPECT_TRUE(is_layered(dir / "l.json"));
  EXPECT_FALSE(is_layered(dir / "t.json"));
  EXPECT_FALSE(is_layered(dir / "bad.json"));
  EXPECT_FALSE(is_layered(dir / "missing.json"));
}

}  // namespace
}  // namespace gaitswarm::experiment
