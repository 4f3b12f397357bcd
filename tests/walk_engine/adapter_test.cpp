#include "gaitswarm/walk_engine/perception_adapter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "support/traces.hpp"
#include "support/temp_dir.hpp"

namespace we = gaitswarm::walk_engine;
namespace sp = gaitswarm::simspark;
namespace nao = gaitswarm::nao;

namespace {
const std::string kSource = GAITSWARM_SOURCE_DIR;
}  // namespace

// Recorded rcssserver3d frames of the head sweep (beam heading 0): myorien includes the neck yaw,
// so the adapter's torso yaw must stay at the beam heading while the head turns.
TEST(PerceptionAdapter, RecordedHeadSweepGivesTorsoYawAndFeet) {
  int checked = 0, turned = 0;
  we::SensorData prev;
  bool have_prev = false;
  for (const auto& r : gaitswarm::test::fixture_trace("head_sweep")) {
    if (!r.recv || r.cycle < 60) continue;
    const auto p = sp::parse_perception(*r.recv);
    ASSERT_TRUE(p.has_value());
    const we::SensorData s = we::to_sensor_data(*p, have_prev ? &prev : nullptr);
    EXPECT_DOUBLE_EQ(s.time, *p->time);
    EXPECT_TRUE(s.left_foot.present && s.right_foot.present);
    EXPECT_NEAR(s.left_foot.force.z() + s.right_foot.force.z(), 45.18, 1.0);  // robot weight
    const double head = s.joints[static_cast<std::size_t>(nao::index(nao::Joint::HeadYaw))];
    if (s.torso_yaw) {
      EXPECT_NEAR(*s.torso_yaw, 0.0, 0.01) << "head yaw " << head;
      ASSERT_TRUE(s.torso_position.has_value());
      EXPECT_NEAR(s.torso_position->z(), 0.54 - we::kHeadAboveTorso, 0.02);
      ++checked;
      if (std::abs(head) > 0.05) ++turned;
    }
    prev = s;
    have_prev = true;
  }
  EXPECT_GT(checked, 10);
  EXPECT_GT(turned, 5);
}

TEST(PerceptionAdapter, AbsentPartsKeepThePreviousValues) {
  sp::Perception p;
  p.time = 1.0;
  we::SensorData first = we::to_sensor_data(p);
  EXPECT_DOUBLE_EQ(first.acc.z(), 9.81);
  EXPECT_FALSE(first.torso_yaw.has_value());
  first.joints[3] = 0.25;
  first.gyro = Eigen::Vector3d(1, 2, 3);
  p.time = 1.02;
  const we::SensorData next = we::to_sensor_data(p, &first);
  EXPECT_DOUBLE_EQ(next.joints[3], 0.25);
  EXPECT_DOUBLE_EQ(next.gyro.y(), 2.0);
  EXPECT_DOUBLE_EQ(next.time, 1.02);
}

TEST(ParameterFiles, AcceptsWalkConfigTrainingResultAndPlainObject) {
  const auto table = we::load_parameter_table(kSource + "/configs/walk/parameters.json");
  const auto base = we::load_walk_parameters(kSource + "/configs/walk/default.json", table);
  const gaitswarm::test::TempDir dir("walk-params");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const auto best = we::load_walk_parameter_file(
      write("best.json", R"({"run_id": "r1", "cost": -3.5, "parameters": {"step_length": 0.1, "step_time": 0.2}})"), base, table);
  EXPECT_DOUBLE_EQ(best.step_length, 0.1);
  EXPECT_DOUBLE_EQ(best.step_time, 0.2);
  EXPECT_DOUBLE_EQ(best.hip_height, base.hip_height);                  // untouched
  EXPECT_DOUBLE_EQ(best.gyro_roll_gain, base.gyro_roll_gain);          // fixed ones from the base
  const auto plain = we::load_walk_parameter_file(write("plain.json", R"({"swing_height": 0.03})"), base, table);
  EXPECT_DOUBLE_EQ(plain.swing_height, 0.03);
  const auto full = we::load_walk_parameter_file(kSource + "/configs/walk/default.json", base, table);
  EXPECT_DOUBLE_EQ(full.step_length, base.step_length);
  EXPECT_THROW(we::load_walk_parameter_file(write("typo.json", R"({"step_lenght": 0.1})"), base, table),
               gaitswarm::ConfigError);
  EXPECT_THROW(we::load_walk_parameter_file(write("range.json", R"({"parameters": {"step_length": 0.5}})"), base, table),
               gaitswarm::ConfigError);
  // A result trained with extension rows, read through the 13-row table: the extension values
  // apply within their documented ranges; outside them, or unknown fixed names, are errors.
  const auto ext = we::load_walk_parameter_file(
      write("ext.json", R"({"parameters": {"step_length": 0.1, "velocity_feedforward": 0.4, "double_support_time": 0.03}})"),
      base, table);
  EXPECT_DOUBLE_EQ(ext.velocity_feedforward, 0.4);
  EXPECT_DOUBLE_EQ(ext.double_support_time, 0.03);
  EXPECT_DOUBLE_EQ(ext.step_length, 0.1);
  EXPECT_THROW(we::load_walk_parameter_file(write("ext_range.json", R"({"parameters": {"velocity_feedforward": 2}})"), base,
                                            table),
               gaitswarm::ConfigError);
  EXPECT_THROW(we::load_walk_parameter_file(write("ext_fixed.json", R"({"parameters": {"stop_time": 0.2}})"), base, table),
               gaitswarm::ConfigError);
}
