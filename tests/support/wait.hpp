#pragma once
// Waiting on a condition with a deadline (conventions: no sleeps as synchronisation).
#include <chrono>
#include <functional>
#include <thread>

namespace gaitswarm::test {

/// Polls `pred` every `period` (for file-system, process or port conditions, where there is no
/// event to wait on) until it holds or `timeout` passes; returns its last value.
inline bool wait_for(const std::function<bool()>& pred, std::chrono::milliseconds timeout,
                     std::chrono::milliseconds period = std::chrono::milliseconds(20)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(period);
  }
  return pred();
}

}  // namespace gaitswarm::test
