#include "gaitswarm/walk_engine/walk_engine.hpp"

#include <gtest/gtest.h>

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

TEST(WalkEngine, WalksForwardWithContinuousPlanAndEvents) {
  we::WalkParameters p;
  we::WalkEngine engine(p);
  IdealJoints j;
  we::SensorData s;
  int events = 0;
  double last_com_x = 0;
  bool ik_ok = true;
  double max_swing = 0;
  for (int k = 0; k < 400; ++k) {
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
  // ~5 s of walking at up to 0.4 m/s (ramp-up included).
  EXPECT_GT(last_com_x, 1.2);
  EXPECT_LT(last_com_x, 2.6);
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
