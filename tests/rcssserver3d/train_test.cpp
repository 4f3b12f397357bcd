// A short `gaitswarm train` whose simulators are real rcssserver3d servers, started by train
// itself through the launcher (`"simulator": {"rcssserver3d": LAUNCHER}`: one per agent, on free
// ports, stopped with SIGINT then SIGKILL). Label: rcssserver3d.
#include <gtest/gtest.h>
#include <signal.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/rcssserver3d.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using RealServerTrain = gaitswarm::test::RealServerTest;

TEST_F(RealServerTrain, FourEvaluationsOnTwoServersWithoutAFailedEvaluation) {
  const fs::path src(GAITSWARM_SOURCE_DIR);
  // configs/fitness/f1_train.json with one 5 s trial per evaluation
  json fitness = json::parse(std::ifstream(src / "configs/fitness/f1_train.json"));
  fitness["episode"]["trials"] = 1;
  fitness["episode"]["duration"] = 5.0;
  std::ofstream(dir_ / "fitness.json") << fitness.dump(2);
  // configs/quickstart.json's shape: pclpso, 1 group x 2 agents, 4 evaluations
  const json cfg = {{"algorithm", "pclpso"},
                    {"objective",
                     {{"function", "gait"},
                      {"parameter_space", (src / "configs/walk/parameters.json").string()},
                      {"base", (src / "configs/walk/default.json").string()},
                      {"fitness", (dir_ / "fitness.json").string()},
                      {"init_spread", 0.1}}},
                    {"max_evaluations", 4},
                    {"seed", 1},
                    {"swarm", {{"groups", 1}, {"agents_per_group", 2}, {"exchange_period", 2}}},
                    {"simulator", {{"rcssserver3d", launcher_.string()}}},
                    {"distributed", {{"retry_s", 60}}}};
  std::ofstream(dir_ / "config.json") << cfg.dump(2);
  const fs::path run = dir_ / "run";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = run_gaitswarm("train", {"train", (dir_ / "config.json").string(), "--out", run.string()},
                               std::chrono::seconds(240));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(rc, 0) << out("train") << err("train");

  const json best = json::parse(gaitswarm::test::slurp(run / "best.json"), nullptr, false);
  ASSERT_TRUE(best.is_object()) << "no best.json\n" << err("train");
  EXPECT_EQ(best.at("objective"), "gait") << best.dump(2);
  EXPECT_GE(best.at("evaluations").get<int>(), 4) << best.dump(2);
  EXPECT_TRUE(std::isfinite(best.at("fitness").get<double>())) << best.dump(2);

  // Both agents evaluated, none failed; both simulators were the launcher's real servers.
  ASSERT_TRUE(fs::is_directory(run / "logs"));
  int agent_logs = 0, server_logs = 0;
  for (const auto& e : fs::directory_iterator(run / "logs")) {
    const std::string name = e.path().filename().string();
    const std::string text = gaitswarm::test::slurp(e.path());
    EXPECT_EQ(text.find("evaluation failed"), std::string::npos) << name << ":\n" << text;
    if (name.rfind("agent", 0) == 0) ++agent_logs;
    if (name.rfind("sim", 0) == 0) {
      ++server_logs;
      EXPECT_NE(text.find("(training profile)"), std::string::npos) << name << ":\n" << text;
    }
  }
  EXPECT_EQ(agent_logs, 2);
  EXPECT_EQ(server_logs, 2);

  // The history holds the evaluations; no process train started outlives it.
  std::ifstream hist(run / "history.csv");
  int rows = -1;  // header
  for (std::string l; std::getline(hist, l);) ++rows;
  EXPECT_GE(rows, 4);
  const json procs = json::parse(gaitswarm::test::slurp(run / "processes.json"), nullptr, false);
  ASSERT_TRUE(procs.is_object());
  for (const auto& [name, p] : procs.items()) {
    const pid_t pid = p.at("pid").get<pid_t>();
    EXPECT_TRUE(pid <= 0 || (::kill(pid, 0) != 0 && errno == ESRCH)) << name << " (pid " << pid << ") still runs";
  }
  std::printf("train: %d evaluations, best fitness %.4f, %.1f s\n", best.at("evaluations").get<int>(),
              best.at("fitness").get<double>(), wall);
}

}  // namespace
