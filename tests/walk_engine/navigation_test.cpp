#include "gaitswarm/walk_engine/navigation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <numbers>

namespace we = gaitswarm::walk_engine;

TEST(HeadingEstimator, IntegratesTheGyroAndPullsTowardAbsoluteYaw) {
  we::HeadingEstimator h(0.5);
  h.update(0.0, 0.0, std::nullopt);
  for (int k = 1; k <= 50; ++k) h.update(0.02 * k, 0.5, std::nullopt);  // 0.5 rad/s for 1 s
  EXPECT_NEAR(h.yaw(), 0.5, 1e-9);
  EXPECT_FALSE(h.absolute());
  // The first absolute reading sets the yaw, later ones remove half of the error each.
  h.update(1.02, 0.0, 1.0);
  EXPECT_NEAR(h.yaw(), 1.0, 1e-12);
  h.update(1.04, 0.0, 2.0);
  EXPECT_NEAR(h.yaw(), 1.5, 1e-12);
  EXPECT_TRUE(h.absolute());
  // Wraps across +-pi.
  h.reset(3.1);
  h.update(2.0, 0, std::nullopt);
  h.update(2.1, 1.0, std::nullopt);
  EXPECT_NEAR(h.yaw(), 3.2 - 2 * std::numbers::pi, 1e-9);
  EXPECT_THROW(we::HeadingEstimator(1.5), std::invalid_argument);
}

TEST(HeadingEstimator, SameYawWhateverTheClockReadAtTheStart) {
  auto run = [](int first_cycle) {
    we::HeadingEstimator h(0.0);
    double yaw = 0;
    for (int k = 0; k < 500; ++k) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2f", 0.02 * (first_cycle + k));  // the server's clock
      yaw = h.update(std::stod(buf), 0.3 + 0.01 * (k % 7), k == 0 ? std::optional<double>(0.1) : std::nullopt);
    }
    return yaw;
  };
  const double ref = run(6);
  for (int first : {10, 16, 17, 33, 4711}) EXPECT_EQ(run(first), ref) << first;
}

TEST(WaypointFollower, TurnsOnTheSpotThenWalksAndStopsAtTheEnd) {
  we::WaypointFollower f({{1.0, 0.0, std::nullopt}, {1.0, 1.0, std::numbers::pi}});
  // Facing away from the first target: turn on the spot (no forward), toward the shorter side.
  auto r = f.update({0, 0, 2.5});
  EXPECT_EQ(r.forward, 0.0);
  EXPECT_LT(r.turn, 0.0);
  // Facing it: walk forward, no turn.
  r = f.update({0, 0, 0});
  EXPECT_GT(r.forward, 0.5);
  EXPECT_NEAR(r.turn, 0.0, 1e-12);
  // Target slightly to the left: turn left while walking.
  r = f.update({0, -0.1, 0});
  EXPECT_GT(r.turn, 0.0);
  EXPECT_GT(r.forward, 0.0);
  // Reached the first one: the next is at +90 deg, so it turns left on the spot.
  r = f.update({0.99, 0.0, 0});
  EXPECT_EQ(f.index(), 1u);
  EXPECT_EQ(r.forward, 0.0);
  EXPECT_GT(r.turn, 0.0);
  // Near the last target: slows down.
  r = f.update({1.0, 0.8, std::numbers::pi / 2});
  EXPECT_GT(r.forward, 0.0);
  EXPECT_LT(r.forward, 0.6);
  // At it: turns to its heading, then the request is zero (the engine stops).
  r = f.update({1.0, 0.99, std::numbers::pi / 2});
  EXPECT_EQ(r.forward, 0.0);
  EXPECT_GT(r.turn, 0.0);
  r = f.update({1.0, 0.99, std::numbers::pi - 0.05});
  EXPECT_TRUE(f.done());
  EXPECT_TRUE(r.is_zero());
  EXPECT_THROW(we::WaypointFollower({}, we::FollowerParams{.arrive_radius = 0}), std::invalid_argument);
}

TEST(FollowLine, SteersBackOntoTheLine) {
  const we::Pose2 line{0, 0, 0};
  // Left of the line, parallel to it: turn right. Right of it: turn left. On it: straight.
  EXPECT_LT(we::follow_line({2, 0.3, 0}, line, 0.5).turn, 0.0);
  EXPECT_GT(we::follow_line({2, -0.3, 0}, line, 0.5).turn, 0.0);
  const auto on = we::follow_line({2, 0, 0}, line, 0.5);
  EXPECT_NEAR(on.turn, 0.0, 1e-12);
  EXPECT_NEAR(on.forward, 0.5, 1e-12);
  // Heading off by 0.2 rad to the left on the line: turn right.
  EXPECT_LT(we::follow_line({2, 0, 0.2}, line, 0.5).turn, 0.0);
}
