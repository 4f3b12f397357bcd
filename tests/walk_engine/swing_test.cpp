#include "gaitswarm/walk_engine/swing.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace we = gaitswarm::walk_engine;

namespace {

TEST(Swing, HeightAndProgressHaveZeroVelocityAndAccelerationAtBothEnds) {
  const double T = 0.16, H = 0.03;
  for (double t0 : {0.0, T}) {
    EXPECT_NEAR(we::swing_height(t0, T, H), 0.0, 1e-12);
    EXPECT_NEAR(we::swing_height_rate(t0, T, H), 0.0, 1e-12);
    EXPECT_NEAR(we::swing_progress(t0, T), t0 / T, 1e-12);
    EXPECT_NEAR(we::swing_progress_rate(t0, T), 0.0, 1e-12);
  }
  // One-sided finite differences just inside the ends: velocity ~ O(h^2), acceleration ~ O(h).
  for (double t0 : {1e-6, T - 1e-6}) {
    const double dz = (we::swing_height_rate(t0 + 1e-7, T, H) - we::swing_height_rate(t0 - 1e-7, T, H)) / 2e-7;
    EXPECT_NEAR(dz, 0.0, 5e-3);
    EXPECT_NEAR(we::swing_height_rate(t0, T, H), 0.0, 1e-6);
    EXPECT_NEAR(we::swing_progress_rate(t0, T), 0.0, 1e-6);
  }
}

TEST(Swing, PeaksAtMidStepAndIsContinuous) {
  const double T = 0.2, H = 0.025;
  EXPECT_NEAR(we::swing_height(T / 2, T, H), H, 1e-12);
  EXPECT_NEAR(we::swing_progress(T / 2, T), 0.5, 1e-12);
  double prev = 0;
  for (double t = 0.001; t <= T; t += 0.001) {
    const double z = we::swing_height(t, T, H);
    EXPECT_LE(std::abs(z - prev), 0.001 * 4 * H / T + 1e-9);  // |dz/dt| <= 4H/T
    EXPECT_GE(z, 0.0);
    EXPECT_LE(z, H + 1e-12);
    prev = z;
  }
  // Rate matches the numerical derivative.
  const double h = 1e-6;
  for (double t = 0.01; t < T; t += 0.017) {
    EXPECT_NEAR((we::swing_height(t + h, T, H) - we::swing_height(t - h, T, H)) / (2 * h),
                we::swing_height_rate(t, T, H), 1e-5);
    EXPECT_NEAR((we::swing_progress(t + h, T) - we::swing_progress(t - h, T)) / (2 * h), we::swing_progress_rate(t, T),
                1e-5);
  }
}

// The time-scaled Eq. (17): same ends and midpoint, peak rate (2 - b) / T_s at mid-swing, b = 1 a
// straight line, rate equal to the numerical derivative.
TEST(Swing, LinearShareScalesThePeakRate) {
  const double T = 0.12;
  for (double b : {0.0, 0.3, 0.7, 1.0}) {
    EXPECT_NEAR(we::swing_progress(0, T, b), 0.0, 1e-12);
    EXPECT_NEAR(we::swing_progress(T, T, b), 1.0, 1e-12);
    EXPECT_NEAR(we::swing_progress(T / 2, T, b), 0.5, 1e-12);
    EXPECT_NEAR(we::swing_progress_rate(T / 2, T, b), (2 - b) / T, 1e-9);
    double peak = 0;
    for (double t = 0.0005; t < T; t += 0.0005) {
      peak = std::max(peak, we::swing_progress_rate(t, T, b));
      const double h = 1e-7;
      EXPECT_NEAR((we::swing_progress(t + h, T, b) - we::swing_progress(t - h, T, b)) / (2 * h),
                  we::swing_progress_rate(t, T, b), 1e-5);
    }
    EXPECT_NEAR(peak, (2 - b) / T, 1e-6);
  }
  EXPECT_NEAR(we::swing_progress(0.03, T, 1.0), 0.25, 1e-12);             // b = 1: linear
  EXPECT_NEAR(we::swing_progress(0.03, T, 0.0), we::swing_progress(0.03, T), 0.0);  // b = 0: Eq. (17)
}

}  // namespace
