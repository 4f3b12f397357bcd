#include "gaitswarm/fitness/config.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "gaitswarm/common/error.hpp"

namespace gaitswarm::fitness {
namespace {

FitnessConfig parse(const std::string& text) {
  ConfigReader r = ConfigReader::from_string(text, "test.json");
  return read_fitness_config(r);
}

TEST(FitnessConfig, ShippedFilesLoad) {
  const std::string dir = std::string(GAITSWARM_SOURCE_DIR) + "/configs/fitness/";
  const FitnessConfig f1 = load_fitness_config(dir + "f1.json");
  EXPECT_EQ(f1.function, FitnessFunction::F1);
  const FitnessConfig f2 = load_fitness_config(dir + "f2.json");
  EXPECT_EQ(f2.function, FitnessFunction::F2);
  EXPECT_EQ(f2.targets.size(), 2u);
}

TEST(FitnessConfig, DegreesAreConverted) {
  const FitnessConfig c = parse(R"({"fall": {"max_tilt_deg": 45}, "episode": {"start": {"heading_deg": 90}}})");
  EXPECT_NEAR(c.fall.max_tilt, std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(c.episode.start.z(), std::numbers::pi / 2, 1e-12);
}

TEST(FitnessConfig, UnknownKeysAndBoundsAreErrors) {
  EXPECT_THROW(parse(R"({"fitnes": "F1"})"), ConfigError);
  EXPECT_THROW(parse(R"({"zmp": {"wieght": 1}})"), ConfigError);
  EXPECT_THROW(parse(R"({"episode": {"start": {"z": 1}}})"), ConfigError);
  EXPECT_THROW(parse(R"({"function": "F3"})"), ConfigError);
  EXPECT_THROW(parse(R"({"episode": {"trials": 0}})"), ConfigError);
  EXPECT_THROW(parse(R"({"f2": {"targets": []}})"), ConfigError);
  EXPECT_THROW(parse(R"({"f2": {"targets": [{"x": 1}]}})"), ConfigError);  // y required
  EXPECT_THROW(parse(R"({"episode": {"duration": 5, "stop_hold": 5}})"), ConfigError);  // no walk left
  EXPECT_DOUBLE_EQ(parse(R"({"episode": {"duration": 5, "stop_hold": 2}})").episode.stop_hold, 2.0);
  EXPECT_FALSE(to_json(parse("{}")).at("episode").contains("stop_hold"));  // written only when set
  EXPECT_EQ(to_json(parse(R"({"episode": {"stop_hold": 1.5}})")).at("episode").at("stop_hold"), 1.5);
  try {
    parse(R"({"shake": {"threshold": 0.5}})");
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("shake.threshold"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.json"), std::string::npos) << e.what();
  }
}

TEST(FitnessConfig, JsonRoundTrip) {
  FitnessConfig c = parse(R"({"function": "F2", "f1": {"distance_mode": "forward"},
      "f2": {"targets": [{"x": 1, "y": 2}, {"x": 3, "y": -1}, {"x": 0.5, "y": 0}]},
      "episode": {"trials": 3, "start": {"x": -5, "y": 2, "heading_deg": 30}}})");
  ConfigReader again(to_json(c), "roundtrip");
  const FitnessConfig d = read_fitness_config(again);
  EXPECT_EQ(to_json(c), to_json(d));
  EXPECT_EQ(d.function, FitnessFunction::F2);
  EXPECT_EQ(d.distance_mode, DistanceMode::Forward);
  ASSERT_EQ(d.targets.size(), 3u);
  EXPECT_DOUBLE_EQ(d.targets[1].y(), -1.0);
  EXPECT_EQ(d.episode.trials, 3);
  EXPECT_NEAR(d.episode.start.z(), 30 * std::numbers::pi / 180, 1e-12);
}

}  // namespace
}  // namespace gaitswarm::fitness
