// Fault injection against real `gaitswarm` processes: a dead agent that is never restarted, an
// agent ten times slower than the others (`agent --slowdown`), SIGKILL of random processes at
// random points, a simulator stopped with SIGSTOP, and a swap daemon cut off from the master by
// a firewall rule between two network namespaces. Every run must finish, keep every completed
// evaluation exactly once (journals -> history.csv) and report in best.json the best cost of that
// history. Each test prints what it injected (docs/reliability.md collects the figures).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>
#include "support/files.hpp"
#include "support/process.hpp"
#include "support/wait.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using gaitswarm::test::Child;
using gaitswarm::test::slurp;
using gaitswarm::test::read_json;
using gaitswarm::test::wait_for;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

json rastrigin_config(int groups, int agents, int period, int budget, double eval_cost_ms, double deadline_s) {
  json d = {{"eval_cost_ms", eval_cost_ms}, {"retry_s", 20}};
  if (deadline_s > 0) d["straggler_deadline_s"] = deadline_s;
  return {{"algorithm", "pclpso"},
          {"objective", {{"function", "rastrigin"}, {"dimension", 10}}},
          {"max_evaluations", budget},
          {"seed", 7},
          {"swarm", {{"groups", groups}, {"agents_per_group", agents}, {"exchange_period", period}}},
          {"distributed", d}};
}

/// `gaitswarm train CONFIG --out DIR` under its supervisor (which restarts dead processes).
class TrainRun {
 public:
  TrainRun(const json& cfg, const std::string& tag, std::vector<std::string> extra = {}, const fs::path& cwd = {})
      : dir_("fault-" + tag), run_(dir_ / "run") {
    std::ofstream(dir_ / "config.json") << cfg.dump(2);
    std::vector<std::string> argv = {GAITSWARM_BINARY, "train",
                                     (dir_ / "config.json").string(), "--out", run_.string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    child_.emplace(argv, dir_ / "train.log", cwd);
  }
  ~TrainRun() {
    if (!child_->exited()) {
      ::kill(child_->pid(), SIGINT);
      if (!child_->wait_exit(20s)) kill_children(SIGKILL);
    }
    kill_children(SIGCONT);
    kill_children(SIGKILL);  // nothing may outlive the test
    child_.reset();
  }

  bool wait_exit(std::chrono::milliseconds timeout) { return child_->wait_exit(timeout); }
  int exit_code() const { return child_->exit_code(); }
  std::uint64_t evaluations() const {
    auto p = read_json(run_ / "progress.json");
    return p ? p->value("evaluations", std::uint64_t{0}) : 0;
  }
  json processes() const { return read_json(run_ / "processes.json").value_or(json::object()); }
  /// pid of a running process of the run ("master", "swap0", "agent0.1", "sim0.1"), or -1.
  pid_t live_pid(const std::string& name) const {
    auto p = processes();
    if (!p.contains(name) || p[name].value("done", true)) return -1;
    return p[name]["pid"].get<pid_t>();
  }
  int restarts_of(const std::string& name) const {
    auto p = processes();
    return p.contains(name) ? p[name]["restarts"].get<int>() : 0;
  }
  void kill_children(int sig) const {
    for (const auto& p : processes())
      if (!p.value("done", true)) ::kill(p.at("pid").get<pid_t>(), sig);
  }
  std::string log() const { return slurp(dir_ / "train.log"); }
  const fs::path& run_dir() const { return run_; }

 private:
  gaitswarm::test::TempDir dir_;
  fs::path run_;
  std::optional<Child> child_;
};

struct JournalLine {
  int group, particle;
  std::uint64_t iteration;
  bool evaluated, takeover;
  double cost, t;
  std::string agent;
};

std::vector<JournalLine> read_journals(const fs::path& run, int groups) {
  std::vector<JournalLine> out;
  for (int g = 0; g < groups; ++g) {
    std::ifstream in(run / ("evaluations_g" + std::to_string(g) + ".jsonl"));
    for (std::string line; std::getline(in, line);) {
      const auto l = json::parse(line);
      out.push_back({l.at("group").get<int>(), l.at("particle").get<int>(), l.at("iteration").get<std::uint64_t>(),
                     l.at("evaluated").get<bool>(), l.value("takeover", false), l.at("cost").get<double>(),
                     l.at("t").get<double>(), l.at("agent").get<std::string>()});
    }
  }
  return out;
}

std::size_t takeovers_of(const std::vector<JournalLine>& j) {
  return static_cast<std::size_t>(std::count_if(j.begin(), j.end(), [](const auto& l) { return l.takeover; }));
}

/// The invariants of a finished run (docs/reliability.md):
///  * every particle has each iteration 0..n exactly once in its group's journal (no
///    evaluation lost, none repeated, no particle advanced twice);
///  * history.csv holds every evaluated journal line exactly once (group, particle, iteration);
///  * best.json's cost is the best cost of that history.
/// A run of daemons started by hand has no history.csv (`gaitswarm train` writes it at the end
/// from the journals): there best.json is compared with the journals' best evaluated cost.
void expect_consistent_run(const fs::path& run, int groups, int agents, int budget, bool has_history = true) {
  const auto best = read_json(run / "best.json");
  ASSERT_TRUE(best) << "no best.json";
  EXPECT_EQ((*best)["stop_reason"], "evaluation budget");
  EXPECT_GE((*best)["evaluations"].get<int>(), budget);
  const auto journal = read_journals(run, groups);
  std::map<std::pair<int, int>, std::vector<std::uint64_t>> its;
  std::multiset<std::tuple<int, int, std::uint64_t>> evaluated;
  for (const auto& l : journal) {
    its[{l.group, l.particle}].push_back(l.iteration);
    if (l.evaluated) evaluated.insert({l.group, l.particle, l.iteration});
  }
  ASSERT_EQ(its.size(), static_cast<std::size_t>(groups * agents));
  for (const auto& [key, v] : its)
    for (std::size_t i = 0; i < v.size(); ++i)
      ASSERT_EQ(v[i], i) << "group " << key.first << " particle " << key.second << " entry " << i;
  if (!has_history) {
    double best_cost = std::numeric_limits<double>::infinity();
    for (const auto& l : journal)
      if (l.evaluated) best_cost = std::min(best_cost, l.cost);
    EXPECT_DOUBLE_EQ((*best)["cost"].get<double>(), best_cost) << "best.json is not the best of the journals";
    return;
  }

  std::ifstream csv(run / "history.csv");
  std::string header;
  ASSERT_TRUE(std::getline(csv, header));
  ASSERT_EQ(header.rfind("time,group,agent,particle,iteration,fitness,cost,", 0), 0U) << header;
  std::multiset<std::tuple<int, int, std::uint64_t>> rows;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::string line; std::getline(csv, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    ASSERT_GE(f.size(), 7U) << line;
    rows.insert({std::stoi(f[1]), std::stoi(f[3]), std::stoull(f[4])});
    best_cost = std::min(best_cost, std::stod(f[6]));
  }
  EXPECT_EQ(rows.size(), evaluated.size());
  EXPECT_TRUE(rows == evaluated) << "history.csv and the journals differ";
  for (const auto& r : rows) EXPECT_EQ(rows.count(r), 1U) << "a history row is repeated";
  EXPECT_DOUBLE_EQ((*best)["cost"].get<double>(), best_cost) << "best.json is not the best of history.csv";
}

// ---- item 1: the straggler deadline ----------------------------------------------------------

TEST(Fault, DeadAgentIsNotRestartedAndItsParticleIsContinuedExactly) {
  // One group, so the run is deterministic: the particle of the dead agent must be continued by
  // the others with exactly the costs its owner would have produced (same state, pool, seed).
  constexpr int kAgents = 3, kBudget = 600;
  const json cfg = rastrigin_config(1, kAgents, 5, kBudget, 1.0, 0.0);
  std::map<std::pair<int, std::uint64_t>, double> reference;
  {
    TrainRun ref(cfg, "ref");
    ASSERT_TRUE(ref.wait_exit(120s)) << ref.log();
    ASSERT_EQ(ref.exit_code(), 0) << ref.log();
    expect_consistent_run(ref.run_dir(), 1, kAgents, kBudget);
    for (const auto& l : read_journals(ref.run_dir(), 1)) reference[{l.particle, l.iteration}] = l.cost;
  }
  TrainRun r(cfg, "dead", {"--max-restarts", "0"});
  ASSERT_TRUE(wait_for([&] { return r.evaluations() >= 100; }, 60s)) << r.log();
  const pid_t victim = r.live_pid("agent0.1");
  ASSERT_GT(victim, 0);
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  ASSERT_TRUE(r.wait_exit(120s)) << r.log();
  ASSERT_EQ(r.exit_code(), 0) << r.log();
  EXPECT_EQ(r.restarts_of("agent0.1"), 0);
  expect_consistent_run(r.run_dir(), 1, kAgents, kBudget);
  const auto journal = read_journals(r.run_dir(), 1);
  const std::size_t takeovers = takeovers_of(journal);
  EXPECT_GT(takeovers, 30U) << "the dead agent's particle was not continued by the others";
  std::size_t compared = 0;
  for (const auto& l : journal) {
    auto it = reference.find({l.particle, l.iteration});
    if (it == reference.end()) continue;
    EXPECT_DOUBLE_EQ(l.cost, it->second) << "particle " << l.particle << " iteration " << l.iteration
                                         << (l.takeover ? " (takeover)" : "");
    ++compared;
  }
  EXPECT_GT(compared, static_cast<std::size_t>(kBudget) * 9 / 10);
  std::cout << "[faults] killed agent0.1 once (SIGKILL, no restart); " << takeovers
            << " evaluations of its particle by the other agents; " << compared << " costs equal to the reference run\n";
}

// ---- the manual cluster: master, one swap, agents (optionally in network namespaces) ------------

/// Runs `cmd` through the shell; returns its exit status.
int sh(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

/// Two network namespaces joined by a veth pair: `a` (10.213.0.1) and `b` (10.213.0.2). Removed
/// (with any process left in them) on destruction, whatever the test path.
class NetnsPair {
 public:
  NetnsPair() {
    const std::string id = std::to_string(::getpid());
    a_ = "gsfa" + id;
    b_ = "gsfb" + id;
    if (sh("ip netns add " + a_) != 0) {
      error_ = "ip netns add failed (not permitted here?)";
      return;
    }
    created_a_ = true;
    if (sh("ip netns add " + b_) != 0) {
      error_ = "ip netns add failed";
      return;
    }
    created_b_ = true;
    const std::string va = "gsv" + id + "a", vb = "gsv" + id + "b";
    const bool ok = sh("ip link add " + va + " type veth peer name " + vb) == 0 &&
                    sh("ip link set " + va + " netns " + a_) == 0 && sh("ip link set " + vb + " netns " + b_) == 0 &&
                    sh(in_a("ip addr add 10.213.0.1/24 dev " + va)) == 0 &&
                    sh(in_b("ip addr add 10.213.0.2/24 dev " + vb)) == 0 && sh(in_a("ip link set " + va + " up")) == 0 &&
                    sh(in_b("ip link set " + vb + " up")) == 0 && sh(in_a("ip link set lo up")) == 0 &&
                    sh(in_b("ip link set lo up")) == 0;
    if (!ok) error_ = "setting up the veth pair failed";
    if (ok && sh("command -v iptables") != 0) error_ = "iptables is not installed (scripts/install-deps.sh)";
  }
  ~NetnsPair() {
    for (const auto& [ns, created] : {std::pair{a_, created_a_}, std::pair{b_, created_b_}}) {
      if (!created) continue;
      sh("ip netns pids " + ns + " | xargs -r kill -9");
      sh("ip netns del " + ns);
    }
  }
  NetnsPair(const NetnsPair&) = delete;
  NetnsPair& operator=(const NetnsPair&) = delete;

  const std::string& error() const { return error_; }
  std::string in_a(const std::string& cmd) const { return "ip netns exec " + a_ + " " + cmd; }
  std::string in_b(const std::string& cmd) const { return "ip netns exec " + b_ + " " + cmd; }
  std::vector<std::string> prefix_a() const { return {"ip", "netns", "exec", a_}; }
  std::vector<std::string> prefix_b() const { return {"ip", "netns", "exec", b_}; }
  /// Drops (or, with `reset`, rejects with a TCP reset) all traffic of `b` to and from `a`.
  bool cut(bool reset) const {
    const std::string target = reset ? "REJECT --reject-with tcp-reset" : "DROP";
    return sh(in_b("iptables -A OUTPUT -d 10.213.0.1 -p tcp -j " + target)) == 0 &&
           sh(in_b("iptables -A INPUT -s 10.213.0.1 -p tcp -j " + target)) == 0;
  }
  bool restore() const { return sh(in_b("iptables -F")) == 0; }

 private:
  std::string a_, b_, error_;
  bool created_a_ = false, created_b_ = false;
};

/// master + swap of group 0 + agents, started by hand (no supervisor: nothing is restarted).
class Cluster {
 public:
  struct Layout {
    std::vector<std::string> master_prefix, swap_prefix;  ///< e.g. ip netns exec NS
    std::string master_ip = "127.0.0.1";
    std::vector<double> slowdowns;  ///< one agent per entry
  };
  Cluster(const json& cfg, const std::string& tag, Layout layout) : dir_("fault-" + tag), layout_(std::move(layout)) {
    std::ofstream(dir_ / "config.json") << cfg.dump(2);
    std::ofstream(dir_ / "token") << "fault-test-token-0123456789abcdef\n";
    fs::permissions(dir_ / "token", fs::perms::owner_read | fs::perms::owner_write);
    auto with = [](std::vector<std::string> prefix, std::vector<std::string> argv) {
      prefix.insert(prefix.end(), argv.begin(), argv.end());
      return prefix;
    };
    const std::string token = (dir_ / "token").string(), bin = GAITSWARM_BINARY;
    master_.emplace(with(layout_.master_prefix,
                         {bin, "master", "--config", (dir_ / "config.json").string(), "--listen",
                          layout_.master_ip + ":0", "--out", dir_.path().string(), "--port-file",
                          (dir_ / "master.port").string(), "--token-file", token}),
                    dir_ / "master.log");
    const auto master_port = read_port(dir_ / "master.port");
    if (!master_port) return;
    swap_.emplace(with(layout_.swap_prefix,
                       {bin, "swap", "--master", layout_.master_ip + ":" + *master_port, "--group", "0",
                        "--state-dir", dir_.path().string(), "--port-file", (dir_ / "swap_g0.port").string(), "--retry",
                        "20", "--token-file", token}),
                  dir_ / "swap.log");
    const auto swap_port = read_port(dir_ / "swap_g0.port");
    if (!swap_port) return;
    for (std::size_t i = 0; i < layout_.slowdowns.size(); ++i) {
      std::ostringstream f;
      f << layout_.slowdowns[i];
      agents_.emplace_back(std::make_unique<Child>(
          with(layout_.swap_prefix, {bin, "agent", "--swap", "127.0.0.1:" + *swap_port, "--retry", "20",
                                     "--slowdown", f.str(), "--token-file", token}),
          dir_ / ("agent" + std::to_string(i) + ".log")));
    }
    started_ = true;
  }
  ~Cluster() {
    agents_.clear();
    swap_.reset();
    master_.reset();
  }

  bool started() const { return started_; }
  /// Waits until master, swap and every agent have exited; true if all exited with 0.
  bool wait_all_exit(std::chrono::milliseconds timeout) {
    const bool done = wait_for([&] {
      bool all = master_->exited() && swap_ && swap_->exited();
      for (auto& a : agents_) all = a->exited() && all;
      return all;
    }, timeout);
    if (!done) return false;
    bool ok = master_->exit_code() == 0 && swap_->exit_code() == 0;
    for (auto& a : agents_) ok = ok && a->exit_code() == 0;
    return ok;
  }
  std::uint64_t evaluations() const {
    auto p = read_json(dir_ / "progress.json");
    return p ? p->value("evaluations", std::uint64_t{0}) : 0;
  }
  std::uint64_t journal_lines() const {
    std::ifstream in(dir_ / "evaluations_g0.jsonl");
    std::uint64_t n = 0;
    for (std::string l; std::getline(in, l);) ++n;
    return n;
  }
  std::string logs() const {
    std::string all;
    for (const auto& e : fs::directory_iterator(dir_.path()))
      if (e.path().extension() == ".log") all += "---- " + e.path().filename().string() + "\n" + slurp(e.path());
    return all;
  }
  const fs::path& dir() const { return dir_.path(); }

 private:
  std::optional<std::string> read_port(const fs::path& f) const {
    std::string port;
    if (!wait_for([&] {
          std::ifstream in(f);
          return static_cast<bool>(in >> port) && !port.empty();
        }, 30s))
      return std::nullopt;
    return port;
  }
  gaitswarm::test::TempDir dir_;
  Layout layout_;
  std::optional<Child> master_, swap_;
  std::vector<std::unique_ptr<Child>> agents_;
  bool started_ = false;
};

// ---- 3d (and item 1): an agent ten times slower than the others --------------------------------

TEST(Fault, TenTimesSlowerAgentDoesNotSetThePace) {
  constexpr int kAgents = 3, kBudget = 300;
  constexpr double kCostMs = 40.0, kSlowdown = 10.0, kDeadlineS = 0.1;
  Cluster c(rastrigin_config(1, kAgents, 5, kBudget, kCostMs, kDeadlineS), "slow",
            {.master_prefix = {}, .swap_prefix = {}, .master_ip = "127.0.0.1", .slowdowns = {1.0, 1.0, kSlowdown}});
  ASSERT_TRUE(c.started()) << c.logs();
  ASSERT_TRUE(c.wait_all_exit(120s)) << c.logs();
  expect_consistent_run(c.dir(), 1, kAgents, kBudget, /*has_history=*/false);
  const auto journal = read_journals(c.dir(), 1);
  // The slow agent's particle: the one most often continued by the others.
  std::map<int, std::size_t> by_particle;
  std::uint64_t last_iteration = 0;
  double t0 = 1e300, t1 = 0;
  for (const auto& l : journal) {
    if (l.takeover) ++by_particle[l.particle];
    last_iteration = std::max(last_iteration, l.iteration);
    if (l.iteration >= 1) t0 = std::min(t0, l.t);  // from iteration 1: startup excluded
    t1 = std::max(t1, l.t);
  }
  ASSERT_FALSE(by_particle.empty()) << "nobody continued the slow agent's particle";
  const auto slow = std::max_element(by_particle.begin(), by_particle.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  const double iterations = static_cast<double>(last_iteration + 1);
  EXPECT_GT(static_cast<double>(slow->second), 0.8 * iterations)
      << "particle " << slow->first << " continued " << slow->second << " times in " << iterations << " iterations";
  for (const auto& [p, n] : by_particle)
    if (p != slow->first) {
      EXPECT_LT(static_cast<double>(n), 0.1 * iterations) << "particle " << p;
    }
  // Pace: the slow agent needs kSlowdown x kCostMs per evaluation; the group waits at most the
  // deadline plus one ordinary evaluation of a helper per iteration (+ generous slack).
  const double slow_pace = kSlowdown * kCostMs / 1000.0;
  const double expected = kDeadlineS + kCostMs / 1000.0;
  const double per_iteration = (t1 - t0) / (iterations - 1.0);
  EXPECT_LT(per_iteration, 0.5 * (expected + slow_pace)) << "the slow agent set the pace";
  std::cout << "[faults] 1 agent at slowdown " << kSlowdown << " (" << slow_pace << " s per evaluation): "
            << slow->second << " of " << iterations << " iterations of its particle evaluated by the others, "
            << per_iteration << " s per iteration (deadline " << kDeadlineS << " s)\n";
}

// ---- 3a: SIGKILL of random processes at random points ------------------------------------------

TEST(Fault, RandomKillNineOfMasterSwapsAndAgents) {
  constexpr int kGroups = 2, kAgents = 3, kBudget = 6000, kKills = 10;
  TrainRun r(rastrigin_config(kGroups, kAgents, 5, kBudget, 2.0, 0.0), "kill");
  std::mt19937 rng(20261214);
  std::vector<std::string> names = {"master", "swap0", "swap1"};
  for (int g = 0; g < kGroups; ++g)
    for (int i = 0; i < kAgents; ++i) names.push_back("agent" + std::to_string(g) + "." + std::to_string(i));
  std::map<std::string, int> killed;
  // Kill k happens at a random evaluation count inside the k-th of kKills + 1 slices of the
  // budget, so that every kill lands before the end of the run.
  const double slice = static_cast<double>(kBudget) / (kKills + 1);
  for (int k = 0; k < kKills; ++k) {
    const auto at = static_cast<std::uint64_t>(slice * (k + std::uniform_real_distribution<double>(0.2, 0.9)(rng)));
    const std::string& name = names[std::uniform_int_distribution<std::size_t>(0, names.size() - 1)(rng)];
    ASSERT_TRUE(wait_for([&] { return r.evaluations() >= at; }, 60s)) << "stuck before kill " << k << "\n" << r.log();
    const int before = r.restarts_of(name);
    pid_t pid = -1;
    ASSERT_TRUE(wait_for([&] { return (pid = r.live_pid(name)) > 0; }, 30s)) << name << "\n" << r.log();
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    ++killed[name];
    ASSERT_TRUE(wait_for([&] { return r.restarts_of(name) > before; }, 30s)) << name << " not restarted\n" << r.log();
  }
  ASSERT_TRUE(r.wait_exit(180s)) << r.log();
  ASSERT_EQ(r.exit_code(), 0) << r.log();
  expect_consistent_run(r.run_dir(), kGroups, kAgents, kBudget);
  std::cout << "[faults] " << kKills << " SIGKILLs:";
  for (const auto& [n, c] : killed) std::cout << ' ' << n << " x" << c;
  std::cout << "; " << takeovers_of(read_journals(r.run_dir(), kGroups)) << " takeovers\n";
}

// ---- 3b: a simulator that stops answering ------------------------------------------------------

TEST(Fault, StoppedSimulatorDoesNotStopTheGaitRun) {
  constexpr int kAgents = 2, kBudget = 12;
  const json cfg = {{"algorithm", "pclpso"},
                    {"objective",
                     {{"function", "gait"},
                      {"parameter_space", "configs/walk/parameters.json"},
                      {"base", "configs/walk/default.json"},
                      {"fitness", "configs/fitness/f1.json"},
                      {"init_spread", 0.05}}},
                    {"max_evaluations", kBudget},
                    {"seed", 3},
                    {"swarm", {{"groups", 1}, {"agents_per_group", kAgents}, {"exchange_period", 1}}},
                    {"simulator", {{"physics", "fast"}}},
                    {"distributed", {{"retry_s", 30}}}};
  TrainRun r(cfg, "sim", {}, GAITSWARM_SOURCE_DIR);
  ASSERT_TRUE(wait_for([&] { return r.evaluations() >= 2; }, 60s)) << r.log();
  const pid_t sim = r.live_pid("sim0.1");
  ASSERT_GT(sim, 0);
  // Longer than the agent's simulator read timeout (3 s) and the automatic deadline.
  constexpr auto kStopped = 10s;
  ASSERT_EQ(::kill(sim, SIGSTOP), 0);
  struct Resume {
    pid_t pid;
    ~Resume() { ::kill(pid, SIGCONT); }
  } resume{sim};
  const auto stopped_at = Clock::now();
  const std::uint64_t evals_at_stop = r.evaluations();
  // The run goes on without the stopped simulator (its agent's particle is continued).
  const bool progressed = wait_for([&] { return r.evaluations() >= evals_at_stop + 2; }, kStopped);
  std::this_thread::sleep_until(stopped_at + kStopped);  // the fault's duration, not a sync
  ::kill(sim, SIGCONT);
  EXPECT_TRUE(progressed) << "no evaluation while the simulator was stopped\n" << r.log();
  ASSERT_TRUE(r.wait_exit(120s)) << r.log();
  ASSERT_EQ(r.exit_code(), 0) << r.log();
  expect_consistent_run(r.run_dir(), 1, kAgents, kBudget);
  std::cout << "[faults] SIGSTOP of sim0.1 for " << kStopped.count() << " s; "
            << takeovers_of(read_journals(r.run_dir(), 1)) << " takeovers\n";
}

// ---- 3c: a swap daemon cut off from the master ---------------------------------------------------

TEST(Fault, SwapCutOffFromTheMasterByAFirewallRule) {
  if (::geteuid() != 0) GTEST_SKIP() << "network namespaces need root";
  NetnsPair ns;
  if (!ns.error().empty()) GTEST_SKIP() << ns.error();
  constexpr int kAgents = 3, kBudget = 1500;
  Cluster c(rastrigin_config(1, kAgents, 2, kBudget, 5.0, 0.0), "netns",
            {.master_prefix = ns.prefix_a(), .swap_prefix = ns.prefix_b(), .master_ip = "10.213.0.1",
             .slowdowns = {1.0, 1.0, 1.0}});
  ASSERT_TRUE(c.started()) << c.logs();
  struct Cut {
    const NetnsPair& ns;
    double total_s = 0;
    int cuts = 0;
    /// Cuts for at least `d`, and on until `until` holds (at most 30 s more).
    bool apply(bool reset, std::chrono::milliseconds d, const Cluster& cl, std::uint64_t& frozen_lines,
               const std::function<bool()>& until = [] { return true; }) {
      if (!ns.cut(reset)) return false;
      ++cuts;
      const auto start = Clock::now();
      std::this_thread::sleep_for(d);  // the fault's duration, not a sync
      const bool noticed = wait_for(until, 30s);
      frozen_lines = cl.journal_lines();
      const bool ok = ns.restore();
      total_s += std::chrono::duration<double>(Clock::now() - start).count();
      return ok && noticed;
    }
    ~Cut() { ns.restore(); }
  } cut{ns};
  std::uint64_t lines = 0;
  ASSERT_TRUE(wait_for([&] { return c.evaluations() >= 300; }, 60s)) << c.logs();
  // 1: packets dropped for 4 s (the sessions survive on TCP retransmission).
  ASSERT_TRUE(cut.apply(false, 4s, c, lines));
  ASSERT_TRUE(wait_for([&] { return c.journal_lines() > lines + 30; }, 30s)) << "no progress after the cut\n" << c.logs();
  ASSERT_TRUE(wait_for([&] { return c.evaluations() >= 800; }, 60s)) << c.logs();
  // 2: connections reset for at least 3 s, and until the swap has seen its connection reset (a reset
  // needs a segment to answer: the cut lasts until the next exchange); the swap reconnects once the
  // link is back.
  const auto reset_seen = [&] { return slurp(c.dir() / "swap.log").find("master connection closed") != std::string::npos; };
  ASSERT_TRUE(cut.apply(true, 3s, c, lines, reset_seen)) << "the reset cut was not noticed\n" << c.logs();
  ASSERT_TRUE(c.wait_all_exit(120s)) << c.logs();
  expect_consistent_run(c.dir(), 1, kAgents, kBudget, /*has_history=*/false);
  std::cout << "[faults] " << cut.cuts << " cuts of the swap's namespace from the master's (" << cut.total_s
            << " s in total: 4 s DROP, then REJECT tcp-reset until the swap saw it)\n";
}

}  // namespace
