#include "gaitswarm/experiment/train.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "gaitswarm/agent_client/agent.hpp"
#include "gaitswarm/agent_client/fitness_backend.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/experiment/server_ready.hpp"
#include "gaitswarm/experiment/supervisor.hpp"
#include "gaitswarm/experiment/train_progress.hpp"
#include "gaitswarm/master/history.hpp"
#include "gaitswarm/master/master.hpp"
#include "gaitswarm/net/auth.hpp"
#include "gaitswarm/problem/train_config.hpp"

namespace gaitswarm::experiment {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::atomic<int> g_signal{0};
std::atomic<bool> g_interrupted{false};  // set by Ctrl-C, never cleared (layered stages stop)
extern "C" void on_train_signal(int sig) {
  g_signal = sig;
  g_interrupted = true;
}

/// The run directory: the one to resume, or a new one holding a copy of the checked config.
fs::path prepare_run_dir(const TrainOptions& a) {
  if (!a.resume.empty()) {
    const fs::path dir = a.resume;
    if (!fs::exists(dir / "config.json")) throw ConfigError(dir.string() + ": not a run directory (no config.json)");
    return dir;
  }
  if (a.config.empty()) throw ConfigError("train: CONFIG is required (or --resume DIR)");
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  const fs::path dir =
      a.out.empty() ? fs::path("runs") / (std::string(stamp) + "-" + fs::path(a.config).stem().string()) : fs::path(a.out);
  if (fs::exists(dir / "master.json")) throw ConfigError(dir.string() + ": holds a run already; use --resume " + dir.string());
  // Validate the config and everything it names (a gait objective's parameter table, base
  // walk and fitness config) before anything is written: a config error leaves no run directory.
  agent_client::make_backend(problem::load_train_config(a.config));
  fs::create_directories(dir);
  fs::copy_file(a.config, dir / "config.json", fs::copy_options::overwrite_existing);
  return dir;
}

/// --token-file for the daemons: the given file, nothing ($GAITSWARM_TOKEN is inherited) or a
/// new RUN/token (0600).
std::vector<std::string> token_arguments(const TrainOptions& a, const fs::path& dir) {
  if (!a.token_file.empty()) return {"--token-file", a.token_file};
  if (std::getenv("GAITSWARM_TOKEN") != nullptr) return {};
  const fs::path tf = dir / "token";
  if (!fs::exists(tf)) {
    atomic_write_file(tf, net::to_hex(net::random_bytes(32)) + "\n");
    ::chmod(tf.c_str(), 0600);
  }
  return {"--token-file", tf.string()};
}

/// Every process of one run, registered with the supervisor in start order.
struct Topology {
  Proc master;
  std::vector<Proc> swaps, agents, sims;
  std::vector<std::pair<int, int>> sim_ports;  ///< {agent, monitor} of each agent's simulator

  Topology(const problem::TrainConfig& config, Supervisor& sup)
      : swaps(static_cast<std::size_t>(config.groups())),
        agents(static_cast<std::size_t>(config.groups() * config.agents_per_group())),
        // Gait runs: one simulator per agent (sync mode steps only when every agent of a server
        // has replied, so agents sharing one would stall each other between evaluations).
        sims(config.run.objective.is_gait() ? agents.size() : 0),
        sim_ports(sims.size()) {
    for (auto& sp : sims) sup.all_.push_back(&sp);
    sup.all_.push_back(&master);
    for (auto& s : swaps) sup.all_.push_back(&s);
    for (auto& ag : agents) sup.all_.push_back(&ag);
  }
};

void kill_all(const Supervisor& sup, int sig) {
  for (auto* p : sup.all_)
    if (p->pid > 0 && !p->done) ::kill(p->pid, sig);
}

/// The simulators (gait runs), each on ports it reports; external servers checked to be in
/// the training profile before any daemon starts.
void start_simulators(Supervisor& sup, Topology& t, const problem::TrainConfig& config, const fs::path& dir) {
  const auto k = static_cast<std::size_t>(config.agents_per_group());
  const bool external = !config.simulator.rcssserver3d.empty();
  for (std::size_t i = 0; i < t.sims.size(); ++i) {
    auto& sp = t.sims[i];
    sp.name = "sim" + std::to_string(i / k) + "." + std::to_string(i % k);
    sp.daemon = false;
    if (external) {
      t.sim_ports[i] = {free_tcp_port(), free_tcp_port()};
      sp.exe = config.simulator.rcssserver3d;
      sp.args = {"--agent-port", std::to_string(t.sim_ports[i].first), "--server-port", std::to_string(t.sim_ports[i].second)};
      sup.spawn(sp, false);
      continue;
    }
    const fs::path pf = dir / (sp.name + ".ports.json");
    fs::remove(pf);
    sp.args = {"sim", "--agent-port", "0", "--server-port", "0", "--port-file", pf.string(), "--training",
               "--physics", config.simulator.physics, "--seed", std::to_string(derive_seed(config.run.seed, 7, i) % 1000000)};
    sup.spawn(sp, false);
  }
  // A stock rcssserver3d would fail every evaluation, hours later in the logs.
  for (std::size_t i = 0; i < t.sims.size() && external; ++i)
    wait_training_server(t.sims[i].name + " (" + t.sims[i].exe + ", log " + sup.log_of(t.sims[i]).string() + ")",
                         t.sims[i].pid, t.sim_ports[i].first, std::chrono::seconds(60));
  for (std::size_t i = 0; i < t.sims.size() && !external; ++i) {
    auto& sp = t.sims[i];
    t.sim_ports[i] = sup.wait_sim_ports(dir / (sp.name + ".ports.json"), sp, 30);
    // A restarted simulator comes back on the same ports.
    sp.args[2] = std::to_string(t.sim_ports[i].first);
    sp.args[4] = std::to_string(t.sim_ports[i].second);
  }
}

void start_master(Supervisor& sup, Proc& master, const TrainOptions& a, const fs::path& dir, bool resume) {
  auto log = logger("train");
  master.name = "master";
  master.args = {"master", "--config", (dir / "config.json").string(), "--out", dir.string(),
                 "--port-file", (dir / "master.port").string()};
  if (!a.status.empty()) {
    fs::remove(dir / "status.port");
    master.args.insert(master.args.end(), {"--status", a.status});
  }
  fs::remove(dir / "master.port");
  master.listen = "127.0.0.1:0";
  sup.spawn(master, resume);
  master.listen = sup.wait_port(dir / "master.port", master, 30);
  if (!a.status.empty()) {
    // A restarted master serves the page on the port it got the first time.
    const std::string bound = sup.wait_port(dir / "status.port", master, 30);
    const auto host = bound.substr(0, bound.rfind(':'));
    const auto port = bound.substr(bound.rfind(':') + 1);
    const auto wanted = a.status.substr(0, a.status.rfind(':'));
    master.args.back() = wanted + ":" + port;
    log->info("status page: http://{}:{}/", wanted == "0.0.0.0" ? host : wanted, port);
  }
}

void start_swaps_and_agents(Supervisor& sup, Topology& t, const problem::TrainConfig& config, const fs::path& dir,
                            bool resume) {
  const int groups = config.groups(), k = config.agents_per_group();
  for (int g = 0; g < groups; ++g) {
    auto& s = t.swaps[static_cast<std::size_t>(g)];
    const fs::path pf = dir / ("swap_g" + std::to_string(g) + ".port");
    fs::remove(pf);
    s.name = "swap" + std::to_string(g);
    s.args = {"swap", "--master", t.master.listen, "--group", std::to_string(g), "--state-dir", dir.string(),
              "--port-file", pf.string(), "--retry", std::to_string(config.distributed.retry_s)};
    s.listen = "127.0.0.1:0";
    sup.spawn(s, resume);
  }
  for (int g = 0; g < groups; ++g) {
    auto& s = t.swaps[static_cast<std::size_t>(g)];
    s.listen = sup.wait_port(dir / ("swap_g" + std::to_string(g) + ".port"), s, 30);
    for (int i = 0; i < k; ++i) {
      auto& ag = t.agents[static_cast<std::size_t>(g * k + i)];
      ag.name = "agent" + std::to_string(g) + "." + std::to_string(i);
      ag.args = {"agent", "--swap", s.listen, "--retry", std::to_string(config.distributed.retry_s)};
      if (!t.sims.empty()) {
        const auto& [ap, mp] = t.sim_ports[static_cast<std::size_t>(g * k + i)];
        ag.args.insert(ag.args.end(), {"--host", "127.0.0.1", "--port", std::to_string(ap), "--monitor-port", std::to_string(mp)});
      }
      sup.spawn(ag, false);
    }
  }
}

/// The supervision loop's state: what is stopping since when, and how the run ended.
struct Supervision {
  bool stopping = false, master_ok = false, sims_stopping = false, profile_failure = false;
  std::optional<Clock::time_point> stop_at, sims_stop_at;

  void stop_now() {
    stopping = true;
    stop_at = Clock::now();
  }
};

/// Collects the processes that exited: a clean master ends the run, an agent whose simulator is
/// not in the training profile stops it, anything else that died is restarted.
void reap(Supervisor& sup, Topology& t, Supervision& s, const TrainOptions& a) {
  auto log = logger("train");
  for (auto* p : sup.all_) {
    if (p->done || p->pid <= 0) continue;
    int status = 0;
    if (::waitpid(p->pid, &status, WNOHANG) != p->pid) continue;
    const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    p->done = true;
    p->exit_status = status;
    if (p == &t.master && clean) {
      s.master_ok = true;
      if (!s.stopping) s.stop_now();
    } else if (!s.stopping && p->args.front() == "agent" && WIFEXITED(status) &&
               WEXITSTATUS(status) == agent_client::Agent::kExitServerProfile) {
      log->error("{}: its simulator is not in the training profile (see {}); stopping", p->name, sup.log_of(*p).string());
      s.stop_now();
      s.profile_failure = true;
      if (!t.master.done) ::kill(t.master.pid, SIGINT);
    } else if (!s.stopping && !s.sims_stopping && !clean && p->restarts < a.max_restarts) {
      ++p->restarts;
      log->warn("{} died ({}); restarting ({} of {})", p->name,
                WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) : "exit " + std::to_string(WEXITSTATUS(status)),
                p->restarts, a.max_restarts);
      sup.spawn(*p, /*resume=*/p->args.front() != "agent");
    }
    sup.write_pids();
  }
}

/// Signals in order: the simulators once every daemon finished (rcssserver3d stops on SIGINT,
/// not in multi-threaded mode: SIGKILL after a grace), everything after a stop's grace.
void escalate(Supervisor& sup, Topology& t, Supervision& s, const TrainOptions& a) {
  const bool daemons_done = std::all_of(sup.all_.begin(), sup.all_.end(), [](const Proc* p) { return p->done || !p->daemon; });
  if (daemons_done && !s.sims_stopping) {
    s.sims_stopping = true;
    s.sims_stop_at = Clock::now();
    for (auto& sp : t.sims)
      if (sp.pid > 0 && !sp.done) ::kill(sp.pid, sp.exe.empty() ? SIGTERM : SIGINT);
  }
  if (s.sims_stop_at && Clock::now() - *s.sims_stop_at > std::chrono::seconds(5))
    for (auto& sp : t.sims)
      if (sp.pid > 0 && !sp.done) ::kill(sp.pid, SIGKILL);
  if (s.stopping && s.stop_at && Clock::now() - *s.stop_at > std::chrono::seconds(10)) kill_all(sup, SIGTERM);
  if (s.stopping && s.stop_at && Clock::now() - *s.stop_at > std::chrono::seconds(15)) kill_all(sup, SIGKILL);
  if (t.master.done && !s.master_ok && t.master.restarts >= a.max_restarts && !s.stopping) {
    logger("train")->error("master keeps failing; stopping");
    s.stop_now();
    kill_all(sup, SIGTERM);
  }
}

/// Supervises until every process has finished.
Supervision supervise(Supervisor& sup, Topology& t, const TrainOptions& a, const fs::path& dir) {
  Supervision s;
  TrainProgress progress(dir / "progress.json");
  while (true) {
    if (g_signal && !s.stopping) {
      logger("train")->info("interrupted: stopping the master (results so far are written)");
      s.stop_now();
      if (!t.master.done) ::kill(t.master.pid, SIGINT);
      g_signal = 0;
    }
    reap(sup, t, s, a);
    if (std::all_of(sup.all_.begin(), sup.all_.end(), [](const Proc* p) { return p->done; })) break;
    escalate(sup, t, s, a);
    progress.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // supervision poll period
  }
  progress.end();
  return s;
}

/// history.csv from the journals, and the run's result in the log.
void finish_run(const problem::TrainConfig& config, const fs::path& dir) {
  auto log = logger("train");
  const auto d = agent_client::describe_problem(config);  // the names, without a backend
  const std::vector<std::string> names = d ? d->names : std::vector<std::string>{};
  const auto rows = master::write_history_csv(dir, names, config.run.objective.sense());
  try {
    const auto best = nlohmann::json::parse(read_file(dir / "best.json"));
    log->info("finished ({}): best cost {} after {} evaluations; {} history rows; results in {}",
              best.value("stop_reason", nlohmann::json("?")).dump(), best.at("cost").dump(),
              best.at("evaluations").dump(), rows, dir.string());
  } catch (const std::exception&) {
    log->warn("no best.json written (no exchange completed); {} history rows in {}", rows, dir.string());
  }
}

}  // namespace

bool train_interrupted() { return g_interrupted; }

int run_train(const TrainOptions& a) {
  auto log = logger("train");
  const bool resume = !a.resume.empty();
  const fs::path dir = prepare_run_dir(a);
  const auto config = problem::load_train_config(dir / "config.json");
  if (resume) {
    if (const auto reason = master::finished_run(config, dir)) {
      // Nothing to evaluate: start no process, leave the results as they are.
      log->info("run in {} already finished ({}); nothing to do, results unchanged", dir.string(), *reason);
      return 0;
    }
  }
  const std::vector<std::string> token_args = token_arguments(a, dir);

  std::signal(SIGINT, on_train_signal);
  std::signal(SIGTERM, on_train_signal);
  Supervisor sup(dir, token_args, g_signal, a.executable);
  Topology t(config, sup);
  try {
    start_simulators(sup, t, config, dir);
    start_master(sup, t.master, a, dir, resume);
    start_swaps_and_agents(sup, t, config, dir, resume);
  } catch (...) {
    kill_all(sup, SIGKILL);
    for (auto* p : sup.all_)
      if (p->pid > 0) ::waitpid(p->pid, nullptr, 0);
    throw;
  }
  log->info("run directory {}: master {}, {} groups x {} agents", dir.string(), t.master.listen, config.groups(),
            config.agents_per_group());
  const Supervision s = supervise(sup, t, a, dir);
  finish_run(config, dir);
  return s.master_ok && !s.profile_failure ? 0 : 1;
}

}  // namespace gaitswarm::experiment
