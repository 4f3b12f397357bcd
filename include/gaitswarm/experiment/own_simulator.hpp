#pragma once
// A `gaitswarm sim --training` child process on free ports, for the client commands (walk, eval)
// run without --host, compare's workers and the test protocols. Stopped (SIGTERM, then SIGKILL)
// on destruction; its log goes to a file in a private temporary directory, removed with it.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>

namespace gaitswarm::experiment {

class OwnSimulator {
 public:
  /// Starts `<executable> sim --agent-port 0 --server-port 0 --training --physics <physics>` and
  /// waits until it has written its port file; an empty `executable` is this one
  /// (/proc/self/exe: the gaitswarm commands), a test names the gaitswarm it was built with.
  /// Throws std::runtime_error if it exits or does not bind within `timeout`.
  explicit OwnSimulator(const std::string& physics = "exact", const std::filesystem::path& executable = {},
                        std::chrono::seconds timeout = std::chrono::seconds(20));
  ~OwnSimulator();
  OwnSimulator(const OwnSimulator&) = delete;
  OwnSimulator& operator=(const OwnSimulator&) = delete;

  int agent_port() const { return agent_port_; }
  int monitor_port() const { return monitor_port_; }

 private:
  void stop();
  pid_t pid_ = -1;
  std::filesystem::path dir_;
  int agent_port_ = 0, monitor_port_ = 0;
};

}  // namespace gaitswarm::experiment
