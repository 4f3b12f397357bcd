#pragma once
// Test helpers: start the real `gaitswarm sim` process (GAITSWARM_BINARY) on free ports, and a
// minimal framed TCP client with read deadlines.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gaitswarm/simspark/framing.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::sim::test {

/// The `gaitswarm sim` child process (gaitswarm::test::Child) on free ports; stopped (SIGTERM,
/// then SIGKILL) by the destructor.
class SimProcess {
 public:
  explicit SimProcess(std::vector<std::string> extra) : port_file_(dir_ / "ports.json") {
    std::vector<std::string> args = {binary(), "--log-level", "warn", "sim", "--agent-port", "0",
                                     "--server-port", "0", "--port-file", port_file_.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    gaitswarm::test::ChildOptions o;
    o.keep_token = true;  // as the test's own environment
    child_.emplace(args, o);
    // Wait (with a deadline) until the server has bound its ports and written them.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline && !exited()) {
      std::ifstream f(port_file_);
      if (f) {
        const auto j = nlohmann::json::parse(f, nullptr, false);
        if (!j.is_discarded() && j.contains("monitor_port")) {
          agent_port_ = j["agent_port"].get<int>();
          monitor_port_ = j["monitor_port"].get<int>();
          break;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  /// The executable: GAITSWARM_SIM_BINARY from the environment, else GAITSWARM_BINARY.
  static std::string binary() {
    if (const char* env = std::getenv("GAITSWARM_SIM_BINARY")) return env;
    return GAITSWARM_BINARY;
  }
  ~SimProcess() { stop(); }
  bool ok() const { return agent_port_ > 0; }
  int pid() const { return child_->pid(); }
  int agent_port() const { return agent_port_; }
  int monitor_port() const { return monitor_port_; }
  /// True once the process has exited; its status is then in status().
  bool exited() { return child_->exited(); }
  /// Waits up to `timeout` for the process to exit by itself.
  bool wait_exit(std::chrono::milliseconds timeout) { return child_->wait_exit(timeout); }
  std::optional<int> status() { return exited() ? std::optional<int>(child_->status()) : std::nullopt; }
  void stop() {
    if (!exited()) child_->stop(SIGTERM, std::chrono::seconds(5));
  }

 private:
  gaitswarm::test::TempDir dir_{"sim-process"};
  std::filesystem::path port_file_;
  std::optional<gaitswarm::test::Child> child_;
  int agent_port_ = 0, monitor_port_ = 0;
};

/// Blocking framed client with a receive deadline.
class FramedClient {
 public:
  explicit FramedClient(int port) {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    int one = 1;
    setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    timeval tv{5, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~FramedClient() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool connected() const { return fd_ >= 0; }
  bool send(std::string_view payload) { return send_raw(simspark::encode_frame(payload)); }
  bool send_raw(std::string_view bytes) {
    return fd_ >= 0 && ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) ==
                           static_cast<ssize_t>(bytes.size());
  }
  /// Next frame, or nullopt on timeout / close.
  std::optional<std::string> receive(std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    if (timeout != timeout_) {
      timeout_ = timeout;
      timeval tv{static_cast<time_t>(timeout.count() / 1000),
                 static_cast<suseconds_t>((timeout.count() % 1000) * 1000)};
      setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    }
    while (true) {
      if (auto f = decoder_.next_frame()) return std::string(*f);
      char buf[65536];
      const ssize_t n = fd_ >= 0 ? ::recv(fd_, buf, sizeof buf, 0) : -1;
      if (n <= 0) {
        closed_ = n == 0;
        return std::nullopt;
      }
      decoder_.feed(std::string_view(buf, static_cast<std::size_t>(n)));
    }
  }
  bool closed_by_peer() const { return closed_; }
  /// Reads what has arrived without waiting and drops it; the number of whole frames dropped.
  int drain() {
    int frames = 0;
    char buf[65536];
    while (true) {
      while (decoder_.next_frame()) ++frames;
      const ssize_t n = fd_ >= 0 ? ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT) : -1;
      if (n <= 0) {
        closed_ = closed_ || n == 0;
        return frames;
      }
      decoder_.feed(std::string_view(buf, static_cast<std::size_t>(n)));
    }
  }

 private:
  int fd_ = -1;
  simspark::FrameDecoder decoder_{std::size_t{1} << 24};
  bool closed_ = false;
  std::chrono::milliseconds timeout_{5000};
};

}  // namespace gaitswarm::sim::test
