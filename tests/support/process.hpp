#pragma once
// Test support for tests that start child processes and talk to them over 127.0.0.1: running a
// command with its output in files, free ports, waiting for a port to accept.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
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

/// Runs argv with stdout/stderr to files, in its own process group; returns the exit status,
/// or -1 after killing the group when `timeout` passes first.
inline int run(const std::vector<std::string>& argv, const std::filesystem::path& out,
               const std::filesystem::path& err, std::chrono::seconds timeout) {
  using Clock = std::chrono::steady_clock;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::unsetenv("GAITSWARM_TOKEN");
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) ::_exit(126);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    ::execvp(a[0], a.data());
    ::_exit(127);
  }
  const auto deadline = Clock::now() + timeout;
  int status = 0;
  while (Clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // no event to wait on for a child's exit
  }
  ::kill(-pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, &status, 0);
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
