// run_train in process on a benchmark function (sphere: the daemons it supervises finish in
// seconds): the run directory it leaves, a resume of the finished run, a config error.
#include "gaitswarm/experiment/train.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/report/csv.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// pclpso on the 3-dimensional sphere: 2 groups x 2 agents, 120 evaluations.
json sphere_config() {
  return {{"algorithm", "pclpso"},
          {"objective", {{"function", "sphere"}, {"dimension", 3}}},
          {"max_evaluations", 120},
          {"seed", 5},
          {"swarm", {{"groups", 2}, {"agents_per_group", 2}, {"exchange_period", 2}}},
          {"distributed", {{"retry_s", 20}}}};
}

TrainOptions options(const test::TempDir& dir) {
  TrainOptions o;
  o.config = (dir / "config.json").string();
  o.out = (dir / "run").string();
  o.executable = GAITSWARM_BINARY;  // the daemons are this build's gaitswarm, not the test binary
  o.max_restarts = 2;
  return o;
}

TEST(RunTrain, ASphereRunLeavesBestHistoryAndProcesses) {
  ::unsetenv("GAITSWARM_TOKEN");
  test::TempDir dir("train");
  dir.write("config.json", sphere_config().dump(2));
  ASSERT_EQ(run_train(options(dir)), 0) << read_file(dir / "run/logs/master.log");
  EXPECT_FALSE(train_interrupted());
  const fs::path run = dir / "run";
  EXPECT_EQ(json::parse(read_file(run / "config.json")), sphere_config());

  // best.json: a point of the box whose sphere value is its cost.
  const json best = json::parse(read_file(run / "best.json"));
  EXPECT_EQ(best.at("stop_reason"), "evaluation budget");
  EXPECT_GE(best.at("evaluations").get<int>(), 120);
  ASSERT_EQ(best.at("parameters").size(), 3U);
  double sum_sq = 0;
  for (const std::string n : {"x0", "x1", "x2"}) sum_sq += std::pow(best.at("parameters").at(n).get<double>(), 2);
  EXPECT_NEAR(sum_sq, best.at("cost").get<double>(), 1e-9 * std::max(1.0, sum_sq));

  // history.csv: every evaluation of both groups' journals; best.json's cost is one of them
  // (a lower one may come after the last exchange).
  const report::CsvTable history = report::read_csv(run / "history.csv");
  ASSERT_TRUE(history.column("x2") && history.column("cost") && history.column("group"));
  EXPECT_GE(history.rows.size(), 120U);
  double lowest = INFINITY;
  bool group1 = false, has_best = false;
  for (const auto& row : history.rows) {
    const double cost = *report::parse_number(row[*history.column("cost")]);
    lowest = std::min(lowest, cost);
    has_best = has_best || cost == best.at("cost").get<double>();
    group1 = group1 || row[*history.column("group")] == "1";
  }
  EXPECT_TRUE(has_best) << best.at("cost");
  EXPECT_LE(lowest, best.at("cost").get<double>());
  EXPECT_TRUE(group1);

  // processes.json: the topology, one entry a process; a new token only its owner reads.
  const json pids = json::parse(read_file(run / "processes.json"));
  for (const std::string p : {"master", "swap0", "swap1", "agent0.0", "agent0.1", "agent1.0", "agent1.1"})
    EXPECT_TRUE(pids.contains(p)) << p << " in " << pids.dump();
  EXPECT_FALSE(pids.contains("sim0.0"));  // a benchmark function needs no simulator
  struct stat st {};
  ASSERT_EQ(::stat((run / "token").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600U);

  // A resume of the finished run starts nothing and leaves the results as they are.
  const std::string best_text = read_file(run / "best.json"), history_text = read_file(run / "history.csv");
  TrainOptions again = options(dir);
  again.config.clear();
  again.resume = run.string();
  EXPECT_EQ(run_train(again), 0);
  EXPECT_EQ(read_file(run / "best.json"), best_text);
  EXPECT_EQ(read_file(run / "history.csv"), history_text);
}

TEST(RunTrain, AConfigErrorLeavesNoRunDirectory) {
  test::TempDir dir("train");
  json cfg = sphere_config();
  cfg["algorithm"] = "cmaes";  // a baseline: compare runs those, not the daemons
  dir.write("config.json", cfg.dump(2));
  try {
    run_train(options(dir));
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("clpso or pclpso"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "run"));

  TrainOptions o = options(dir);
  o.config.clear();
  EXPECT_THROW(run_train(o), ConfigError);  // neither a config nor --resume
  o.resume = (dir / "nowhere").string();
  EXPECT_THROW(run_train(o), ConfigError);  // not a run directory
}

}  // namespace
}  // namespace gaitswarm::experiment
