#pragma once
/// Reconnecting to an upstream daemon: attempts spaced by an exponential backoff (50 ms,
/// doubling up to a cap) inside a retry window; the window restarts when an established
/// connection is lost. The agent (towards its swap) and the swap (towards the master) share it.
///
///   net::Reconnect retry(io, std::chrono::milliseconds(500));
///   retry.open_window(30.0);
///   if (!retry.schedule([this, alive] { if (*alive) connect(); })) give_up();
///   ...  // on a session that came up: retry.connected();

#include <algorithm>
#include <chrono>
#include <functional>

#include "gaitswarm/net/asio.hpp"

namespace gaitswarm::net {

namespace asio = boost::asio;

class Reconnect {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kFirstBackoff{50};

  /// `cap`: the longest wait between two attempts (> 0).
  Reconnect(asio::io_context& io, std::chrono::milliseconds cap) : timer_(io), cap_(cap) {}

  /// A fresh retry window of `window_s` seconds from now.
  void open_window(double window_s) {
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(window_s));
  }
  /// A connection came up: the next backoff starts from kFirstBackoff again.
  void connected() { backoff_ = kFirstBackoff; }
  /// Runs `attempt` after the current backoff (which then doubles, up to the cap). Returns false,
  /// scheduling nothing, once the window has passed: the caller gives up. `attempt` is not run
  /// when the wait is cancelled; it must itself check that its owner still lives.
  bool schedule(std::function<void()> attempt) {
    if (Clock::now() > deadline_) return false;
    timer_.expires_after(backoff_);
    backoff_ = std::min(backoff_ * 2, cap_);
    timer_.async_wait([attempt = std::move(attempt)](boost::system::error_code ec) {
      if (!ec) attempt();
    });
    return true;
  }
  /// Cancels a scheduled attempt.
  void cancel() { timer_.cancel(); }
  std::chrono::milliseconds next_backoff() const { return backoff_; }

 private:
  asio::steady_timer timer_;
  std::chrono::milliseconds cap_;
  std::chrono::milliseconds backoff_ = kFirstBackoff;
  Clock::time_point deadline_ = Clock::now();
};

}  // namespace gaitswarm::net
