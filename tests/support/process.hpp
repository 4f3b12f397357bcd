#pragma once
// Test support for tests that start child processes and talk to them over 127.0.0.1: a child
// process (Child) and running a command to its end with its output in files, free ports,
// waiting for a port to accept.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/files.hpp"

namespace gaitswarm::test {

/// How a Child starts.
struct ChildOptions {
  std::filesystem::path log;  ///< stdout (and stderr, unless `err` is given) appended here; empty: inherited
  std::filesystem::path err;  ///< stderr appended here; empty: as stdout
  std::filesystem::path cwd;  ///< working directory; empty: this process's
  bool keep_token = false;    ///< keep $GAITSWARM_TOKEN (by default unset: the child finds its own)
  bool die_with_parent = false;  ///< the child gets SIGINT when this process dies (PR_SET_PDEATHSIG)
};

/// A child process from `argv` (argv[0] looked up in PATH unless it is a path), in its own process
/// group; the whole group is killed (SIGKILL) if it still runs when the Child goes.
///
///   test::Child c({GAITSWARM_BINARY, "sim", "--training"}, dir / "sim.log");
///   ASSERT_TRUE(c.wait_exit(10s));
///   EXPECT_EQ(c.exit_code(), 0);
class Child {
 public:
  /// stdout and stderr appended to `log` (empty: inherited), in `cwd` (empty: this directory).
  Child(const std::vector<std::string>& argv, const std::filesystem::path& log, const std::filesystem::path& cwd = {})
      : Child(argv, options(log, cwd)) {}
  explicit Child(const std::vector<std::string>& argv, const ChildOptions& o = {}) {
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      if (o.die_with_parent && (::prctl(PR_SET_PDEATHSIG, SIGINT) != 0 || ::getppid() != parent)) ::_exit(125);
      if (!o.keep_token) ::unsetenv("GAITSWARM_TOKEN");
      if (!o.cwd.empty() && ::chdir(o.cwd.c_str()) != 0) ::_exit(126);
      if (!o.log.empty() && !redirect(o.log, 1)) ::_exit(126);
      if (!o.err.empty() ? !redirect(o.err, 2) : !o.log.empty() && ::dup2(1, 2) < 0) ::_exit(126);
      std::vector<char*> a;
      for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
      a.push_back(nullptr);
      ::execvp(a[0], a.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !exited()) {
      ::kill(-pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  /// True once the child has exited (its status is then kept).
  bool exited() {
    if (!exited_ && pid_ > 0 && ::waitpid(pid_, &status_, WNOHANG) == pid_) exited_ = true;
    return exited_ || pid_ <= 0;
  }
  /// Waits up to `timeout` for the child to exit by itself.
  bool wait_exit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!exited() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));  // no event to wait on for a child's exit
    return exited();
  }
  /// Sends `sig` to the child if it still runs.
  void signal(int sig) {
    if (!exited()) ::kill(pid_, sig);
  }
  /// Sends `sig`, waits up to `grace`, then kills the whole group; true if it exited in the grace.
  bool stop(int sig, std::chrono::milliseconds grace) {
    signal(sig);
    if (wait_exit(grace)) return true;
    ::kill(-pid_, SIGKILL);
    ::waitpid(pid_, &status_, 0);
    exited_ = true;
    return false;
  }
  int status() const { return status_; }
  /// The exit code, -1 when it did not exit normally (signal) or has not exited.
  int exit_code() const { return exited_ && WIFEXITED(status_) ? WEXITSTATUS(status_) : -1; }

 private:
  static ChildOptions options(const std::filesystem::path& log, const std::filesystem::path& cwd) {
    ChildOptions o;
    o.log = log;
    o.cwd = cwd;
    return o;
  }
  static bool redirect(const std::filesystem::path& file, int fd) {
    const int f = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    return f >= 0 && ::dup2(f, fd) >= 0 && ::close(f) == 0;
  }

  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

/// Runs argv to its end with stdout/stderr in files (truncated first; `err` may be `out`); returns
/// the exit status, or -1 after stopping it (SIGINT to the group, then SIGKILL) when `timeout`
/// passes first.
inline int run(const std::vector<std::string>& argv, const std::filesystem::path& out,
               const std::filesystem::path& err, std::chrono::milliseconds timeout) {
  std::ofstream(out, std::ios::trunc).flush();
  if (err != out) std::ofstream(err, std::ios::trunc).flush();
  ChildOptions o;
  o.log = out;
  if (err != out) o.err = err;
  Child c(argv, o);
  if (c.wait_exit(timeout)) return c.exit_code();
  ::kill(-c.pid(), SIGINT);
  c.wait_exit(std::chrono::seconds(2));
  ::kill(-c.pid(), SIGKILL);  // what is left of the group
  return -1;
}

/// Runs this build's `gaitswarm ARGS...` (GAITSWARM_BINARY) to its end with stdout and stderr in
/// `log` (truncated first), in `cwd` (empty: this directory); its exit code, or -1 after stopping
/// it when `timeout` passes first.
inline int run_gaitswarm(std::vector<std::string> args, const std::filesystem::path& log,
                         std::chrono::milliseconds timeout = std::chrono::minutes(5), const std::filesystem::path& cwd = {}) {
  args.insert(args.begin(), GAITSWARM_BINARY);
  std::ofstream(log, std::ios::trunc).flush();
  Child c(args, log, cwd);
  if (c.wait_exit(timeout)) return c.exit_code();
  c.stop(SIGINT, std::chrono::seconds(2));
  return -1;
}

/// `n` distinct TCP ports of 127.0.0.1 that were free just now (each bound to port 0, all held
/// until the last is taken, then closed), as `gaitswarm train` picks them for its servers.
inline std::vector<int> free_tcp_ports(int n) {
  std::vector<int> fds, ports;
  for (int i = 0; i < n; ++i) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      if (fd >= 0) ::close(fd);
      break;
    }
    fds.push_back(fd);
    ports.push_back(ntohs(a.sin_port));
  }
  for (const int fd : fds) ::close(fd);
  return ports;
}

/// True once a TCP connection to 127.0.0.1:`port` succeeds (it is closed again at once); false
/// when `timeout` passes first or `alive` (if given) says the server process is gone.
inline bool wait_accepting(int port, std::chrono::milliseconds timeout,
                           const std::function<bool()>& alive = {}) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (alive && !alive()) return false;
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = fd >= 0 && ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    if (fd >= 0) ::close(fd);
    if (ok) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the server is still starting
  }
  return false;
}

}  // namespace gaitswarm::test
