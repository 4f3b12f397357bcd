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

}  // namespace gaitswarm::walk_engine
