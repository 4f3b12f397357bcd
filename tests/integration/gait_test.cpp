// The NAO path end to end with real processes: `gaitswarm eval` on its own `gaitswarm sim`,
// `gaitswarm train` of a gait config (one simulator per agent, the NAO episode backend), and
// `gaitswarm walk` / `eval` reading the best.json that training wrote.
#include <algorithm>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/temp_dir.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class GaitRun : public ::testing::Test {
 protected:
  /// Runs `gaitswarm <args>` from the source tree (configs/ found there); returns the exit code.
  int run(const std::vector<std::string>& args, const std::string& log_name) {
    return gaitswarm::test::run_gaitswarm(args, dir_ / log_name, std::chrono::minutes(5), GAITSWARM_SOURCE_DIR);
  }
  json read(const fs::path& p) {
    std::ifstream in(p);
    EXPECT_TRUE(in.good()) << p;
    return json::parse(in, nullptr, false);
  }
  std::string log(const std::string& name) {
    std::ifstream in(dir_ / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  gaitswarm::test::TempDir dir_{"gait-it"};
};

TEST_F(GaitRun, EvalStraightProtocolOfTheDefaultWalk) {
  const fs::path out = dir_ / "straight.json";
  ASSERT_EQ(run({"eval", "--protocol", "straight", "--trials", "3", "--distance", "5", "--json", out.string(), "--csv",
                 (dir_ / "trials.csv").string()},
                "eval.log"),
            0)
      << log("eval.log");
  const json j = read(out);
  ASSERT_FALSE(j.is_discarded()) << log("eval.log");
  EXPECT_EQ(j.at("protocol"), "straight");
  EXPECT_EQ(j.at("trials").get<int>(), 3);
  EXPECT_EQ(j.at("falls").get<int>(), 0) << j.dump(2);
  // the default walk's speed (docs/walk_engine.md): well above a shuffle, below a sprint
  EXPECT_GT(j.at("mean_speed_mps").get<double>(), 0.25) << j.dump(2);
  EXPECT_LT(j.at("mean_speed_mps").get<double>(), 0.8) << j.dump(2);
  EXPECT_NEAR(j.at("mean_time_s").get<double>() * j.at("mean_speed_mps").get<double>(), 5.0, 0.3) << j.dump(2);
  // one CSV line per trial after the header
  std::ifstream csv(dir_ / "trials.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 4);
}

/// A tiny gait training config (4 evaluations, 1 group of 2 agents; tests raise the budget).
json tiny_stage(const std::string& fitness, int seed) {
  return json{{"algorithm", "pclpso"},
              {"objective",
               {{"function", "gait"},
                {"parameter_space", "configs/walk/parameters.json"},
                {"base", "configs/walk/default.json"},
                {"fitness", fitness},
                {"init_spread", 0.05}}},
              {"max_evaluations", 4},
              {"seed", seed},
              {"swarm", {{"groups", 1}, {"agents_per_group", 2}, {"exchange_period", 1}}},
              {"distributed", {{"retry_s", 30}}}};
}

TEST_F(GaitRun, TrainsAGaitAndTheResultWalks) {
  json cfg = tiny_stage("configs/fitness/f1.json", 3);
  cfg["max_evaluations"] = 8;
  std::ofstream(dir_ / "gait.json") << cfg.dump(2);
  const fs::path runp = dir_ / "run";
  ASSERT_EQ(run({"train", (dir_ / "gait.json").string(), "--out", runp.string()}, "train.log"), 0)
      << log("train.log");
  const json best = read(runp / "best.json");
  ASSERT_FALSE(best.is_discarded());
  EXPECT_EQ(best.at("objective"), "gait");
  ASSERT_EQ(best.at("parameters").size(), 13u) << best.dump(2);
  EXPECT_TRUE(best.at("parameters").contains("step_length"));
  EXPECT_TRUE(best.at("parameters").contains("zmp_offset"));
  EXPECT_EQ(best.at("describe").at("units").at("step_time"), "s");
  EXPECT_GE(best.at("evaluations").get<int>(), 8);
  const double fitness = best.at("fitness").get<double>();
  EXPECT_TRUE(std::isfinite(fitness));
  EXPECT_GT(fitness, 0.5) << "a walk near the defaults covers metres in the 10 s episode";
  // the history has one row per evaluation with the walk's metrics
  std::ifstream hist(runp / "history.csv");
  std::string header;
  std::getline(hist, header);
  EXPECT_NE(header.find("step_length"), std::string::npos) << header;
  int rows = 0;
  for (std::string l; std::getline(hist, l);) ++rows;
  EXPECT_GE(rows, 8);

  // The parameter file is what walk and eval read.
  const fs::path walked = dir_ / "walk.json";
  EXPECT_EQ(run({"walk", "--params", (runp / "best.json").string(), "--distance", "2", "--json", walked.string()},
                "walk.log"),
            0)
      << log("walk.log");
  const json w = read(walked);
  ASSERT_FALSE(w.is_discarded()) << log("walk.log");
  EXPECT_FALSE(w.at("fell").get<bool>());
  EXPECT_GE(w.at("distance_m").get<double>(), 2.0);
  // The walk ends with a stop: the robot comes to a stand and holds it, a little further on.
  EXPECT_TRUE(w.at("stopped_standing").get<bool>()) << w.dump(2);
  EXPECT_GE(w.at("final_distance_m").get<double>(), w.at("distance_m").get<double>() - 0.02) << w.dump(2);
}

// Training is reproducible for a seed: every evaluation of a second run (fresh simulators, other
// wall-clock timing) has the same position and cost, and the best result is the same.
TEST_F(GaitRun, TheSameSeedTrainsTheSameGait) {
  json cfg = tiny_stage("configs/fitness/f1_train.json", 5);
  cfg["max_evaluations"] = 8;
  cfg["objective"]["init_spread"] = 0.1;
  std::ofstream(dir_ / "gait.json") << cfg.dump(2);
  std::vector<std::vector<json>> evals;
  std::vector<json> bests;
  for (const char* name : {"a", "b"}) {
    const fs::path runp = dir_ / name;
    ASSERT_EQ(run({"train", (dir_ / "gait.json").string(), "--out", runp.string()},
                  std::string("train_") + name + ".log"),
              0)
        << log(std::string("train_") + name + ".log");
    std::vector<json> e;
    std::ifstream in(runp / "evaluations_g0.jsonl");
    for (std::string l; std::getline(in, l);) {
      const json j = json::parse(l);
      e.push_back({{"iteration", j.at("iteration")}, {"particle", j.at("particle")}, {"position", j.at("position")},
                   {"cost", j.at("cost")}});
    }
    std::sort(e.begin(), e.end(), [](const json& x, const json& y) {
      return std::pair(x.at("iteration").get<int>(), x.at("particle").get<int>()) <
             std::pair(y.at("iteration").get<int>(), y.at("particle").get<int>());
    });
    evals.push_back(e);
    json best = read(runp / "best.json");
    ASSERT_TRUE(best.contains("fitness") && best.contains("parameters")) << best.dump(2);
    bests.push_back({{"fitness", best.at("fitness")}, {"parameters", best.at("parameters")}});
  }
  ASSERT_GE(evals[0].size(), 8u);
  ASSERT_EQ(evals[1].size(), evals[0].size());
  for (std::size_t i = 0; i < evals[0].size(); ++i) EXPECT_EQ(evals[1][i], evals[0][i]) << "evaluation " << i;
  EXPECT_EQ(bests[1], bests[0]);
}

TEST_F(GaitRun, EvalOfALayeredPairUsesTheSwitchItWasTrainedWith) {
  json turn = read(GAITSWARM_SOURCE_DIR "/configs/walk/layered_turn.json");
  ASSERT_FALSE(turn.is_discarded());
  turn["describe"]["switch"] = {{"turn_rate", 0.45}, {"blend_s", 0.25}};
  std::ofstream(dir_ / "turn.json") << turn.dump(2);
  const auto pair = [&](std::vector<std::string> more) {
    std::vector<std::string> args = {"eval", "--protocol", "turn", "--angles", "45", "--trials", "1", "--distance", "2",
                                     "--params", (dir_ / "turn.json").string(), "--straight-params",
                                     "configs/walk/layered_straight.json"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  ASSERT_EQ(run(pair({"--json", (dir_ / "pair.json").string()}), "pair.log"), 0) << log("pair.log");
  EXPECT_NE(log("pair.log").find("above 0.450 rad/s, 0.25 s blend"), std::string::npos) << log("pair.log");
  const json j = read(dir_ / "pair.json");
  ASSERT_FALSE(j.is_discarded()) << log("pair.log");
  EXPECT_EQ(j.at("trials").get<int>(), 1);
  // the command line overrides what the file says, each option on its own
  ASSERT_EQ(run(pair({"--switch-turn-rate", "0.2"}), "override.log"), 0) << log("override.log");
  EXPECT_NE(log("override.log").find("above 0.200 rad/s, 0.25 s blend"), std::string::npos) << log("override.log");
  // a switch outside its range is a config error (exit 2) naming it
  turn["describe"]["switch"]["turn_rate"] = -1.0;
  std::ofstream(dir_ / "turn.json") << turn.dump(2);
  EXPECT_EQ(run(pair({}), "bad.log"), 2) << log("bad.log");
  EXPECT_NE(log("bad.log").find("describe.switch"), std::string::npos) << log("bad.log");
}

TEST_F(GaitRun, LayeredStagesStartFromThePreviousOptimum) {
  std::ofstream(dir_ / "s1.json") << tiny_stage("configs/fitness/f1.json", 1).dump(2);
  std::ofstream(dir_ / "s2.json") << tiny_stage("configs/fitness/f2.json", 2).dump(2);
  const json layered = {{"layered",
                         {{{"name", "straight"}, {"config", (dir_ / "s1.json").string()}},
                          {{"name", "turn"}, {"config", (dir_ / "s2.json").string()}, {"base", "previous"}}}}};
  std::ofstream(dir_ / "layered.json") << layered.dump(2);
  const fs::path runp = dir_ / "run";
  ASSERT_EQ(run({"train", (dir_ / "layered.json").string(), "--out", runp.string()}, "train.log"), 0)
      << log("train.log");
  const json summary = read(runp / "layered.json");
  ASSERT_EQ(summary.at("stages").size(), 2u) << summary.dump(2);
  EXPECT_EQ(summary.at("stages")[0].at("name"), "straight");
  EXPECT_EQ(summary.at("stages")[1].at("name"), "turn");
  const json best1 = read(runp / "straight" / "best.json");
  const json best2 = read(runp / "turn" / "best.json");
  EXPECT_EQ(best2.at("describe").at("base").get<std::string>(), fs::absolute(runp / "straight" / "best.json").string());
  // particle 0 of group 0 of stage 2 starts exactly at stage 1's optimum
  std::ifstream journal(runp / "turn" / "evaluations_g0.jsonl");
  bool found = false;
  for (std::string line; std::getline(journal, line);) {
    const json e = json::parse(line, nullptr, false);
    if (e.is_discarded() || e.value("particle", -1) != 0 || e.value("iteration", -1) != 0) continue;
    found = true;
    const auto names = best1.at("parameters");
    const auto& pos = e.at("position");
    ASSERT_EQ(pos.size(), 13u);
    EXPECT_DOUBLE_EQ(pos[0].get<double>(), names.at("step_length").get<double>());
  }
  EXPECT_TRUE(found) << "no first evaluation of particle 0 in stage 2";
  // a finished layered run resumes without training again
  ASSERT_EQ(run({"train", "--resume", runp.string()}, "resume.log"), 0) << log("resume.log");
  EXPECT_NE(log("resume.log").find("finished already"), std::string::npos) << log("resume.log");
}

TEST_F(GaitRun, LayeredValidationPicksTheCandidateWithFewestFalls) {
  std::ofstream(dir_ / "s1.json") << tiny_stage("configs/fitness/f1.json", 3).dump(2);
  std::ofstream(dir_ / "s2.json") << tiny_stage("configs/fitness/f2.json", 4).dump(2);
  const json validate = {{"candidates", 3}, {"trials", 2}, {"protocol", "straight"}};
  json layered = {{"layered",
                   {{{"name", "straight"}, {"config", (dir_ / "s1.json").string()}, {"validate", validate}},
                    {{"name", "turn"}, {"config", (dir_ / "s2.json").string()}, {"base", "previous"}}}}};
  // a bad validate block is a config error (exit 2) naming the key, before anything is trained
  json bad = layered;
  bad["layered"][0]["validate"]["trials"] = 0;
  std::ofstream(dir_ / "bad.json") << bad.dump(2);
  EXPECT_EQ(run({"train", (dir_ / "bad.json").string(), "--out", (dir_ / "badrun").string()}, "bad.log"), 2);
  EXPECT_NE(log("bad.log").find("validate.trials"), std::string::npos) << log("bad.log");
  EXPECT_FALSE(fs::exists(dir_ / "badrun" / "straight"));

  std::ofstream(dir_ / "layered.json") << layered.dump(2);
  const fs::path runp = dir_ / "run";
  ASSERT_EQ(run({"train", (dir_ / "layered.json").string(), "--out", runp.string()}, "train.log"), 0)
      << log("train.log");
  const json v = read(runp / "straight" / "validated.json");
  const auto& cands = v.at("validation").at("candidates");
  ASSERT_GE(cands.size(), 1u);
  ASSERT_LE(cands.size(), 3u);
  int min_falls = 1 << 30;
  for (const auto& c : cands) {
    EXPECT_EQ(c.at("trials").get<int>(), 2);
    min_falls = std::min(min_falls, c.at("falls").get<int>());
  }
  const auto& chosen = cands.at(v.at("validation").at("chosen_rank").get<std::size_t>());
  EXPECT_EQ(chosen.at("falls").get<int>(), min_falls);
  EXPECT_EQ(v.at("parameters"), chosen.at("parameters"));
  // candidates are distinct rows of the history, best training fitness first
  for (std::size_t i = 1; i < cands.size(); ++i) {
    EXPECT_LE(cands[i].at("training_fitness").get<double>(), cands[i - 1].at("training_fitness").get<double>());
    EXPECT_NE(cands[i].at("parameters"), cands[i - 1].at("parameters"));
  }
  // stage 2 starts from the validated set, and the summary names it
  const json best2 = read(runp / "turn" / "best.json");
  EXPECT_EQ(best2.at("describe").at("base").get<std::string>(), fs::absolute(runp / "straight" / "validated.json").string());
  const json summary = read(runp / "layered.json");
  EXPECT_EQ(summary.at("stages")[0].at("validated").get<std::string>(), (runp / "straight" / "validated.json").string());
  EXPECT_EQ(summary.at("stages")[0].at("validation").at("falls").get<int>(), min_falls);
  // a resumed finished run keeps the validation
  const auto before = read(runp / "straight" / "validated.json");
  ASSERT_EQ(run({"train", "--resume", runp.string()}, "resume.log"), 0) << log("resume.log");
  EXPECT_NE(log("resume.log").find("validated already"), std::string::npos) << log("resume.log");
  EXPECT_EQ(read(runp / "straight" / "validated.json"), before);
}

TEST_F(GaitRun, LayeredTurnValidationKeepsTheStraightSetUnlessATurningSetBeatsIt) {
  std::ofstream(dir_ / "s1.json") << tiny_stage("configs/fitness/f1.json", 5).dump(2);
  json s2 = tiny_stage("configs/fitness/f2.json", 6);
  s2["objective"]["switch_from_base"] = true;
  s2["objective"]["switch_turn_rate"] = 0.35;
  std::ofstream(dir_ / "s2.json") << s2.dump(2);
  const json validate = {{"candidates", 2}, {"trials", 1}, {"protocol", "turn"}, {"include_base", true}};
  json layered = {{"layered",
                   {{{"name", "straight"}, {"config", (dir_ / "s1.json").string()}},
                    {{"name", "turn"}, {"config", (dir_ / "s2.json").string()}, {"base", "previous"}, {"validate", validate}}}}};
  // include_base needs a stage that switches from its base
  json bad = layered;
  bad["layered"][1]["config"] = (dir_ / "s1.json").string();
  std::ofstream(dir_ / "bad.json") << bad.dump(2);
  EXPECT_EQ(run({"train", (dir_ / "bad.json").string(), "--out", (dir_ / "badrun").string()}, "bad.log"), 2);
  EXPECT_NE(log("bad.log").find("include_base"), std::string::npos) << log("bad.log");

  std::ofstream(dir_ / "layered.json") << layered.dump(2);
  const fs::path runp = dir_ / "run";
  ASSERT_EQ(run({"train", (dir_ / "layered.json").string(), "--out", runp.string()}, "train.log"), 0)
      << log("train.log");
  const json straight = read(runp / "straight" / "best.json");
  const json v = read(runp / "turn" / "validated.json");
  const auto& val = v.at("validation");
  const auto& cands = val.at("candidates");
  ASSERT_GE(cands.size(), 2u) << val.dump(2);
  // the last row is the straight set (rank -1), with stage 1's parameters
  const auto& base = cands.back();
  EXPECT_EQ(base.at("rank").get<int>(), -1);
  EXPECT_TRUE(base.value("base", false));
  EXPECT_TRUE(base.at("training_fitness").is_null());
  for (const auto& [name, value] : straight.at("parameters").items())
    EXPECT_NEAR(base.at("parameters").at(name).get<double>(), value.get<double>(), 1e-12) << name;
  for (const auto& c : cands) EXPECT_EQ(c.at("trials").get<int>(), 4);  // one per angle
  // the chosen row: fewest falls, then errors, then the fastest
  const auto& chosen = cands.at(val.at("chosen_index").get<std::size_t>());
  for (const auto& c : cands) {
    EXPECT_LE(chosen.at("falls").get<int>(), c.at("falls").get<int>());
    if (c.at("falls") == chosen.at("falls") && c.at("errors") == chosen.at("errors")) {
      EXPECT_GE(chosen.at("mean_speed_mps").get<double>(), c.at("mean_speed_mps").get<double>());
    }
  }
  EXPECT_EQ(val.at("chosen_base").get<bool>(), chosen.value("base", false));
  EXPECT_EQ(v.at("parameters"), chosen.at("parameters"));
  ASSERT_EQ(v.at("position").size(), 13u);  // the chosen vector, not best.json's
  for (const auto& [name, value] : chosen.at("parameters").items())
    EXPECT_NE(std::find(v.at("position").begin(), v.at("position").end(), value), v.at("position").end()) << name;
  EXPECT_EQ(v.at("describe").at("switch").at("turn_rate").get<double>(), 0.35);
  const json summary = read(runp / "layered.json");
  EXPECT_EQ(summary.at("stages")[1].at("validation").at("chosen_base"), val.at("chosen_base"));
}

}  // namespace
