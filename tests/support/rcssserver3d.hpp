#pragma once
// The opt-in stage against a real rcssserver3d (tests/rcssserver3d, label rcssserver3d): the
// launcher named by GAITSWARM_RCSSSERVER3D (normally scripts/rcssserver3d/launch, which starts
// the server in the training profile), one server per use on free ports of 127.0.0.1. Without
// the variable the tests skip and say how to run them (CI has no server).
//
//   class MyTest : public gaitswarm::test::RealServerTest {};
//   TEST_F(MyTest, X) {
//     auto server = start_server();   // a fresh server; stopped when `server` goes
//     ASSERT_TRUE(server->ok()) << server->log();
//     ... server->agent_port(), server->monitor_port() ...
//   }
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::test {

inline constexpr const char* kNoRcssserver3d =
    "set GAITSWARM_RCSSSERVER3D=scripts/rcssserver3d/launch to run against a real rcssserver3d";

/// GAITSWARM_RCSSSERVER3D as an absolute path, empty when unset. A relative path is taken from
/// the working directory if it exists there, else from the source tree (ctest runs tests in the
/// build tree, so `scripts/rcssserver3d/launch` names the project's launcher).
inline std::filesystem::path rcssserver3d_launcher() {
  const char* env = std::getenv("GAITSWARM_RCSSSERVER3D");
  if (env == nullptr || *env == '\0') return {};
  const std::filesystem::path p(env);
  if (p.is_absolute() || std::filesystem::exists(p)) return std::filesystem::absolute(p);
  return std::filesystem::path(GAITSWARM_SOURCE_DIR) / p;
}

/// One launcher process (`LAUNCHER --agent-port P --server-port Q`, output to `log_file`) in its
/// own process group; it gets SIGINT if the test process dies. Ready once both ports accept.
/// Stopped by stop() or the destructor: SIGINT (the launcher stops the server and removes its
/// private directory), then SIGKILL to the group after `grace`.
class RealServer {
 public:
  RealServer(const std::filesystem::path& launcher, std::filesystem::path log_file,
             std::chrono::seconds ready_timeout = std::chrono::seconds(60))
      : log_file_(std::move(log_file)) {
    const auto ports = free_tcp_ports(2);
    if (ports.size() != 2) return;
    agent_port_ = ports[0];
    monitor_port_ = ports[1];
    std::ofstream(log_file_, std::ios::trunc).flush();
    ChildOptions o;
    o.log = log_file_;
    o.keep_token = true;
    o.die_with_parent = true;
    child_.emplace(std::vector<std::string>{launcher.string(), "--agent-port", std::to_string(agent_port_), "--server-port",
                                            std::to_string(monitor_port_)},
                   o);
    if (child_->pid() < 0) return;
    const auto alive = [this] { return !exited(); };
    const auto t0 = std::chrono::steady_clock::now();
    ready_ = wait_accepting(agent_port_, ready_timeout, alive) &&
             wait_accepting(monitor_port_, ready_timeout, alive);
    startup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  RealServer(const RealServer&) = delete;
  RealServer& operator=(const RealServer&) = delete;
  ~RealServer() { stop(); }

  bool ok() const { return ready_; }
  int agent_port() const { return agent_port_; }
  int monitor_port() const { return monitor_port_; }
  double startup_s() const { return startup_s_; }  ///< launch until both ports accepted
  /// The launcher's output (its start line, the server's own output, how it stopped).
  std::string log() const { return "launcher log " + log_file_.string() + ":\n" + slurp(log_file_); }

  /// True once the launcher has exited (its status is then in status()).
  bool exited() { return !child_ || child_->exited(); }
  std::optional<int> status() { return child_ && child_->exited() ? std::optional<int>(child_->status()) : std::nullopt; }

  void stop(std::chrono::seconds grace = std::chrono::seconds(10)) {
    if (!exited()) child_->stop(SIGINT, grace);
  }

 private:
  std::filesystem::path log_file_;
  std::optional<Child> child_;
  int agent_port_ = 0, monitor_port_ = 0;
  bool ready_ = false;
  double startup_s_ = 0;
};

/// Base fixture of the stage: skips without GAITSWARM_RCSSSERVER3D, fails if it names no
/// executable; a scratch directory per test (a TempDir, removed after it).
class RealServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    launcher_ = rcssserver3d_launcher();
    if (launcher_.empty()) GTEST_SKIP() << kNoRcssserver3d;
    ASSERT_EQ(::access(launcher_.c_str(), X_OK), 0)
        << "GAITSWARM_RCSSSERVER3D names " << launcher_ << ", which is not an executable";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    temp_.emplace("rcss-" + name);
    dir_ = temp_->path();
  }
  /// A fresh server; `tag` names its log in the scratch directory.
  std::unique_ptr<RealServer> start_server(const std::string& tag = "server") {
    return std::make_unique<RealServer>(launcher_, dir_ / (tag + ".log"));
  }
  /// `gaitswarm ARGS...` (GAITSWARM_BINARY) with its output in the scratch directory as
  /// TAG.out / TAG.err; the exit status, or -1 after `timeout`.
  int run_gaitswarm(const std::string& tag, std::vector<std::string> args,
                    std::chrono::seconds timeout = std::chrono::seconds(180)) {
    args.insert(args.begin(), GAITSWARM_BINARY);
    return run(args, dir_ / (tag + ".out"), dir_ / (tag + ".err"), timeout);
  }
  std::string out(const std::string& tag) const { return slurp(dir_ / (tag + ".out")); }
  std::string err(const std::string& tag) const { return slurp(dir_ / (tag + ".err")); }

  std::filesystem::path launcher_;
  std::optional<TempDir> temp_;  ///< the scratch directory, removed with the fixture
  std::filesystem::path dir_;
};

}  // namespace gaitswarm::test
