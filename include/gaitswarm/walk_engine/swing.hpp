#pragma once
/// Swing-leg trajectory by simple harmonic motion synthesis, Tao et al. 2021 Eqs. (16)-(17).
/// Both have zero velocity and zero acceleration at lift-off (t = 0) and touch-down (t = T_s).

namespace gaitswarm::walk_engine {

/// Eq. (16): swing foot height, m, for t in [0, T_s] (clamped outside). `height` = H_sw (m),
/// `duration` = T_s > 0 (s). Peak H_sw at T_s / 2.
double swing_height(double t, double duration, double height);
/// Time derivative of Eq. (16), m/s.
double swing_height_rate(double t, double duration, double height);
/// Eq. (17) with D_sw = 1: progress of the swing from 0 (lift-off) to 1 (touch-down). Used for the
/// foot's x, y and yaw (start + progress * (end - start)).
///
/// `linear_share` b in [0, 1] time-scales Eq. (17) toward a constant rate (gaitswarm's extension,
/// docs/walk_engine.md "Swing time scaling"): s = b u + (1 - b)(u - sin(2 pi u) / (2 pi)), u = t / T_s.
/// Its peak rate is (2 - b) / T_s against the mean 1 / T_s: Eq. (17) alone (b = 0) needs twice
/// the mean joint speed mid-swing, b = 1 none above the mean but starts and stops at the mean rate.
double swing_progress(double t, double duration, double linear_share = 0.0);
/// Time derivative of swing_progress, 1/s.
double swing_progress_rate(double t, double duration, double linear_share = 0.0);

}  // namespace gaitswarm::walk_engine
