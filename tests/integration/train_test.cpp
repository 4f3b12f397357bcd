// `gaitswarm train` end to end on rastrigin10, and kill -9 of a swap daemon, an agent and the
// master during a run: the supervisor restarts them, the run finishes and every completed
// evaluation is kept exactly once.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>
#include <vector>
#include "support/files.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/wait.hpp"

namespace {

namespace fs = std::filesystem;
using gaitswarm::test::slurp;
using gaitswarm::test::read_json;
using gaitswarm::test::run_gaitswarm;
using gaitswarm::test::wait_for;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;




class TrainRun {
 public:
  TrainRun(int groups, int agents, int period, int budget, double eval_cost_ms) : run_(dir_ / "run") {
    const json cfg = {{"algorithm", "pclpso"},
                      {"objective", {{"function", "rastrigin"}, {"dimension", 10}}},
                      {"max_evaluations", budget},
                      {"seed", 7},
                      {"swarm", {{"groups", groups}, {"agents_per_group", agents}, {"exchange_period", period}}},
                      {"distributed", {{"eval_cost_ms", eval_cost_ms}, {"retry_s", 20}}}};
    dir_.write("config.json", cfg.dump(2));
    child_.emplace(std::vector<std::string>{GAITSWARM_BINARY, "train", (dir_ / "config.json").string(), "--out", run_.string()},
                   dir_ / "train.log");
  }
  ~TrainRun() {
    if (!child_->exited() && !child_->stop(SIGINT, 20s)) kill_children(SIGKILL);
    kill_children(SIGKILL);  // nothing may outlive the test
  }

  bool wait_exit(std::chrono::milliseconds timeout) { return child_->wait_exit(timeout); }
  int exit_code() const { return child_->exit_code(); }

  std::optional<json> progress() const { return read_json(run_ / "progress.json"); }
  std::uint64_t evaluations() const {
    auto p = progress();
    return p ? p->at("evaluations").get<std::uint64_t>() : 0;
  }
  json processes() const { return read_json(run_ / "processes.json").value_or(json::object()); }
  pid_t pid_of(const std::string& name) const {
    auto p = processes();
    return p.contains(name) ? p[name]["pid"].get<pid_t>() : -1;
  }
  int restarts_of(const std::string& name) const {
    auto p = processes();
    return p.contains(name) ? p[name]["restarts"].get<int>() : 0;
  }
  void kill_children(int sig) const {
    const json procs = processes();
    for (const auto& p : procs)
      if (!p.at("done").get<bool>()) ::kill(p.at("pid").get<pid_t>(), sig);
  }
  std::string log() const { return slurp(dir_ / "train.log"); }
  const fs::path& run_dir() const { return run_; }

 private:
  gaitswarm::test::TempDir dir_{"train-it"};
  fs::path run_;
  std::optional<gaitswarm::test::Child> child_;
};

struct Journals {
  std::map<std::pair<int, int>, std::vector<std::uint64_t>> iterations;  // (group, particle)
  std::size_t evaluated = 0;
  std::set<double> costs;
};

Journals read_journals(const fs::path& run, int groups) {
  Journals j;
  for (int g = 0; g < groups; ++g) {
    std::ifstream in(run / ("evaluations_g" + std::to_string(g) + ".jsonl"));
    std::string line;
    while (std::getline(in, line)) {
      const auto l = json::parse(line);
      j.iterations[{l["group"].get<int>(), l["particle"].get<int>()}].push_back(l["iteration"].get<std::uint64_t>());
      if (l["evaluated"].get<bool>()) {
        ++j.evaluated;
        j.costs.insert(l["cost"].get<double>());
      }
    }
  }
  return j;
}

/// Every particle has each iteration 0..n exactly once (nothing lost, nothing repeated).
void expect_complete_history(const Journals& j, int groups, int agents) {
  ASSERT_EQ(j.iterations.size(), static_cast<std::size_t>(groups * agents));
  for (const auto& [key, its] : j.iterations) {
    for (std::size_t i = 0; i < its.size(); ++i)
      ASSERT_EQ(its[i], i) << "group " << key.first << " particle " << key.second << " entry " << i;
  }
}

void expect_results(const TrainRun& r, int groups, int agents, int budget) {
  const auto best = read_json(r.run_dir() / "best.json");
  ASSERT_TRUE(best) << r.log();
  EXPECT_EQ((*best)["stop_reason"], "evaluation budget");
  EXPECT_GE((*best)["evaluations"].get<int>(), budget);
  EXPECT_EQ((*best)["parameters"].size(), 10U);
  const Journals j = read_journals(r.run_dir(), groups);
  expect_complete_history(j, groups, agents);
  // best.json holds a cost that some agent really evaluated, and the history has all rows.
  EXPECT_TRUE(j.costs.count((*best)["cost"].get<double>())) << (*best)["cost"];
  EXPECT_LE(*j.costs.begin(), (*best)["cost"].get<double>());
  const std::string csv = slurp(r.run_dir() / "history.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), j.evaluated + 1);
  EXPECT_EQ(csv.rfind("time,group,agent,particle,iteration,fitness,cost,x0,", 0), 0U);
  EXPECT_FALSE(slurp(r.run_dir() / "exchanges.jsonl").empty());
}

/// Waits for a run without faults to end and checks it (exit 0, expect_results).
void expect_clean_finish(TrainRun& r, int groups, int agents, int budget) {
  ASSERT_TRUE(r.wait_exit(120s)) << r.log();
  ASSERT_EQ(r.exit_code(), 0) << r.log();
  expect_results(r, groups, agents, budget);
}

TEST(Train, SmallRastriginRunEndToEnd) {
  constexpr int kGroups = 2, kAgents = 3, kBudget = 1500;
  TrainRun r(kGroups, kAgents, 5, kBudget, 0.0);
  ASSERT_NO_FATAL_FAILURE(expect_clean_finish(r, kGroups, kAgents, kBudget));
  const auto best = read_json(r.run_dir() / "best.json");
  // Random points of rastrigin10 cost ~100 or more; 1500 evaluations of PCLPSO do far better.
  EXPECT_LT((*best)["cost"].get<double>(), 40.0);
}

TEST(Train, SurvivesKillNineOfSwapAgentAndMaster) {
  constexpr int kGroups = 2, kAgents = 3, kBudget = 4500;
  TrainRun r(kGroups, kAgents, 5, kBudget, 2.0);
  auto kill_when = [&](const std::string& name, std::uint64_t evals) {
    ASSERT_TRUE(wait_for([&] { return r.evaluations() >= evals; }, 120s)) << r.log();
    const pid_t pid = r.pid_of(name);
    ASSERT_GT(pid, 0);
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    ASSERT_TRUE(wait_for([&] { return r.restarts_of(name) >= 1; }, 30s)) << name << " not restarted\n" << r.log();
  };
  kill_when("swap0", 700);
  kill_when("agent1.1", 1600);
  kill_when("master", 2500);
  ASSERT_TRUE(r.wait_exit(180s)) << r.log();
  ASSERT_EQ(r.exit_code(), 0) << r.log();
  expect_results(r, kGroups, kAgents, kBudget);
}

/// The files a resume of a finished run must leave as they are.
std::map<std::string, std::string> results_of(const fs::path& run, int groups) {
  std::map<std::string, std::string> files;
  for (std::string f : {"best.json", "master.json", "exchanges.jsonl", "progress.json", "history.csv"})
    files[f] = slurp(run / f);
  for (int g = 0; g < groups; ++g) {
    for (std::string f : {"evaluations_g", "swap_g"}) {
      const std::string name = f + std::to_string(g) + (f == "swap_g" ? ".json" : ".jsonl");
      files[name] = slurp(run / name);
    }
  }
  return files;
}

TEST(Train, ResumeOfAFinishedRunStopsAtOnce) {
  constexpr int kGroups = 1, kAgents = 3, kBudget = 300;
  TrainRun r(kGroups, kAgents, 2, kBudget, 0.0);
  ASSERT_NO_FATAL_FAILURE(expect_clean_finish(r, kGroups, kAgents, kBudget));
  const auto before = results_of(r.run_dir(), kGroups);

  // `train --resume`: nothing is started, nothing evaluated, the results stay as they are.
  const fs::path train_log = r.run_dir().parent_path() / "resume_train.log";
  ASSERT_EQ(run_gaitswarm({"train", "--resume", r.run_dir().string()}, train_log, 60s), 0) << slurp(train_log);
  EXPECT_NE(slurp(train_log).find("already finished (evaluation budget)"), std::string::npos) << slurp(train_log);
  EXPECT_EQ(results_of(r.run_dir(), kGroups), before);

  // `master --resume` by hand: it stops at once, with a line that says so, and writes nothing.
  const fs::path master_log = r.run_dir().parent_path() / "resume_master.log";
  ASSERT_EQ(run_gaitswarm({"master", "--config", (r.run_dir() / "config.json").string(), "--out", r.run_dir().string(),
                           "--listen", "127.0.0.1:0", "--token-file", (r.run_dir() / "token").string(), "--resume"},
                          master_log, 60s),
            0)
      << slurp(master_log);
  EXPECT_NE(slurp(master_log).find("already finished (evaluation budget)"), std::string::npos) << slurp(master_log);
  EXPECT_EQ(results_of(r.run_dir(), kGroups), before);
}

}  // namespace
