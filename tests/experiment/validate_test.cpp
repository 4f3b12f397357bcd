// validate_stage on a stage directory written here (best.json and a history.csv of five rows):
// the best distinct candidates are tried on the protocol in this build's `gaitswarm sim` (fast
// physics, one trial each) and the one with the fewest falls, then errors, then the highest
// speed is written as validated.json. Also the "validate" options of a layered stage.
#include "gaitswarm/experiment/validate.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
namespace we = walk_engine;

const std::string kTable = GAITSWARM_SOURCE_DIR "/configs/walk/parameters.json";
const std::string kBase = GAITSWARM_SOURCE_DIR "/configs/walk/default.json";

class Validate : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("GAITSWARM_CONFIG_DIR", GAITSWARM_SOURCE_DIR "/configs", 1);
    table_ = we::load_parameter_table(kTable);
    names_ = we::table_names(table_);
    base_ = we::to_vector(we::load_walk_parameters(kBase, table_), table_);
  }

  /// A history row: training fitness `fitness` (empty: not evaluated) at `x`.
  std::string row(const std::string& fitness, const std::vector<double>& x) const {
    std::ostringstream os;
    os.precision(17);
    os << "0,0,0,0,0," << fitness << "," << (fitness.empty() ? "" : "-" + fitness);
    for (const double v : x) os << "," << v;
    return os.str() + "\n";
  }
  std::vector<double> with(const std::string& name, double value) const {
    std::vector<double> x = base_;
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) x[i] = value;
    return x;
  }

  /// best.json and history.csv of a finished straight stage.
  void write_stage() const {
    const json best = {{"config", {{"objective", {{"function", "gait"}, {"parameter_space", kTable}}}}},
                       {"describe", {{"base", kBase}, {"robot_type", 0}}},
                       {"fitness", 2.0},
                       {"cost", -2.0},
                       {"parameters", json::object()},
                       {"position", base_}};
    dir_.write("best.json", best.dump(2));
    std::string csv = "time,group,agent,particle,iteration,fitness,cost";
    for (const auto& n : names_) csv += "," + n;
    csv += "\n" + row("2", base_) + row("1.9", base_)  // the same point twice: one candidate
           + row("", with("step_length", 0.05))         // not evaluated: no candidate
           + row("1.5", with("step_length", 0.06)) + row("1", with("step_length", 0.04));
    dir_.write("history.csv", csv);
  }

  ValidateOptions options() const {
    ValidateOptions o;
    o.candidates = 2;
    o.trials = 1;
    o.physics = "fast";
    o.workers = 2;
    o.executable = GAITSWARM_BINARY;  // the simulators are this build's gaitswarm sim
    return o;
  }

  test::TempDir dir_{"validate"};
  std::vector<we::ParameterSpec> table_;
  std::vector<std::string> names_;
  std::vector<double> base_;
};

TEST_F(Validate, ChoosesAmongTheBestDistinctCandidatesByFallsErrorsAndSpeed) {
  write_stage();
  const fs::path file = validate_stage(dir_.path(), options());
  ASSERT_EQ(file, dir_ / "validated.json");
  const json v = json::parse(read_file(file));
  const json& cands = v.at("validation").at("candidates");
  ASSERT_EQ(cands.size(), 2U) << cands.dump(1);
  // The best row, then the best row that is another point (the duplicate and the row without a
  // fitness are no candidates).
  EXPECT_EQ(cands[0].at("rank"), 0);
  EXPECT_DOUBLE_EQ(cands[0].at("training_fitness").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(cands[0].at("parameters").at("step_length").get<double>(), base_[0]);
  EXPECT_EQ(cands[1].at("rank"), 1);
  EXPECT_DOUBLE_EQ(cands[1].at("training_fitness").get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(cands[1].at("parameters").at("step_length").get<double>(), 0.06);
  for (const auto& c : cands) EXPECT_EQ(c.at("trials"), 1) << c.dump();

  // The chosen one: no other has fewer falls, or as few and fewer errors, or both and more speed.
  const int chosen = v.at("validation").at("chosen_index").get<int>();
  ASSERT_TRUE(chosen == 0 || chosen == 1);
  const json& c = cands[static_cast<std::size_t>(chosen)];
  const json& other = cands[static_cast<std::size_t>(1 - chosen)];
  const auto key = [](const json& x) {
    return std::make_tuple(x.at("falls").get<int>(), x.at("errors").get<int>(), -x.at("mean_speed_mps").get<double>());
  };
  EXPECT_LE(key(c), key(other)) << cands.dump(1);
  if (key(c) == key(other)) {
    EXPECT_EQ(chosen, 0) << "ties keep the training order";
  }
  EXPECT_EQ(v.at("validation").at("chosen_rank"), c.at("rank"));
  EXPECT_FALSE(v.at("validation").at("chosen_base").get<bool>());

  // validated.json is best.json with the chosen candidate's values.
  EXPECT_EQ(v.at("parameters"), c.at("parameters"));
  ASSERT_EQ(v.at("position").size(), names_.size());
  for (std::size_t i = 0; i < names_.size(); ++i)
    EXPECT_DOUBLE_EQ(v.at("position")[i].get<double>(), c.at("parameters").at(names_[i]).get<double>()) << names_[i];
  EXPECT_DOUBLE_EQ(v.at("fitness").get<double>(), c.at("training_fitness").get<double>());
  EXPECT_DOUBLE_EQ(v.at("cost").get<double>(), -c.at("training_fitness").get<double>());
  EXPECT_EQ(v.at("describe").at("base"), kBase);
  EXPECT_EQ(v.at("validation").at("physics"), "fast");
}

TEST_F(Validate, AStageWithoutAnEvaluatedRowIsAnError) {
  write_stage();
  std::string csv = "time,group,agent,particle,iteration,fitness,cost";
  for (const auto& n : names_) csv += "," + n;
  dir_.write("history.csv", csv + "\n" + row("", base_));
  EXPECT_THROW(validate_stage(dir_.path(), options()), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "validated.json"));
}

TEST(ValidateOptions, ReadsEveryKeyAndRejectsUnknownOnes) {
  const ValidateOptions o = parse_validate_options(
      {{"candidates", 3}, {"trials", 7}, {"protocol", "turn"}, {"workers", 1}, {"seed", 9}, {"include_base", true}},
      "plan.json: layered[1]");
  EXPECT_EQ(o.candidates, 3);
  EXPECT_EQ(o.trials, 7);
  EXPECT_EQ(o.protocol, fitness::Protocol::Turn);
  EXPECT_EQ(o.workers, 1);
  EXPECT_EQ(o.seed, 9U);
  EXPECT_TRUE(o.include_base);
  EXPECT_EQ(parse_validate_options(json::object(), "x").candidates, ValidateOptions{}.candidates);
  try {
    parse_validate_options({{"trails", 7}}, "plan.json: layered[1]");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("trails"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_validate_options({{"protocol", "zigzag"}}, "x"), ConfigError);
  EXPECT_THROW(parse_validate_options({{"candidates", 0}}, "x"), ConfigError);
}

}  // namespace
}  // namespace gaitswarm::experiment
