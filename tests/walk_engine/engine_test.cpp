#include "gaitswarm/walk_engine/walk_engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "gaitswarm/nao/kinematics.hpp"
#include "gaitswarm/walk_engine/clock.hpp"

namespace we = gaitswarm::walk_engine;
namespace nao = gaitswarm::nao;

namespace {

// Ideal joints: the measured angles follow the commands exactly with the server's one-cycle delay.
struct IdealJoints {
  we::JointArray q{};
  std::vector<we::JointArray> pending;
  void apply_and_step() {
    if (pending.size() == 2) {
      for (std::size_t i = 0; i < q.size(); ++i) q[i] += pending.front()[i] * nao::kCycle;
      pending.erase(pending.begin());
    }
  }
};

TEST(JointController, CompensatesTheOneCycleDelay) {
  we::JointController c(0, 1.0);
  IdealJoints j;
  we::JointArray target{};
  target[static_cast<std::size_t>(nao::index(nao::Joint::LKneePitch))] = -0.5;
  for (int k = 0; k < 10; ++k) {
    j.apply_and_step();
    j.pending.push_back(c.command(j.q, target));
  }
  EXPECT_NEAR(j.q[static_cast<std::size_t>(nao::index(nao::Joint::LKneePitch))], -0.5, 1e-9);
  // Max speed is respected and targets outside the limits are clamped inside.
  target[static_cast<std::size_t>(nao::index(nao::Joint::LKneePitch))] = -10;
  const auto v = c.command(j.q, target);
  EXPECT_NEAR(v[static_cast<std::size_t>(nao::index(nao::Joint::LKneePitch))], -nao::kStandardMaxSpeed, 1e-12);
  EXPECT_EQ(v[static_cast<std::size_t>(nao::index(nao::Joint::LToePitch))], 0.0);  // type 0 has no toes
  EXPECT_THROW(we::JointController(0, 0.0), std::invalid_argument);
  EXPECT_THROW(we::JointController(9, 1.0), std::out_of_range);
}

// A target moving at a constant rate w: the proportional law lags by (1 - gain) / gain * w * dt in
// steady state, the feed-forward law (f = 1) not at all, f = 0.5 by half the proportional lag.
TEST(JointController, FeedForwardRemovesTheRampLag) {
  const std::size_t knee = static_cast<std::size_t>(nao::index(nao::Joint::LKneePitch));
  const double w = 1.5, gain = 0.6;  // rad/s, well inside the 6.14 rad/s limit
  auto steady_lag = [&](double ff) {
    we::JointController c(0, gain, ff);
    IdealJoints j;
    we::JointArray target{};
    double lag = 0;
    for (int k = 0; k < 60; ++k) {
      j.apply_and_step();
      target[knee] = -2.0 + w * nao::kCycle * (k + 2);  // the target for frame k+2
      j.pending.push_back(c.command(j.q, target));
      lag = (-2.0 + w * nao::kCycle * k) - j.q[knee];  // target at frame k minus q(k)
    }
    return lag;
  };
  // With the one-cycle delay and no feed-forward: e = (1-g)/g * w * dt (Eq. in joint_controller.hpp).
  EXPECT_NEAR(steady_lag(0.0), (1 - gain) / gain * w * nao::kCycle, 1e-9);
  EXPECT_NEAR(steady_lag(1.0), 0.0, 1e-9);
  EXPECT_NEAR(steady_lag(0.5), 0.5 * (1 - gain) / gain * w * nao::kCycle, 1e-9);
  EXPECT_THROW(we::JointController(0, 0.6, 1.5), std::invalid_argument);
  EXPECT_THROW(we::JointController(0, 0.6, -0.1), std::invalid_argument);
}

// Joint-speed time scaling: with joint_speed_share = 0.5 no leg target moves faster than half
// its joint's max speed from one cycle to the next, the plan clock slows where the unscaled plan
// would (time_scale < 1) and the walk still advances, by less than the unscaled one.
TEST(WalkEngine, JointSpeedShareBoundsThePlannedJointSpeeds) {
  auto walk = [](double share, double* max_demand, double* min_scale) {
    we::WalkParameters p;
    p.joint_speed_share = share;
    we::WalkEngine engine(p);
    IdealJoints j;
    we::SensorData s;
    we::JointArray last{};
    *max_demand = 0;
    *min_scale = 1;
    double com_x = 0;
    for (int k = 0; k < 250; ++k) {
      j.apply_and_step();
      s.time = 0.02 * k;
      s.joints = j.q;
      const auto o = engine.update(s, we::WalkRequest{1.0, 0, 0});
      j.pending.push_back(o.velocity);
      if (k > 0)
        for (const auto side : {nao::Side::Left, nao::Side::Right})
          for (const auto jt : nao::leg_joints(side)) {
            const auto i = static_cast<std::size_t>(nao::index(jt));
            *max_demand = std::max(*max_demand, std::abs(o.target[i] - last[i]) / (0.02 * nao::robot_type(0).max_speed(jt)));
          }
      last = o.target;
      *min_scale = std::min(*min_scale, o.telemetry.time_scale);
      com_x = o.telemetry.com_planned.x();
    }
    return com_x;
  };
  double demand_free = 0, demand_capped = 0, scale_free = 0, scale_capped = 0;
  const double x_free = walk(0.0, &demand_free, &scale_free);
  const double x_capped = walk(0.5, &demand_capped, &scale_capped);
  EXPECT_GT(demand_free, 0.5);            // the default plan asks for more than half the max speed
  EXPECT_LE(demand_capped, 0.5 + 1e-9);   // the scaled one never does
  EXPECT_EQ(scale_free, 1.0);
  EXPECT_LT(scale_capped, 1.0);
  EXPECT_GE(scale_capped, 0.1);
  EXPECT_GT(x_capped, 0.3);
  EXPECT_LT(x_capped, x_free);
}

TEST(WalkEngine, WalksForwardWithContinuousPlanAndEvents) {
  we::WalkParameters p;
  we::WalkEngine engine(p);
  IdealJoints j;
  we::SensorData s;
  int events = 0;
  double last_com_x = 0;
  bool ik_ok = true;
  double max_swing = 0;
  // The stop: forward steps shrinking by max_forward_decrease from step_length to zero.
  double stop_distance = 0;
  int stop_steps = 0;
  for (double dx = p.step_length - p.max_forward_decrease; dx > 1e-9; dx -= p.max_forward_decrease, ++stop_steps)
    stop_distance += dx;
  const int stop_cycles = static_cast<int>(((stop_steps + 2) * p.step_period() + p.stop_time) / 0.02) + 10;
  for (int k = 0; k < 300 + stop_cycles; ++k) {
    j.apply_and_step();
    s.time = 0.02 * k;
    s.joints = j.q;
    const we::WalkRequest req = k < 300 ? we::WalkRequest{1.0, 0, 0} : we::WalkRequest{};
    const auto o = engine.update(s, req);
    j.pending.push_back(o.velocity);
    const auto& t = o.telemetry;
    EXPECT_GE(t.com_planned.x(), last_com_x - 1e-3) << "COM goes backwards at k " << k;
    EXPECT_LT(std::abs(t.com_planned.x() - last_com_x), 0.02) << "COM jump at k " << k;
    last_com_x = t.com_planned.x();
    max_swing = std::max(max_swing, t.swing_z);
    ik_ok = ik_ok && t.ik_ok;
    if (!t.ik_ok) ADD_FAILURE() << "ik at k " << k << " phase " << static_cast<int>(t.phase);
    if (o.event) {
      ++events;
      EXPECT_LT(std::abs(o.event->x_f), 0.05);  // Eq. (25): COM near the feet centre
    }
  }
  EXPECT_TRUE(ik_ok);
  EXPECT_NEAR(max_swing, p.swing_height, 1e-3);
  EXPECT_GT(events, 20);
  EXPECT_EQ(engine.phase(), we::WalkPhase::Standing);  // stopped after the request went to zero
  // ~6 s of walking at up to 0.44 m/s (ramp-up included), then the stop.
  EXPECT_GT(last_com_x, 1.2 + stop_distance);
  EXPECT_LT(last_com_x, 2.6 + stop_distance);
}

// The perceptor clock as the server prints it: two decimals.
double printed_time(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", t);
  return std::stod(buf);
}

// rcssserver3d's clock is a float: 0.02 added to it per cycle, printed with two decimals. At a
// few hundred seconds (an idle server runs ahead before an agent connects) the printed steps are
// 0.01, 0.02 and 0.03 s; the sync clock counts frames and gives the cycle times a fresh
// `gaitswarm sim` prints, to the bit after elapsed_time.
TEST(SyncClock, CountsCyclesWhereTheServersFloatClockStutters) {
  float server = 261.0F;
  double last = printed_time(server);
  bool stutters = false;
  we::SyncClock clock;
  for (int k = 0; k < 3000; ++k) {
    const double printed = printed_time(server);
    if (k > 0 && std::abs((printed - last) - 0.02) > 0.005) stutters = true;
    last = printed;
    ASSERT_EQ(we::elapsed_time(0.0, clock.tick()), we::elapsed_time(0.0, printed_time(0.02 * k))) << k;
    server += 0.02F;
  }
  EXPECT_TRUE(stutters) << "the float clock printed no uneven step: the test shows nothing";
}

TEST(ElapsedTime, DoesNotDependOnTheAbsoluteStart) {
  // 0.70 - 0.20 is 0.49999999999999994 in doubles, 0.62 - 0.12 is 0.5.
  EXPECT_LT(printed_time(0.70) - printed_time(0.20), 0.5);
  EXPECT_EQ(we::elapsed_time(printed_time(0.20), printed_time(0.70)), 0.5);
  for (int k0 = 0; k0 < 20000; k0 += 7) {  // starts up to 400 s
    const double t0 = printed_time(0.02 * k0);
    for (int n : {1, 3, 25, 26, 250, 3001}) {
      const double t = printed_time(0.02 * (k0 + n));
      ASSERT_EQ(we::elapsed_time(t0, t), we::elapsed_time(0.0, printed_time(0.02 * n))) << k0 << " " << n;
    }
  }
}

// The robot joins a sync-mode server at a wall-clock-dependent time; the engine must command the
// same velocities, bit for bit, whatever the clock read at its first frame.
TEST(WalkEngine, OutputDoesNotDependOnWhenTheClockStarted) {
  auto run = [](int first_cycle) {
    we::WalkParameters p;
    we::WalkEngine engine(p);
    IdealJoints j;
    we::SensorData s;
    std::vector<we::JointArray> out;
    for (int k = 0; k < 300; ++k) {
      j.apply_and_step();
      s.time = printed_time(0.02 * (first_cycle + k));
      s.joints = j.q;
      const auto o = engine.update(s, k >= 25 && k < 250 ? we::WalkRequest{1.0, 0, 0.2} : we::WalkRequest{});
      j.pending.push_back(o.velocity);
      out.push_back(o.velocity);
    }
    return out;
  };
  const auto ref = run(6);
  for (int first : {10, 16, 17, 33, 4711}) {
    const auto other = run(first);
    for (std::size_t k = 0; k < ref.size(); ++k)
      ASSERT_EQ(other[k], ref[k]) << "first cycle " << first << ", cycle " << k;
  }
}

TEST(WalkEngine, StandingRequestKeepsTheStance) {
  we::WalkParameters p;
  we::WalkEngine engine(p);
  we::SensorData s;
  we::WalkOutput o;
  for (int k = 0; k < 20; ++k) {
    s.time = 0.02 * k;
    o = engine.update(s, {});
  }
  EXPECT_EQ(o.telemetry.phase, we::WalkPhase::Standing);
  EXPECT_NEAR(o.telemetry.left_foot.y - o.telemetry.right_foot.y, p.step_width, 1e-12);
  // Bent knees at the hip height of the parameters.
  EXPECT_LT(o.target[static_cast<std::size_t>(nao::index(nao::Joint::LKneePitch))], -0.3);
  EXPECT_TRUE(o.telemetry.ik_ok);
}

}  // namespace
