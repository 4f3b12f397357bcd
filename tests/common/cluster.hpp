#pragma once
// An in-process training cluster for daemon tests: a real master::Master, real
// slave_swap::SwapDaemon and agent_client::Agent objects (function backend) on one io_context
// thread, over real loopback TCP. Tests drive hostile peers from the test thread against the
// ports it reports and then check that the legitimate run was not disturbed.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/hostile_peer.hpp"
#include "gaitswarm/agent_client/agent.hpp"
#include "gaitswarm/master/master.hpp"
#include "gaitswarm/slave_swap/swap.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::test {

namespace fs = std::filesystem;

/// Shared secret of every test cluster (hostile peers with the right token use it too).
inline const net::Token& cluster_token() {
  static const net::Token t("bad-input-test-token-0123456789");
  return t;
}

/// Short deadlines so that silent peers are dropped within a test's budget.
inline net::SessionOptions fast_session() {
  net::SessionOptions o;
  o.read_timeout = 3000ms;
  o.heartbeat_interval = 300ms;
  o.handshake_timeout = 1000ms;
  return o;
}

/// A small sphere run: `groups` x `agents`, exchange every `period` iterations.
inline nlohmann::json sphere_config(int groups, int agents, int period, int budget, int dimension = 4,
                                    double eval_cost_ms = 0.0) {
  return {{"algorithm", "pclpso"},
          {"objective", {{"function", "sphere"}, {"dimension", dimension}}},
          {"max_evaluations", budget},
          {"seed", 11},
          {"swarm", {{"groups", groups}, {"agents_per_group", agents}, {"exchange_period", period}}},
          {"distributed", {{"eval_cost_ms", eval_cost_ms}, {"retry_s", 10}}}};
}

class Cluster {
 public:
  explicit Cluster(const nlohmann::json& config)
      : config_(problem::parse_train_config(config, "test config")), work_(net::asio::make_work_guard(io_)) {
    thread_ = std::thread([this] { io_.run(); });
  }
  ~Cluster() {
    on_io([this] {
      for (auto& a : agents_) a->stop();
      for (auto& [g, s] : swaps_) s->stop();
      if (master_) master_->request_stop("test over");
      return 0;
    });
    work_.reset();
    io_.stop();
    thread_.join();
    agents_.clear();  // the io thread is gone: destroying the daemons races with nothing
    swaps_.clear();
    master_.reset();
  }
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  /// Runs `f` on the io thread and returns its result (the daemons are single-threaded).
  template <class F>
  auto on_io(F f) -> decltype(f()) {
    auto task = std::make_shared<std::packaged_task<decltype(f())()>>(std::move(f));
    auto fut = task->get_future();
    net::asio::post(io_, [task] { (*task)(); });
    if (fut.wait_for(10s) != std::future_status::ready) throw std::runtime_error("io thread does not answer");
    return fut.get();
  }

  /// Starts (or, after a stop, restarts: `resume` continues the checkpointed run) the master.
  std::uint16_t start_master(bool resume = false) {
    master_finished_ = false;
    return on_io([this, resume] {
      master::MasterOptions o;
      o.config = config_;
      o.out_dir = dir_ / "master";
      o.resume = resume;
      o.session = fast_session();
      master_ = std::make_unique<master::Master>(io_, o, cluster_token());
      master_->start([this](int) { master_finished_ = true; });
      return master_->port();
    });
  }

  /// Starts (or restarts, `resume`: from its checkpoint and journal) group `group`'s swap.
  void start_swap(int group, bool resume = false) {
    on_io([this, group, resume] {
      slave_swap::SwapOptions o;
      o.master_port = master_->port();
      o.group = group;
      o.state_dir = dir_ / "master";
      o.resume = resume;
      o.session = fast_session();
      o.retry_s = 10;
      auto s = std::make_unique<slave_swap::SwapDaemon>(io_, o, cluster_token());
      swap_finished_[group] = false;
      s->start([this, group](int) { swap_finished_[group] = true; });
      swaps_[group] = std::move(s);
      return 0;
    });
  }

  /// The agent port of group `group`'s swap (it listens once it knows the run id).
  std::uint16_t agent_port(int group) {
    std::uint16_t port = 0;
    wait_until([&] { return (port = on_io([&] { return swaps_.at(group)->agent_port(); })) != 0; }, 10s);
    return port;
  }

  /// `make_backend`: the agent's fitness backend (fault injection), default the config's.
  void start_agent(int group,
                   std::function<std::unique_ptr<agent_client::FitnessBackend>(const problem::TrainConfig&)>
                       make_backend = {}) {
    const std::uint16_t port = agent_port(group);
    on_io([this, port, make_backend] {
      agent_client::AgentOptions o;
      o.swap_port = port;
      o.make_backend = make_backend;
      o.session = fast_session();
      o.retry_s = 10;
      auto a = std::make_unique<agent_client::Agent>(io_, o, cluster_token());
      a->start([](int) {});
      agents_.push_back(std::move(a));
      return 0;
    });
  }

  /// Stops the agents (as their processes would die with the run).
  void stop_agents() {
    on_io([this] {
      for (auto& a : agents_) a->stop();
      return 0;
    });
  }
  /// The master's stop (Ctrl-C / SIGTERM of `gaitswarm master`): the swaps are told to stop.
  void stop_master(const std::string& reason) {
    on_io([this, reason] {
      master_->request_stop(reason);
      return 0;
    });
  }
  bool wait_swap_finished(int group, std::chrono::milliseconds timeout) {
    return wait_until([&] { return on_io([&] { return swap_finished_.at(group); }); }, timeout);
  }
  std::uint64_t swap_evaluations(int group) { return on_io([&] { return swaps_.at(group)->evaluations(); }); }

  /// The lines of group `group`'s evaluation journal.
  std::vector<nlohmann::json> journal(int group) const {
    std::vector<nlohmann::json> lines;
    std::ifstream in(master_dir() / ("evaluations_g" + std::to_string(group) + ".jsonl"));
    std::string line;
    while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
    return lines;
  }

  bool wait_finished(std::chrono::milliseconds timeout) {
    return wait_until([&] { return master_finished_.load(); }, timeout);
  }
  std::uint64_t evaluations() { return on_io([this] { return master_->evaluations(); }); }
  std::uint64_t exchanges() { return on_io([this] { return master_->exchanges(); }); }
  std::uint64_t swap_iteration(int group) { return on_io([&] { return swaps_.at(group)->iteration(); }); }
  pso::PbestEntry best() { return on_io([this] { return master_->best(); }); }
  std::string run_id() { return on_io([this] { return master_->run_id(); }); }
  const problem::TrainConfig& config() const { return config_; }
  const fs::path& run_dir() const { return dir_.path(); }
  fs::path master_dir() const { return dir_ / "master"; }

  /// Checks the finished run: budget reached, each particle's journal holds iterations 0..n
  /// exactly once (no report of a hostile peer was counted), the master's count equals the
  /// evaluated journal lines, and the best point is finite, in the box and really evaluated.
  void expect_undisturbed_run() {
    const int groups = config_.groups(), agents = config_.agents_per_group();
    const auto budget = static_cast<std::uint64_t>(config_.run.max_evaluations);
    const auto evals = evaluations();
    EXPECT_GE(evals, budget);
    EXPECT_LT(evals, budget + static_cast<std::uint64_t>(groups * agents * config_.exchange_period()));
    std::map<std::pair<int, int>, std::vector<std::uint64_t>> its;
    std::uint64_t evaluated = 0;
    std::set<double> costs;
    for (int g = 0; g < groups; ++g) {
      std::ifstream in(master_dir() / ("evaluations_g" + std::to_string(g) + ".jsonl"));
      std::string line;
      while (std::getline(in, line)) {
        const auto l = nlohmann::json::parse(line);
        its[{g, l.at("particle").get<int>()}].push_back(l.at("iteration").get<std::uint64_t>());
        if (l.at("evaluated").get<bool>()) {
          ++evaluated;
          costs.insert(l.at("cost").get<double>());
        }
      }
    }
    EXPECT_EQ(its.size(), static_cast<std::size_t>(groups * agents));
    for (const auto& [key, v] : its)
      for (std::size_t i = 0; i < v.size(); ++i)
        ASSERT_EQ(v[i], i) << "group " << key.first << " particle " << key.second;
    // Each group reports the evaluations of its completed exchanges; the journals may hold a
    // few more of the iteration in progress when the run stopped.
    EXPECT_GE(evaluated, evals);
    const auto b = best();
    ASSERT_TRUE(b.valid());
    EXPECT_TRUE(std::isfinite(b.cost));
    EXPECT_TRUE(costs.count(b.cost)) << b.cost;
    EXPECT_TRUE(agent_client::describe_problem(config_)->box.contains(b.position));
  }

 private:
  problem::TrainConfig config_;
  net::asio::io_context io_;
  net::asio::executor_work_guard<net::asio::io_context::executor_type> work_;
  std::thread thread_;
  test::TempDir dir_{"cluster"};
  std::unique_ptr<master::Master> master_;
  std::map<int, std::unique_ptr<slave_swap::SwapDaemon>> swaps_;
  std::vector<std::unique_ptr<agent_client::Agent>> agents_;
  std::atomic<bool> master_finished_{false};
  std::map<int, bool> swap_finished_;  // io thread only
};

}  // namespace gaitswarm::test
