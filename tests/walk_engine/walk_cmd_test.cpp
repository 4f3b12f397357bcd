// Integration: `gaitswarm walk` against a `gaitswarm sim --training` process over TCP.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

pid_t spawn(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

/// Waits for `pid` to exit within `timeout`; returns its exit status or -1 (then kills it).
int wait_exit(pid_t pid, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling a child, deadline above
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

struct Sim {
  pid_t pid = -1;
  nlohmann::json ports;  ///< {agent_port, monitor_port} once started
  ~Sim() {
    if (pid > 0) {
      ::kill(pid, SIGTERM);
      (void)wait_exit(pid, std::chrono::seconds(5));  // kills it if SIGTERM is not enough
    }
  }
  /// Starts `gaitswarm sim --training` on free ports; false if it wrote no port file in 20 s.
  bool start(const fs::path& port_file) {
    pid = spawn({GAITSWARM_BINARY, "sim", "--agent-port", "0", "--server-port", "0", "--port-file",
                 port_file.string(), "--training"});
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (pid > 0 && !fs::exists(port_file) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!fs::exists(port_file)) return false;
    ports = nlohmann::json::parse(std::ifstream(port_file));
    return true;
  }
  std::string agent_port() const { return std::to_string(ports.at("agent_port").get<int>()); }
  std::string monitor_port() const { return std::to_string(ports.at("monitor_port").get<int>()); }
};

}  // namespace

TEST(WalkCommand, WalksForwardAgainstGaitswarmSimWithoutFalling) {
  const fs::path dir = fs::temp_directory_path() / ("walk_cmd_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path ports = dir / "ports.json", out = dir / "walk.json";
  Sim sim;
  ASSERT_TRUE(sim.start(ports)) << "sim did not write its ports";
  const pid_t walk = spawn({GAITSWARM_BINARY, "walk", "--host", "127.0.0.1", "--port", sim.agent_port(),
                            "--monitor-port", sim.monitor_port(), "--distance", "1.0", "--time", "8", "--json",
                            out.string()});
  ASSERT_GT(walk, 0);
  EXPECT_EQ(wait_exit(walk, std::chrono::seconds(90)), 0);
  ASSERT_TRUE(fs::exists(out));
  const auto r = nlohmann::json::parse(std::ifstream(out));
  EXPECT_FALSE(r.at("fell").get<bool>());
  EXPECT_GE(r.at("distance_m").get<double>(), 1.0);
  EXPECT_GT(r.at("speed_mps").get<double>(), 0.25);
  EXPECT_LE(r.at("time_s").get<double>(), 8.0);
  fs::remove_all(dir);
}

// When the robot joins a sync-mode server depends on wall-clock timing (how many cycles the server
// has run before, how fast the client answers during the connect). The walk must not: a probe
// that runs a few cycles first shifts the start, and the telemetry stays the same to the byte.
TEST(WalkCommand, SameWalkWhateverCycleTheRobotJoinsAt) {
  const fs::path dir = fs::temp_directory_path() / ("walk_cmd_shift_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<std::string> telemetry;
  for (const int shift : {0, 2, 7}) {
    const fs::path ports = dir / ("ports_" + std::to_string(shift) + ".json");
    const fs::path tel = dir / ("tel_" + std::to_string(shift) + ".csv");
    Sim sim;
    ASSERT_TRUE(sim.start(ports)) << "sim did not write its ports";
    if (shift > 0) {
      const pid_t probe = spawn({GAITSWARM_BINARY, "--log-level", "warn", "probe", "--port", sim.agent_port(),
                                 "--cycles", std::to_string(shift)});
      ASSERT_GT(probe, 0);
      ASSERT_EQ(wait_exit(probe, std::chrono::seconds(30)), 0);
    }
    const pid_t walk = spawn({GAITSWARM_BINARY, "walk", "--host", "127.0.0.1", "--port", sim.agent_port(),
                              "--monitor-port", sim.monitor_port(), "--distance", "2.0", "--time", "8",
                              "--telemetry", tel.string()});
    ASSERT_GT(walk, 0);
    EXPECT_EQ(wait_exit(walk, std::chrono::seconds(90)), 0) << "shift " << shift;
    std::ifstream in(tel);
    telemetry.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    EXPECT_GT(telemetry.back().size(), 10000u) << "shift " << shift;
  }
  EXPECT_EQ(telemetry[1], telemetry[0]) << "a start 2 cycles later changed the walk";
  EXPECT_EQ(telemetry[2], telemetry[0]) << "a start 7 cycles later changed the walk";
  fs::remove_all(dir);
}
