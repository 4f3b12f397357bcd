#pragma once
// Test helpers for bad-input tests of the daemons: a hostile client on a plain blocking POSIX
// socket (so it can send anything: garbage, a 2 GB header, half a frame, a hand-sealed frame
// whose JSON no encoder would write) and a log sink that records what a component said.
//
// HostilePeer runs on the test thread; the daemon under test runs on its own io thread. Every
// read has a deadline (poll), nothing sleeps as synchronisation.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <spdlog/sinks/base_sink.h>
#include <string>
#include <thread>
#include <vector>

#include "gaitswarm/common/log.hpp"
#include "gaitswarm/net/auth.hpp"
#include "gaitswarm/net/frame.hpp"
#include "gaitswarm/net/message.hpp"
#include "support/wait.hpp"

namespace gaitswarm::test {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/// Polls `pred` every 10 ms until it holds or `timeout` passes (support/wait.hpp).
inline bool wait_until(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
  return wait_for(pred, timeout, 10ms);
}

/// A client that speaks as much or as little of the protocol as a test wants.
class HostilePeer {
 public:
  explicit HostilePeer(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  ~HostilePeer() { close(); }
  HostilePeer(const HostilePeer&) = delete;
  HostilePeer& operator=(const HostilePeer&) = delete;

  bool connected() const { return connected_; }

  /// Sends raw bytes; false if the peer already closed.
  bool send(std::string_view bytes) {
    while (!bytes.empty()) {
      const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
      if (n <= 0) return false;
      bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
  }
  bool send_frame(std::string_view payload) { return send(net::encode_frame(payload)); }
  bool send_envelope(const net::Envelope& e) { return send_frame(net::encode_envelope(e)); }

  /// After handshake(): seals `json_text` (any text, valid JSON or not) with the session key.
  bool send_sealed(std::string json_text) {
    tx_->seal(json_text);
    return send_frame(json_text);
  }
  bool send_sealed(const net::Envelope& e) { return send_sealed(net::encode_envelope(e)); }

  /// Next frame's payload (opened if the session is sealed), or nullopt on close/timeout.
  std::optional<std::string> read_frame(std::chrono::milliseconds timeout = 3000ms) {
    const auto deadline = Clock::now() + timeout;
    std::string payload;
    for (;;) {
      if (dec_.next(payload) == net::FrameDecoder::Status::frame) {
        if (rx_ && !rx_->open(payload)) return std::nullopt;
        return payload;
      }
      if (!read_some(deadline)) return std::nullopt;
    }
  }

  /// Next message that is not a heartbeat, decoded.
  std::optional<net::Envelope> read_message(std::chrono::milliseconds timeout = 3000ms) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      auto p = read_frame(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()));
      if (!p) return std::nullopt;
      net::Envelope e;
      if (net::decode_envelope(*p, "", e)) return std::nullopt;
      if (e.type != net::Heartbeat::kType) return e;
    }
    return std::nullopt;
  }

  /// True once the peer closed the connection (EOF or reset) within `timeout`; whatever it
  /// sends meanwhile is discarded.
  bool closed_by_peer(std::chrono::milliseconds timeout = 3000ms) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      if (!read_some(deadline)) return peer_closed_;
    }
    return peer_closed_;
  }

  /// Client side of the handshake. `hello_run` goes into the hello envelope ("" = any run).
  /// Returns true once the welcome frame verified; `run_id()` is then the server's run.
  bool handshake(const net::Token& token, const std::string& role, int group, const std::string& hello_run = "") {
    nonce_ = net::random_bytes(net::kNonceSize);
    if (!send_envelope(net::make_envelope(hello_run, net::Hello{role, group, net::to_hex(nonce_)}))) return false;
    auto c = read_frame();
    if (!c) return false;
    net::Envelope e;
    net::Challenge ch;
    if (net::decode_envelope(*c, "", e) || net::decode(e, ch)) return false;
    run_ = e.run;
    const std::string ns = *net::from_hex(ch.nonce);
    const auto proof = net::handshake::client_proof(token, run_, role, group, nonce_, ns);
    if (!send_envelope(net::make_envelope(run_, net::AuthProof{net::to_hex(net::as_view(proof))}))) return false;
    auto keys = net::handshake::derive_keys(token, nonce_, ns);
    tx_.emplace(keys.client_to_server);
    rx_.emplace(keys.server_to_client);
    dec_.set_max_payload(net::kDefaultMaxFrame + net::kMacSize);
    auto w = read_message();
    return w && w->type == net::Welcome::kType;
  }

  const std::string& run_id() const { return run_; }

  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  bool read_some(Clock::time_point deadline) {
    if (fd_ < 0 || peer_closed_) return false;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) return false;
    char buf[16384];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) {
      peer_closed_ = true;
      return false;
    }
    dec_.feed(std::string_view(buf, static_cast<std::size_t>(n)));
    return true;
  }

  int fd_ = -1;
  bool connected_ = false;
  bool peer_closed_ = false;
  net::FrameDecoder dec_{1 << 16};
  std::optional<net::FrameSealer> tx_, rx_;
  std::string nonce_, run_;
};

/// Records every line the given components log (in addition to stderr). Install before the io
/// thread starts; lines are matched by substring.
class LogCapture {
 public:
  explicit LogCapture(const std::vector<std::string>& components) : sink_(std::make_shared<Sink>()) {
    for (const auto& c : components) {
      auto l = logger(c);
      l->sinks().push_back(sink_);
      loggers_.push_back(l);
    }
  }
  ~LogCapture() {
    for (auto& l : loggers_) std::erase(l->sinks(), sink_);
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  bool contains(const std::string& phrase) const {
    std::lock_guard lock(sink_->m);
    for (const auto& l : sink_->lines)
      if (l.find(phrase) != std::string::npos) return true;
    return false;
  }
  /// Waits (deadline) until a line containing `phrase` was logged.
  bool wait_for(const std::string& phrase, std::chrono::milliseconds timeout = 3000ms) const {
    return wait_until([&] { return contains(phrase); }, timeout);
  }
  std::string all() const {
    std::lock_guard lock(sink_->m);
    std::string s;
    for (const auto& l : sink_->lines) s += l + "\n";
    return s;
  }

 private:
  struct Sink : spdlog::sinks::base_sink<std::mutex> {
    mutable std::mutex m;
    std::vector<std::string> lines;
    void sink_it_(const spdlog::details::log_msg& msg) override {
      std::lock_guard lock(m);
      lines.emplace_back(msg.payload.data(), msg.payload.size());
    }
    void flush_() override {}
  };
  std::shared_ptr<Sink> sink_;
  std::vector<std::shared_ptr<spdlog::logger>> loggers_;
};

}  // namespace gaitswarm::test
