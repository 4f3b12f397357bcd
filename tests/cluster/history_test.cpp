// `gaitswarm history RUN_DIR`, the merge that ends a run whose roles were started by hand: on the
// journals of a real `gaitswarm train` run it writes exactly the history.csv that train wrote,
// and it refuses a run directory that lacks a group's journal.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include "support/files.hpp"
#include "support/temp_dir.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using gaitswarm::test::slurp;
using nlohmann::json;


class HistoryCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    const json cfg = {{"algorithm", "pclpso"},
                      {"objective", {{"function", "rastrigin"}, {"dimension", 6}}},
                      {"max_evaluations", 240},
                      {"seed", 11},
                      {"swarm", {{"groups", 2}, {"agents_per_group", 2}, {"exchange_period", 3}}},
                      {"distributed", {{"retry_s", 20}}}};
    std::ofstream(dir_ / "config.json") << cfg.dump(2);
    run_ = dir_ / "run";
    ASSERT_EQ(gaitswarm({"train", (dir_ / "config.json").string(), "--out", run_.string()}, "train.log"), 0)
        << slurp(dir_ / "train.log");
    ASSERT_TRUE(fs::exists(run_ / "history.csv"));
  }
  /// Runs `gaitswarm ARGS` with output to dir_/LOG; returns the exit code.
  int gaitswarm(const std::vector<std::string>& args, const std::string& log) {
    return gaitswarm::test::run_gaitswarm(args, dir_ / log);
  }
  gaitswarm::test::TempDir dir_{"history-it"};
  fs::path run_;
};

TEST_F(HistoryCommand, WritesWhatTrainWroteFromTheJournals) {
  const std::string by_train = slurp(run_ / "history.csv");
  fs::remove(run_ / "history.csv");
  fs::remove(run_ / "config.json");  // the config then comes from best.json, as in a master's --out
  ASSERT_EQ(gaitswarm({"history", run_.string()}, "history.log"), 0) << slurp(dir_ / "history.log");
  const std::string merged = slurp(run_ / "history.csv");
  EXPECT_EQ(merged, by_train);
  // header + at least the budget's rows, from both groups
  EXPECT_EQ(merged.rfind("time,group,agent,particle,iteration,fitness,cost,x0,", 0), 0U) << merged.substr(0, 200);
  EXPECT_GE(std::count(merged.begin(), merged.end(), '\n'), 241);
  std::istringstream lines(merged);
  std::string line;
  std::getline(lines, line);
  int group_rows[2] = {0, 0};
  while (std::getline(lines, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    const int g = std::stoi(line.substr(a + 1, b - a - 1));
    ASSERT_TRUE(g == 0 || g == 1) << line;
    ++group_rows[g];
  }
  EXPECT_GE(group_rows[0], 120);
  EXPECT_GE(group_rows[1], 120);
}

TEST_F(HistoryCommand, RefusesARunWithoutEveryGroupsJournal) {
  fs::remove(run_ / "history.csv");
  fs::remove(run_ / "evaluations_g1.jsonl");
  EXPECT_EQ(gaitswarm({"history", run_.string()}, "history.log"), 2);
  EXPECT_NE(slurp(dir_ / "history.log").find("evaluations_g1.jsonl: missing"), std::string::npos) << slurp(dir_ / "history.log");
  EXPECT_FALSE(fs::exists(run_ / "history.csv"));
}

TEST_F(HistoryCommand, RefusesADirectoryWithoutAConfig) {
  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty);
  EXPECT_EQ(gaitswarm({"history", empty.string()}, "history.log"), 2);
  EXPECT_NE(slurp(dir_ / "history.log").find("give --config"), std::string::npos) << slurp(dir_ / "history.log");
}

}  // namespace
