#pragma once
/// The child processes of `gaitswarm train` on this host: each started in its own process group
/// with its output in DIR/logs/<name>.log, restarted on the port it had, and listed with its pid
/// and restarts in DIR/processes.json.
///
///   Supervisor sup(dir, {"--token-file", token});
///   Proc master{.name = "master", .args = {"master", "--config", cfg}};
///   sup.all_.push_back(&master);
///   sup.spawn(master, /*resume=*/false);
///   master.listen = sup.wait_port(dir / "master.port", master, 30);

#include <sys/types.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gaitswarm::experiment {

struct Proc {
  std::string name;               ///< "master", "swap0", "agent0.3", "sim0.1"
  std::vector<std::string> args;  ///< without --resume / --listen
  std::string listen;             ///< "127.0.0.1:PORT" once known (restarts keep the port)
  bool daemon = true;             ///< a gaitswarm daemon (gets --listen/--resume/--token-file); false: a simulator
  std::string exe;                ///< program to run; empty = this executable
  pid_t pid = -1;
  int restarts = 0;
  bool done = false;
  int exit_status = 0;
};

class Supervisor {
 public:
  /// `interrupted` ends the start-up waits (Ctrl-C). Creates dir/logs. `executable` runs the
  /// processes whose Proc::exe is empty; empty: this executable (/proc/self/exe).
  Supervisor(std::filesystem::path dir, std::vector<std::string> token_args, const std::atomic<int>& interrupted,
             const std::filesystem::path& executable = {});

  /// Starts `p` (again): daemons get --listen, --resume (if `resume`) and the token arguments.
  /// Throws std::runtime_error when fork fails.
  void spawn(Proc& p, bool resume);
  /// Waits for `file` to hold a port while `p` lives; returns "127.0.0.1:PORT". Throws
  /// std::runtime_error on timeout, if `p` died or on an interruption.
  std::string wait_port(const std::filesystem::path& file, Proc& p, double timeout_s);
  /// Waits for a `gaitswarm sim --port-file` JSON while `p` lives; returns {agent, monitor}.
  std::pair<int, int> wait_sim_ports(const std::filesystem::path& file, Proc& p, double timeout_s);
  /// Rewrites dir/processes.json from all_.
  void write_pids();
  /// The log file of `p`.
  std::filesystem::path log_of(const Proc& p) const { return dir_ / "logs" / (p.name + ".log"); }

  std::vector<Proc*> all_;  ///< every supervised process, in start order

 private:
  /// Throws if `p` exited or an interruption came while waiting for it.
  void check_alive(Proc& p);

  std::filesystem::path dir_;
  std::vector<std::string> token_args_;
  std::filesystem::path exe_;
  const std::atomic<int>& interrupted_;
};

/// A TCP port on 127.0.0.1 that was free a moment ago (for programs that cannot bind port 0 and
/// report it, such as rcssserver3d).
int free_tcp_port();

}  // namespace gaitswarm::experiment
