#include "gaitswarm/walk_engine/swing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gaitswarm::walk_engine {

namespace {
constexpr double kPi = std::numbers::pi;
}

double swing_height(double t, double duration, double height) {
  t = std::clamp(t, 0.0, duration);
  const double s = std::sin(4 * kPi * t / duration) / (2 * kPi);
  if (t <= duration / 2) return height * (2 * t / duration - s);  // Eq. (16), first half
  return height * (-2 * t / duration + s + 2);                      // Eq. (16), second half
}

double swing_height_rate(double t, double duration, double height) {
  if (t <= 0 || t >= duration) return 0;
  const double c = (2 * height / duration) * (1 - std::cos(4 * kPi * t / duration));
  return t <= duration / 2 ? c : -c;
}

double swing_progress(double t, double duration, double linear_share) {
  t = std::clamp(t, 0.0, duration);
  const double harmonic = std::sin(2 * kPi * t / duration) / (2 * kPi);  // Eq. (17), D_sw = 1
  return t / duration - (1 - linear_share) * harmonic;
}

double swing_progress_rate(double t, double duration, double linear_share) {
  if (t <= 0 || t >= duration) return 0;
  return (1 - (1 - linear_share) * std::cos(2 * kPi * t / duration)) / duration;
}

}  // namespace gaitswarm::walk_engine
