#include "gaitswarm/experiment/own_simulator.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace gaitswarm::experiment {

OwnSimulator::OwnSimulator(const std::string& physics, const std::filesystem::path& executable,
                           std::chrono::seconds timeout) {
  // One directory per simulator of this process: a counter, not the object's address (two workers'
  // simulators, allocated in their threads' malloc arenas, had the same low address bits and so
  // shared a port file and log, and one's exit removed the other's files).
  static std::atomic<unsigned> next{0};
  dir_ = std::filesystem::temp_directory_path() /
         ("gaitswarm-sim-" + std::to_string(::getpid()) + "-" + std::to_string(next.fetch_add(1)));
  std::filesystem::remove_all(dir_);  // a stale one of an earlier process with this pid
  std::filesystem::create_directories(dir_);
  const auto port_file = dir_ / "ports.json";
  const std::string self =
      executable.empty() ? std::filesystem::read_symlink("/proc/self/exe").string() : executable.string();
  std::vector<std::string> args{self, "sim", "--agent-port", "0", "--server-port", "0", "--port-file",
                                port_file.string(), "--training", "--physics", physics};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = (dir_ / "sim.log").string();
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  const int rc = posix_spawn(&pid_, self.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start gaitswarm sim");
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw std::runtime_error("gaitswarm sim exited at start (its log: " + log + ")");
    }
    std::ifstream in(port_file);
    if (in) {
      try {
        const auto j = nlohmann::json::parse(in);
        agent_port_ = j.at("agent_port").get<int>();
        monitor_port_ = j.at("monitor_port").get<int>();
        return;
      } catch (const std::exception&) {
        // partially written: read again
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling a file another process writes
  }
  stop();
  throw std::runtime_error("gaitswarm sim did not write its port file within " + std::to_string(timeout.count()) + " s");
}

OwnSimulator::~OwnSimulator() { stop(); }

void OwnSimulator::stop() {
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // polling a child's exit
    }
    pid_ = -1;
  }
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

}  // namespace gaitswarm::experiment
