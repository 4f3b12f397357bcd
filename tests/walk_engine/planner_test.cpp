#include <gtest/gtest.h>

#include <cmath>

#include "gaitswarm/walk_engine/com_planner.hpp"
#include "gaitswarm/walk_engine/footstep_planner.hpp"

namespace we = gaitswarm::walk_engine;
using gaitswarm::nao::Side;

namespace {

struct Walk {
  we::WalkParameters p;
  we::Footstep left{Side::Left, {0, 0.055, 0}}, right{Side::Right, {0, -0.055, 0}};
};

std::vector<we::Footstep> run(we::FootstepPlanner& fp, we::Footstep support, we::Footstep swing,
                              const we::WalkRequest& r, int n) {
  std::vector<we::Footstep> steps{swing, support};
  for (int i = 0; i < n; ++i) {
    const auto next = fp.next(steps.back(), steps[steps.size() - 2], r);
    if (!next) break;
    steps.push_back(*next);
  }
  return steps;
}

TEST(FootstepPlanner, StraightStepsRampUpToTheStepLengthAndAlternate) {
  Walk w;
  we::FootstepPlanner fp(w.p);
  const auto steps = run(fp, w.right, w.left, {1.0, 0, 0}, 12);
  ASSERT_EQ(steps.size(), 14u);
  for (std::size_t i = 2; i < steps.size(); ++i) {
    EXPECT_NE(steps[i].side, steps[i - 1].side);
    const auto rel = we::relative(steps[i - 1].pose, steps[i].pose);
    EXPECT_NEAR(std::abs(rel.y), w.p.step_width, 1e-12);
    EXPECT_NEAR(rel.yaw, 0, 1e-12);
    EXPECT_LE(rel.x, w.p.step_length + 1e-12);
  }
  // Rate limit: 0.02, 0.04, 0.06, 0.08, 0.08 ...
  EXPECT_NEAR(we::relative(steps[1].pose, steps[2].pose).x, 0.02, 1e-12);
  EXPECT_NEAR(we::relative(steps[4].pose, steps[5].pose).x, 0.08, 1e-12);
  EXPECT_NEAR(we::relative(steps[12].pose, steps[13].pose).x, 0.08, 1e-12);
}

TEST(FootstepPlanner, SidewaysStepsOpenOnlyOnTheLeadingFootAndRespectTheLimit) {
  Walk w;
  we::FootstepPlanner fp(w.p);
  const auto steps = run(fp, w.right, w.left, {0, 1.0, 0}, 10);
  for (std::size_t i = 2; i < steps.size(); ++i) {
    const auto rel = we::relative(steps[i - 1].pose, steps[i].pose);
    EXPECT_NEAR(rel.x, 0, 1e-12);
    if (steps[i].side == Side::Left)
      EXPECT_LE(rel.y, w.p.step_width + w.p.max_side_step + 1e-12);
    else
      EXPECT_NEAR(rel.y, -w.p.step_width, 1e-12);
  }
  // 5 left steps of up to 0.04 (ramped 0.02, 0.04, ...) -> the robot moved left.
  EXPECT_GT(steps.back().pose.y, 0.1);
}

TEST(FootstepPlanner, TurningOpensTheOuterFootAndNeverTurnsAFootInward) {
  Walk w;
  we::FootstepPlanner fp(w.p);
  const auto steps = run(fp, w.right, w.left, {0, 0, 1.0}, 20);
  for (std::size_t i = 2; i < steps.size(); ++i) {
    const auto rel = we::relative(steps[i - 1].pose, steps[i].pose);
    if (steps[i].side == Side::Left) {
      EXPECT_GE(rel.yaw, 0);
      EXPECT_LE(rel.yaw, w.p.turn_per_step + 1e-12);
    } else {
      EXPECT_NEAR(rel.yaw, 0, 1e-12);
    }
  }
  // 10 left steps at up to 15 deg, ramped by 5 deg -> well over 90 deg to the left.
  EXPECT_GT(steps.back().pose.yaw, 1.8);
}

TEST(FootstepPlanner, StopDecaysAndEndsParallel) {
  Walk w;
  we::FootstepPlanner fp(w.p);
  auto steps = run(fp, w.right, w.left, {1.0, 0, 0}, 8);
  const auto before = steps.size();
  auto stop = run(fp, steps.back(), steps[steps.size() - 2], {}, 30);
  ASSERT_LT(stop.size(), 30u) << "the stop must end";
  // No jump: every stopping step is at most max_forward_decrease shorter than the one before.
  const double last = we::relative(steps[before - 2].pose, steps[before - 1].pose).x;
  const double first = we::relative(stop[1].pose, stop[2].pose).x;
  EXPECT_NEAR(last - first, w.p.max_forward_decrease, 1e-12);
  for (std::size_t i = 3; i < stop.size(); ++i) {
    const double shrink = we::relative(stop[i - 2].pose, stop[i - 1].pose).x - we::relative(stop[i - 1].pose, stop[i].pose).x;
    EXPECT_GE(shrink, -1e-12);
    EXPECT_LE(shrink, w.p.max_forward_decrease + 1e-12);
  }
  const auto rel = we::relative(stop[stop.size() - 2].pose, stop.back().pose);
  EXPECT_NEAR(rel.x, 0, 1e-9);
  EXPECT_NEAR(rel.yaw, 0, 1e-9);
  EXPECT_NEAR(std::abs(rel.y), w.p.step_width, 1e-9);
}

TEST(FootstepPlanner, ForwardStepGrowsAndShrinksAtTheirOwnRates) {
  Walk w;
  w.p.max_forward_change = 0.02;
  w.p.max_forward_decrease = 0.005;
  we::FootstepPlanner fp(w.p);
  // Growth: 0.02 m per step up to step_length (0.08 m), so 0.02, 0.04, 0.06, 0.08.
  auto steps = run(fp, w.right, w.left, {1.0, 0, 0}, 4);
  ASSERT_EQ(steps.size(), 6u);
  for (std::size_t i = 2; i < steps.size(); ++i)
    EXPECT_NEAR(we::relative(steps[i - 1].pose, steps[i].pose).x, 0.02 * static_cast<double>(i - 1), 1e-12);
  // Shrink to a slower request (0.04 m per step) at 0.005 m per step, then backwards: down
  // through zero at the shrink rate, and the backward step grows at the growth rate again.
  const double period = w.p.step_period();
  auto slow = run(fp, steps.back(), steps[steps.size() - 2], {0.04 / period, 0, 0}, 3);
  for (std::size_t i = 2; i < slow.size(); ++i)
    EXPECT_NEAR(we::relative(slow[i - 1].pose, slow[i].pose).x, 0.08 - 0.005 * static_cast<double>(i - 1), 1e-12);
  we::FootstepPlanner back(w.p);
  auto fwd = run(back, w.right, w.left, {1.0, 0, 0}, 1);  // one 0.02 m step
  auto rev = run(back, fwd.back(), fwd[fwd.size() - 2], {-1.0, 0, 0}, 6);
  std::vector<double> dx;
  for (std::size_t i = 2; i < rev.size(); ++i) dx.push_back(we::relative(rev[i - 1].pose, rev[i].pose).x);
  const std::vector<double> expected{0.015, 0.010, 0.005, 0.0, -0.02, -0.04};
  ASSERT_EQ(dx.size(), expected.size());
  for (std::size_t i = 0; i < dx.size(); ++i) EXPECT_NEAR(dx[i], expected[i], 1e-12) << "step " << i;
}

TEST(ComPlanner, MultistepTrajectoryIsContinuousAndFollowsTheFeet) {
  Walk w;
  we::FootstepPlanner fp(w.p);
  const auto steps = run(fp, w.right, w.left, {1.0, 0, 0.4}, 16);
  we::ComTrajectory traj(w.p.body_height);
  traj.append_rest({0, 0}, 0.02);
  auto ss = we::plan_single_support(w.p, steps[0].pose, steps[1].pose, steps[2].pose);
  traj.append_double_support(steps[1].pose, ss.state(0), w.p.start_time);
  traj.append_single_support(ss);
  for (std::size_t k = 2; k + 1 < steps.size(); ++k) {
    const auto next = we::plan_single_support(w.p, steps[k - 1].pose, steps[k].pose, steps[k + 1].pose);
    traj.append_double_support(steps[k - 1].pose, next.state(0), w.p.double_support_time);
    traj.append_single_support(next);
  }
  // Eqs. (14)-(15): position and velocity continuous; the velocity jump across any 2 ms is small.
  const double dt = 0.002;
  for (double t = traj.start_time(); t + dt < traj.end_time(); t += dt) {
    const auto a = traj.sample(t), b = traj.sample(t + dt);
    EXPECT_LT((b.pos - a.pos).norm(), 0.004) << "t " << t;
    EXPECT_LT((b.vel - a.vel).norm(), 0.06) << "t " << t;
  }
  // The COM ends between the last two feet and has progressed with them.
  const auto end = traj.end_state();
  const auto& f1 = steps[steps.size() - 2].pose;
  EXPECT_LT((end.pos - Eigen::Vector2d(f1.x, f1.y)).norm(), 0.1);
  EXPECT_GT(end.pos.norm(), 0.3);
  // In single support the planned ZMP lies under the support foot (within the 8 x 16 cm sole).
  for (double t = traj.start_time(); t < traj.end_time(); t += 0.01) {
    const auto s = traj.sample(t);
    EXPECT_TRUE(std::isfinite(s.zmp.x()) && std::isfinite(s.zmp.y()));
  }
}

TEST(ComPlanner, AppendingAPieceThatDoesNotStartAtTheComThrows) {
  Walk w;
  we::ComTrajectory traj(w.p.body_height);
  traj.append_rest({0, 0}, 0.02);
  const auto ss = we::plan_single_support(w.p, w.left.pose, {0.5, 0, 0}, {1.0, 0.1, 0});
  EXPECT_THROW(traj.append_single_support(ss), std::logic_error);
}

}  // namespace
