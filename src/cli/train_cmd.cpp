// `gaitswarm train`: the whole training topology on this host (master, G swap daemons, K agents
// per group), supervised: a process that dies is restarted with --resume and the run goes on;
// Ctrl-C stops the master first (results so far are written), then everything else.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>
#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange without it

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "cli/commands.hpp"
#include "cli/daemon_common.hpp"
#include "cli/server_ready.hpp"
#include "cli/validate.hpp"
#include "gaitswarm/agent_client/agent.hpp"
#include "gaitswarm/agent_client/fitness_backend.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/master/history.hpp"
#include "gaitswarm/master/master.hpp"
#include "gaitswarm/net/auth.hpp"

namespace gaitswarm::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
std::atomic<int> g_signal{0};
std::atomic<bool> g_interrupted{false};  // set by Ctrl-C, never cleared (layered stages stop)
extern "C" void on_train_signal(int sig) {
  g_signal = sig;
  g_interrupted = true;
}

struct Proc {
  std::string name;             // "master", "swap0", "agent0.3"
  std::vector<std::string> args;  // without --resume / --listen
  std::string listen;           // "127.0.0.1:PORT" once known (restarts keep the port)
  bool daemon = true;           // a gaitswarm daemon (gets --listen/--resume/--token-file); false: a simulator
  std::string exe;              // program to run; empty = this executable
  pid_t pid = -1;
  int restarts = 0;
  bool done = false;
  int exit_status = 0;
};

class Supervisor {
 public:
  Supervisor(fs::path dir, std::vector<std::string> token_args)
      : dir_(std::move(dir)), token_args_(std::move(token_args)), exe_(fs::read_symlink("/proc/self/exe")) {
    fs::create_directories(dir_ / "logs");
  }

  void spawn(Proc& p, bool resume) {
    std::vector<std::string> argv{p.exe.empty() ? exe_.string() : p.exe};
    argv.insert(argv.end(), p.args.begin(), p.args.end());
    if (p.daemon) {
      if (!p.listen.empty()) argv.insert(argv.end(), {"--listen", p.listen});
      if (resume) argv.emplace_back("--resume");
      argv.insert(argv.end(), token_args_.begin(), token_args_.end());
    }
    const std::string log = (dir_ / "logs" / (p.name + ".log")).string();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      ::setpgid(0, 0);  // Ctrl-C reaches the supervisor only; it stops the children in order
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        ::close(fd);
      }
      std::vector<char*> cargv;
      for (auto& s : argv) cargv.push_back(s.data());
      cargv.push_back(nullptr);
      ::execvp(cargv[0], cargv.data());
      ::_exit(127);
    }
    p.pid = pid;
    p.done = false;
    write_pids();
  }

  /// Waits for `file` to hold a port while `p` lives; throws on timeout or if `p` died.
  std::string wait_port(const fs::path& file, Proc& p, double timeout_s) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < deadline) {
      std::ifstream in(file);
      int port = 0;
      if (in >> port && port > 0) return "127.0.0.1:" + std::to_string(port);
      int status = 0;
      if (::waitpid(p.pid, &status, WNOHANG) == p.pid)
        throw std::runtime_error(p.name + " exited during start-up; see " + (dir_ / "logs" / (p.name + ".log")).string());
      if (g_signal) throw std::runtime_error("interrupted during start-up");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling a file: no event to wait on
    }
    throw std::runtime_error(p.name + " did not report its port within " + std::to_string(timeout_s) + " s");
  }

  /// Waits for a `gaitswarm sim --port-file` JSON while `p` lives; returns {agent, monitor}.
  std::pair<int, int> wait_sim_ports(const fs::path& file, Proc& p, double timeout_s) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < deadline) {
      try {
        const auto j = nlohmann::json::parse(gaitswarm::read_file(file));
        return {j.at("agent_port").get<int>(), j.at("monitor_port").get<int>()};
      } catch (const std::exception&) {
        // not written yet, or partially
      }
      int status = 0;
      if (::waitpid(p.pid, &status, WNOHANG) == p.pid)
        throw std::runtime_error(p.name + " exited during start-up; see " + (dir_ / "logs" / (p.name + ".log")).string());
      if (g_signal) throw std::runtime_error("interrupted during start-up");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling a file: no event to wait on
    }
    throw std::runtime_error(p.name + " did not report its ports within " + std::to_string(timeout_s) + " s");
  }

  void write_pids() {
    nlohmann::json j = nlohmann::json::object();
    for (const auto* p : all_) j[p->name] = {{"pid", p->pid}, {"restarts", p->restarts}, {"done", p->done}};
    gaitswarm::atomic_write_file(dir_ / "processes.json", j.dump(2) + "\n");
  }

  std::vector<Proc*> all_;
  fs::path dir_;
  std::vector<std::string> token_args_;
  fs::path exe_;
};

/// A TCP port on 127.0.0.1 that was free a moment ago (for programs that cannot bind port 0 and
/// report it, such as rcssserver3d).
int free_tcp_port() {
  namespace asio = boost::asio;
  asio::io_context io;
  asio::ip::tcp::acceptor acc(io, asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return acc.local_endpoint().port();
}

std::string fmt_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}

struct TrainArgs {
  std::string config, out, resume, token_file, status;
  int max_restarts = 50;
};

int run_train(const TrainArgs& a) {
  auto log = logger("train");
  const bool resume = !a.resume.empty();
  fs::path dir;
  if (resume) {
    dir = a.resume;
    if (!fs::exists(dir / "config.json")) throw gaitswarm::ConfigError(dir.string() + ": not a run directory (no config.json)");
  } else {
    if (a.config.empty()) throw gaitswarm::ConfigError("train: CONFIG is required (or --resume DIR)");
    char stamp[32];
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
    dir = a.out.empty() ? fs::path("runs") / (std::string(stamp) + "-" + fs::path(a.config).stem().string()) : fs::path(a.out);
    if (fs::exists(dir / "master.json")) throw gaitswarm::ConfigError(dir.string() + ": holds a run already; use --resume " + dir.string());
    // Validate the config and everything it names (a gait objective's parameter table, base
    // walk and fitness config) before anything is written: a config error leaves no run directory.
    agent_client::make_backend(problem::load_train_config(a.config));
    fs::create_directories(dir);
    fs::copy_file(a.config, dir / "config.json", fs::copy_options::overwrite_existing);
  }
  const auto config = problem::load_train_config(dir / "config.json");
  if (resume) {
    if (const auto reason = master::finished_run(config, dir)) {
      // Nothing to evaluate: start no process, leave the results as they are.
      log->info("run in {} already finished ({}); nothing to do, results unchanged", dir.string(), *reason);
      return 0;
    }
  }

  std::vector<std::string> token_args;
  if (!a.token_file.empty()) {
    token_args = {"--token-file", a.token_file};
  } else if (std::getenv("GAITSWARM_TOKEN") == nullptr) {
    const fs::path tf = dir / "token";
    if (!fs::exists(tf)) {
      gaitswarm::atomic_write_file(tf, net::to_hex(net::random_bytes(32)) + "\n");
      ::chmod(tf.c_str(), 0600);
    }
    token_args = {"--token-file", tf.string()};
  }

  std::signal(SIGINT, on_train_signal);
  std::signal(SIGTERM, on_train_signal);
  Supervisor sup(dir, token_args);
  const int groups = config.groups(), k = config.agents_per_group();
  Proc master;
  master.name = "master";
  master.args = {"master", "--config", (dir / "config.json").string(), "--out", dir.string(),
                 "--port-file", (dir / "master.port").string()};
  if (!a.status.empty()) {
    fs::remove(dir / "status.port");
    master.args.insert(master.args.end(), {"--status", a.status});
  }
  std::vector<Proc> swaps(static_cast<std::size_t>(groups));
  std::vector<Proc> agents(static_cast<std::size_t>(groups * k));
  // Gait runs: one simulator per agent (sync mode steps only when every agent of a server has
  // replied, so agents sharing one would stall each other between evaluations).
  const bool gait = config.run.objective.is_gait();
  std::vector<Proc> sims(gait ? agents.size() : 0);
  std::vector<std::pair<int, int>> sim_ports(sims.size());
  for (auto& sp : sims) sup.all_.push_back(&sp);
  sup.all_.push_back(&master);
  for (auto& s : swaps) sup.all_.push_back(&s);
  for (auto& ag : agents) sup.all_.push_back(&ag);

  std::vector<Proc*> started;
  auto kill_all = [&](int sig) {
    for (auto* p : sup.all_)
      if (p->pid > 0 && !p->done) ::kill(p->pid, sig);
  };
  try {
    for (std::size_t i = 0; i < sims.size(); ++i) {
      auto& sp = sims[i];
      sp.name = "sim" + std::to_string(i / static_cast<std::size_t>(k)) + "." + std::to_string(i % static_cast<std::size_t>(k));
      sp.daemon = false;
      if (!config.simulator.rcssserver3d.empty()) {
        sim_ports[i] = {free_tcp_port(), free_tcp_port()};
        sp.exe = config.simulator.rcssserver3d;
        sp.args = {"--agent-port", std::to_string(sim_ports[i].first), "--server-port", std::to_string(sim_ports[i].second)};
        sup.spawn(sp, false);
        continue;
      }
      const fs::path pf = dir / (sp.name + ".ports.json");
      fs::remove(pf);
      sp.args = {"sim", "--agent-port", "0", "--server-port", "0", "--port-file", pf.string(), "--training",
                 "--physics", config.simulator.physics, "--seed", std::to_string(gaitswarm::derive_seed(config.run.seed, 7, i) % 1000000)};
      sup.spawn(sp, false);
    }
    // External servers: each must take a NAO and be in the training profile before any daemon
    // starts (a stock rcssserver3d would fail every evaluation, hours later in the logs).
    for (std::size_t i = 0; i < sims.size() && !config.simulator.rcssserver3d.empty(); ++i)
      wait_training_server(sims[i].name + " (" + sims[i].exe + ", log " + (dir / "logs" / (sims[i].name + ".log")).string() + ")",
                           sims[i].pid, sim_ports[i].first, std::chrono::seconds(60));
    for (std::size_t i = 0; i < sims.size() && config.simulator.rcssserver3d.empty(); ++i) {
      auto& sp = sims[i];
      sim_ports[i] = sup.wait_sim_ports(dir / (sp.name + ".ports.json"), sp, 30);
      // A restarted simulator comes back on the same ports.
      sp.args[2] = std::to_string(sim_ports[i].first);
      sp.args[4] = std::to_string(sim_ports[i].second);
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
    for (int g = 0; g < groups; ++g) {
      auto& s = swaps[static_cast<std::size_t>(g)];
      const fs::path pf = dir / ("swap_g" + std::to_string(g) + ".port");
      fs::remove(pf);
      s.name = "swap" + std::to_string(g);
      s.args = {"swap", "--master", master.listen, "--group", std::to_string(g), "--state-dir", dir.string(),
                "--port-file", pf.string(), "--retry", std::to_string(config.distributed.retry_s)};
      s.listen = "127.0.0.1:0";
      sup.spawn(s, resume);
    }
    for (int g = 0; g < groups; ++g) {
      auto& s = swaps[static_cast<std::size_t>(g)];
      s.listen = sup.wait_port(dir / ("swap_g" + std::to_string(g) + ".port"), s, 30);
      for (int i = 0; i < k; ++i) {
        auto& ag = agents[static_cast<std::size_t>(g * k + i)];
        ag.name = "agent" + std::to_string(g) + "." + std::to_string(i);
        ag.args = {"agent", "--swap", s.listen, "--retry", std::to_string(config.distributed.retry_s)};
        if (gait) {
          const auto& [ap, mp] = sim_ports[static_cast<std::size_t>(g * k + i)];
          ag.args.insert(ag.args.end(), {"--host", "127.0.0.1", "--port", std::to_string(ap), "--monitor-port", std::to_string(mp)});
        }
        sup.spawn(ag, false);
      }
    }
  } catch (...) {
    kill_all(SIGKILL);
    for (auto* p : sup.all_)
      if (p->pid > 0) ::waitpid(p->pid, nullptr, 0);
    throw;
  }
  log->info("run directory {}: master {}, {} groups x {} agents", dir.string(), master.listen, groups, k);

  const bool live = ::isatty(2) != 0;
  bool stopping = false, master_ok = false, sims_stopping = false, profile_failure = false;
  std::optional<Clock::time_point> stop_at, sims_stop_at;
  auto last_print = Clock::now() - std::chrono::seconds(10);
  // Rate over everything this process has seen (progress.json moves at exchanges only, so a
  // short window swings between 0 and bursts): first reading, then the latest.
  std::optional<std::pair<double, Clock::time_point>> first_evals;
  double rate = 0;
  while (true) {
    if (g_signal && !stopping) {
      log->info("interrupted: stopping the master (results so far are written)");
      stopping = true;
      stop_at = Clock::now();
      if (!master.done) ::kill(master.pid, SIGINT);
      g_signal = 0;
    }
    for (auto* p : sup.all_) {
      if (p->done || p->pid <= 0) continue;
      int status = 0;
      if (::waitpid(p->pid, &status, WNOHANG) != p->pid) continue;
      const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      p->done = true;
      p->exit_status = status;
      if (p == &master && clean) {
        master_ok = true;
        if (!stopping) {
          stopping = true;
          stop_at = Clock::now();
        }
      } else if (!stopping && p->args.front() == "agent" && WIFEXITED(status) &&
                 WEXITSTATUS(status) == agent_client::Agent::kExitServerProfile) {
        log->error("{}: its simulator is not in the training profile (see {}); stopping", p->name,
                   (dir / "logs" / (p->name + ".log")).string());
        stopping = true;
        profile_failure = true;
        stop_at = Clock::now();
        if (!master.done) ::kill(master.pid, SIGINT);
      } else if (!stopping && !sims_stopping && !clean && p->restarts < a.max_restarts) {
        ++p->restarts;
        log->warn("{} died ({}); restarting ({} of {})", p->name,
                  WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) : "exit " + std::to_string(WEXITSTATUS(status)),
                  p->restarts, a.max_restarts);
        sup.spawn(*p, /*resume=*/p->args.front() != "agent");
      }
      sup.write_pids();
    }
    const bool all_done = std::all_of(sup.all_.begin(), sup.all_.end(), [](const Proc* p) { return p->done; });
    if (all_done) break;
    // The simulators serve the daemons: stop them once every daemon has finished.
    const bool daemons_done = std::all_of(sup.all_.begin(), sup.all_.end(), [](const Proc* p) { return p->done || !p->daemon; });
    if (daemons_done && !sims_stopping) {
      // rcssserver3d stops on SIGINT (not in multi-threaded mode: SIGKILL after a grace below).
      sims_stopping = true;
      sims_stop_at = Clock::now();
      for (auto& sp : sims)
        if (sp.pid > 0 && !sp.done) ::kill(sp.pid, sp.exe.empty() ? SIGTERM : SIGINT);
    }
    if (sims_stop_at && Clock::now() - *sims_stop_at > std::chrono::seconds(5))
      for (auto& sp : sims)
        if (sp.pid > 0 && !sp.done) ::kill(sp.pid, SIGKILL);
    if (stopping && stop_at && Clock::now() - *stop_at > std::chrono::seconds(10)) kill_all(SIGTERM);
    if (stopping && stop_at && Clock::now() - *stop_at > std::chrono::seconds(15)) kill_all(SIGKILL);
    if (master.done && !master_ok && master.restarts >= a.max_restarts && !stopping) {
      log->error("master keeps failing; stopping");
      stopping = true;
      stop_at = Clock::now();
      kill_all(SIGTERM);
    }

    if (Clock::now() - last_print >= std::chrono::seconds(live ? 1 : 5)) {
      last_print = Clock::now();
      try {
        const auto p = nlohmann::json::parse(gaitswarm::read_file(dir / "progress.json"));
        const double evals = p.at("evaluations").get<double>();
        const double budget = p.at("max_evaluations").get<double>();
        if (!first_evals) first_evals = {evals, Clock::now()};
        const double dt = std::chrono::duration<double>(Clock::now() - first_evals->second).count();
        if (dt > 1.0 && evals > first_evals->first) rate = (evals - first_evals->first) / dt;
        char line[256];
        std::snprintf(line, sizeof line, "evaluations %.0f/%.0f  best cost %s  %.1f eval/s  ETA %s", evals, budget,
                      p.at("best_cost").is_null() ? "-" : std::to_string(p.at("best_cost").get<double>()).c_str(), rate,
                      rate > 0 ? fmt_duration((budget - evals) / rate).c_str() : "?");
        if (live) {
          std::cerr << "\r\033[K" << line << std::flush;
        } else {
          log->info("{}", line);
        }
      } catch (const std::exception&) {
        // No exchange completed yet.
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // supervision poll period
  }
  if (live) std::cerr << "\n";

  std::vector<std::string> names;
  try {
    names = agent_client::make_backend(config)->parameter_names();
  } catch (const gaitswarm::ConfigError&) {
  }
  const auto rows = master::write_history_csv(dir, names, config.run.objective.sense());
  try {
    const auto best = nlohmann::json::parse(gaitswarm::read_file(dir / "best.json"));
    log->info("finished ({}): best cost {} after {} evaluations; {} history rows; results in {}",
              best.value("stop_reason", nlohmann::json("?")).dump(), best.at("cost").dump(),
              best.at("evaluations").dump(), rows, dir.string());
  } catch (const std::exception&) {
    log->warn("no best.json written (no exchange completed); {} history rows in {}", rows, dir.string());
  }
  return master_ok && !profile_failure ? 0 : 1;
}

/// Layered learning (Tao et al. 2021): a config {"layered": [{"name": N, "config": FILE,
/// "base": "previous"}, ...]} trains its stages in order into DIR/<name>/; a stage with
/// "base": "previous" starts from the previous stage's best.json (objective.base). A stage that
/// already finished (best.json with a stop reason) is kept, so --resume DIR continues where a
/// crash left off. Writes DIR/layered.json with every stage's result.
bool is_layered(const fs::path& config) {
  try {
    const auto j = nlohmann::json::parse(gaitswarm::read_file(config));
    return j.is_object() && j.contains("layered");
  } catch (const std::exception&) {
    return false;  // the normal path reports the error
  }
}

int run_layered(const TrainArgs& a) {
  auto log = logger("train");
  const bool resume = !a.resume.empty();
  const fs::path dir = resume ? fs::path(a.resume) : (a.out.empty() ? fs::path("runs") / fs::path(a.config).stem() : fs::path(a.out));
  const fs::path src = resume ? dir / "layered_config.json" : fs::path(a.config);
  const auto j = nlohmann::json::parse(gaitswarm::read_file(src), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw gaitswarm::ConfigError(src.string() + ": not a JSON object");
  for (const auto& [k, v] : j.items())
    if (k != "layered") throw gaitswarm::ConfigError(src.string() + ": key \"" + k + "\": unknown (a layered config has only \"layered\")");
  const auto& stages = j.at("layered");
  if (!stages.is_array() || stages.empty()) throw gaitswarm::ConfigError(src.string() + ": key \"layered\" must be a non-empty array of stages");
  struct Stage {
    std::string name;
    nlohmann::json cfg;
    std::optional<ValidateOptions> validate;
  };
  std::vector<Stage> plan;
  // The result a stage hands on: its validated.json when it is validated, else best.json.
  auto result_of = [&](const Stage& st) { return dir / st.name / (st.validate ? "validated.json" : "best.json"); };
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const auto& st = stages[i];
    const std::string where = src.string() + ": layered[" + std::to_string(i) + "]";
    if (!st.is_object() || !st.contains("name") || !st.at("name").is_string() || !st.contains("config") || !st.at("config").is_string())
      throw gaitswarm::ConfigError(where + " needs \"name\" and \"config\" (strings)");
    for (const auto& [k, v] : st.items())
      if (k != "name" && k != "config" && k != "base" && k != "validate")
        throw gaitswarm::ConfigError(where + ": key \"" + k + "\": unknown");
    const std::string name = st.at("name").get<std::string>();
    if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos)
      throw gaitswarm::ConfigError(where + ": bad stage name \"" + name + "\"");
    auto cfg = ConfigReader::from_file(fitness::resolve_config_path(st.at("config").get<std::string>())).json();
    if (st.contains("base")) {
      if (st.at("base") != "previous" || i == 0) throw gaitswarm::ConfigError(where + ": \"base\" can only be \"previous\", from the second stage on");
      if (!cfg.contains("objective") || cfg.at("objective").value("function", "") != "gait")
        throw gaitswarm::ConfigError(where + ": \"base\": \"previous\" needs a gait objective");
      cfg["objective"]["base"] = fs::absolute(result_of(plan.back())).string();
    }
    const auto parsed = problem::parse_train_config(cfg, where);  // validate every stage before training any
    std::optional<ValidateOptions> validate;
    if (st.contains("validate")) {
      if (!cfg.contains("objective") || cfg.at("objective").value("function", "") != "gait")
        throw gaitswarm::ConfigError(where + ": \"validate\" needs a gait objective");
      validate = parse_validate_options(st.at("validate"), where);
      const auto& obj = cfg.at("objective");
      if (obj.value("switch_from_base", false) && obj.contains("base")) {
        validate->straight_params = fs::path(obj.at("base").get<std::string>());
        validate->switch_turn_rate = parsed.run.objective.switch_turn_rate;
        validate->switch_blend_s = parsed.run.objective.switch_blend_s;
      } else if (validate->include_base) {
        throw gaitswarm::ConfigError(where + ": validate.include_base needs \"switch_from_base\" and a \"base\"");
      }
    }
    plan.push_back({name, std::move(cfg), validate});
  }
  fs::create_directories(dir);
  if (!resume) gaitswarm::atomic_write_file(dir / "layered_config.json", j.dump(2) + "\n");
  nlohmann::json summary = {{"stages", nlohmann::json::array()}};
  for (const auto& stage : plan) {
    const std::string& name = stage.name;
    const nlohmann::json& cfg = stage.cfg;
    const fs::path sdir = dir / name;
    nlohmann::json best;
    try {
      best = nlohmann::json::parse(gaitswarm::read_file(sdir / "best.json"));
    } catch (const std::exception&) {
    }
    const bool finished = best.is_object() && best.contains("stop_reason") && !best.at("stop_reason").is_null();
    if (!finished) {
      log->info("layered learning: stage {} ({})", name, sdir.string());
      TrainArgs sa = a;
      sa.resume.clear();
      if (fs::exists(sdir / "master.json")) {
        sa.resume = sdir.string();
      } else {
        fs::create_directories(dir);
        const fs::path cf = dir / (name + ".json");
        gaitswarm::atomic_write_file(cf, cfg.dump(2) + "\n");
        sa.config = cf.string();
        sa.out = sdir.string();
      }
      const int rc = run_train(sa);
      if (g_interrupted) {
        log->info("interrupted in stage {}; `gaitswarm train --resume {}` continues", name, dir.string());
        return 130;
      }
      if (rc != 0) {
        log->error("stage {} did not finish (exit {}); `gaitswarm train --resume {}` continues", name, rc, dir.string());
        return rc;
      }
      best = nlohmann::json::parse(gaitswarm::read_file(sdir / "best.json"));
    } else {
      log->info("layered learning: stage {} finished already (fitness {})", name, best.at("fitness").dump());
    }
    nlohmann::json entry = {{"name", name}, {"best", (sdir / "best.json").string()}, {"fitness", best.at("fitness")},
                            {"evaluations", best.at("evaluations")}};
    if (stage.validate) {
      const fs::path vfile = sdir / "validated.json";
      if (!fs::exists(vfile)) {
        validate_stage(sdir, *stage.validate);
      } else {
        log->info("layered learning: stage {} validated already ({})", name, vfile.string());
      }
      const auto v = nlohmann::json::parse(gaitswarm::read_file(vfile));
      const auto& val = v.at("validation");
      const auto& row = val.at("candidates").at(val.value("chosen_index", val.at("chosen_rank").get<int>()));
      entry["validated"] = vfile.string();
      entry["validation"] = {{"protocol", val.at("protocol")}, {"chosen_rank", val.at("chosen_rank")},
                             {"chosen_base", val.value("chosen_base", false)},
                             {"trials", row.at("trials")}, {"falls", row.at("falls")},
                             {"mean_speed_mps", row.at("mean_speed_mps")}};
    }
    summary["stages"].push_back(entry);
  }
  gaitswarm::atomic_write_file(dir / "layered.json", summary.dump(2) + "\n");
  log->info("layered learning finished: {}", (dir / "layered.json").string());
  return 0;
}

}  // namespace

void add_train(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<TrainArgs>();
  auto* sub = app.add_subcommand("train", "run the whole training topology on this host (master, swaps, agents)");
  sub->add_option("config", a->config, "run config (configs/bench/*.json schema), or a layered config (configs/layered.json)");
  sub->add_option("--out", a->out, "run directory (default runs/<date>-<config name>)");
  sub->add_option("--resume", a->resume, "continue the run in this directory after a crash or Ctrl-C");
  sub->add_option("--token-file", a->token_file, "shared secret (default: $GAITSWARM_TOKEN, else a new RUN/token)");
  sub->add_option("--max-restarts", a->max_restarts, "restarts allowed per process")->capture_default_str();
  sub->add_option("--status", a->status,
                  "master serves a status page on IP:PORT (HTML at /, JSON at /status.json); e.g. 127.0.0.1:8080, "
                  "0.0.0.0:8080 for other machines");
  sub->callback([a, &exit_code] {
    if (!a->status.empty()) listen_endpoint(a->status, "--status");  // a config error before anything starts
    const bool layered = a->resume.empty() ? is_layered(a->config) : fs::exists(fs::path(a->resume) / "layered_config.json");
    exit_code = layered ? run_layered(*a) : run_train(*a);
  });
}

}  // namespace gaitswarm::cli
