#pragma once
/// Elapsed time on the perceptor clock.

#include <cmath>

namespace gaitswarm::walk_engine {

/// Seconds from `t0` to `t` of the perceptor clock, rounded to the microsecond. The server's
/// clock ticks in 0.02 s printed with two decimals, and the same elapsed time read from two
/// different absolute starts can differ in the last bit (0.62 - 0.12 == 0.5, but 0.70 - 0.20 ==
/// 0.49999999999999994). When a robot joins a sync-mode server depends on wall-clock timing (the
/// server runs cycles until the agent's scene arrives), so every decision taken on elapsed time
/// goes through this to be independent of it.
inline double elapsed_time(double t0, double t) { return std::round((t - t0) * 1e6) / 1e6; }

/// The clock of a sync-mode client: the n-th frame it reads is n server cycles (0.02 s) after the
/// first, whatever the frame's `(time (now T))` says. In sync mode no cycle runs without the
/// client's reply, so counting frames is exact, while rcssserver3d's own clock is a float printed
/// with two decimals: an idle server in the training profile runs ahead to hundreds of seconds
/// before an agent connects, and at 261 s its printed steps were 0.01, 0.02 or 0.03 s. A walk
/// engine timed by those steps walked 14 % slower on the real server than in `gaitswarm sim`
/// (whose clock starts at 0 and prints exact multiples, so there both clocks agree).
class SyncClock {
 public:
  /// Seconds of the frame just read since the first one: 0, 0.02, 0.04, ...
  double tick() noexcept { return static_cast<double>(frames_++) * kCycleSeconds; }
  static constexpr double kCycleSeconds = 0.02;

 private:
  long frames_ = 0;
};

}  // namespace gaitswarm::walk_engine
