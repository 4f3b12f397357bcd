// Integration: the episode runner against a real `gaitswarm sim` process (label integration).
#include <gtest/gtest.h>

#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

#include <string>

#include "gaitswarm/experiment/own_simulator.hpp"
#include "gaitswarm/fitness/backend.hpp"
#include "gaitswarm/fitness/episode.hpp"

namespace gaitswarm::fitness {
namespace {

/// A `gaitswarm sim --training` of this build on free ports (experiment::OwnSimulator, as the
/// commands start theirs), and episode options for it.
class SimServer {
 public:
  explicit SimServer(const std::string& physics = "exact") : sim_(physics, GAITSWARM_BINARY) {}
  bool ok() const { return sim_.agent_port() > 0; }
  RunnerOptions options() const {
    RunnerOptions o;
    o.agent.port = static_cast<std::uint16_t>(sim_.agent_port());
    o.trainer.port = static_cast<std::uint16_t>(sim_.monitor_port());
    o.agent.sync_mode = true;
    o.fitness.episode.settle_time = 0.5;
    return o;
  }

 private:
  experiment::OwnSimulator sim_;
};

TEST(EpisodeIntegration, ShortF1EpisodeAgainstTheSimulator) {
  SimServer sim;
  ASSERT_TRUE(sim.ok()) << "gaitswarm sim did not start";
  RunnerOptions o = sim.options();
  EpisodeRunner runner(o);
  ASSERT_FALSE(runner.connect().has_value());
  EpisodeGoal goal;
  goal.kind = EpisodeGoal::Kind::Duration;
  goal.time_limit = 2.0;
  const Eigen::Vector3d start(-5.0, 1.0, 0.3);
  const EpisodeOutcome first = runner.run(walk_engine::WalkParameters{}, goal, start, 7);
  ASSERT_TRUE(first.ok()) << first.error->message;
  const EpisodeResult& r = *first.result;
  EXPECT_GE(r.reset_attempts, 1);
  EXPECT_NEAR(r.start.x, -5.0, 0.1);
  EXPECT_NEAR(r.start.y, 1.0, 0.1);
  EXPECT_NEAR(r.start.yaw, 0.3, 0.1);
  EXPECT_TRUE(r.fell || r.cycles == 100);
  EXPECT_FALSE(r.x_f.empty() && !r.fell);  // walking 2 s makes several double supports
  EXPECT_DOUBLE_EQ(r.fitness, f1(r.terms));
  // a second episode on the same connection resets the robot again
  const EpisodeOutcome second = runner.run(walk_engine::WalkParameters{}, goal, start, 8);
  ASSERT_TRUE(second.ok()) << second.error->message;
  EXPECT_NEAR(second.result->start.x, -5.0, 0.1);
}

// stop_hold: the last seconds of an F1 episode request a stop, so the robot covers less ground
// than in the same episode walked to its end, and the hand-tuned walk (configs/walk/default.json)
// stops without falling.
TEST(EpisodeIntegration, StopHoldEndsTheEpisodeStanding) {
  SimServer sim;
  ASSERT_TRUE(sim.ok()) << "gaitswarm sim did not start";
  EpisodeGoal goal;
  goal.kind = EpisodeGoal::Kind::Duration;
  goal.time_limit = 5.0;
  const Eigen::Vector3d start(-5.0, 0.0, 0.0);
  const std::filesystem::path walk_dir = std::filesystem::path(GAITSWARM_SOURCE_DIR) / "configs/walk";
  auto hand_tuned = walk_engine::load_walk_parameters(
      walk_dir / "default.json", walk_engine::load_parameter_table(walk_dir / "parameters.json"));
  // A stop in a few steps (0.02 m shorter per step), so that the stop fits the episode.
  hand_tuned.max_forward_decrease = 0.02;
  double progress[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    RunnerOptions o = sim.options();
    o.fitness.episode.stop_hold = k == 0 ? 0.0 : 2.5;
    EpisodeRunner runner(o);
    ASSERT_FALSE(runner.connect().has_value());
    const EpisodeOutcome out = runner.run(hand_tuned, goal, start, 11);
    ASSERT_TRUE(out.ok()) << out.error->message;
    EXPECT_FALSE(out.result->fell) << "stop_hold " << o.fitness.episode.stop_hold;
    progress[k] = out.result->progress;
  }
  // The default walks about 0.4 m/s: ~2 m in 5 s, ~1 m when it stops after 2.5 s (plus its stop).
  EXPECT_GT(progress[0], 1.5);
  EXPECT_LT(progress[1], progress[0] - 0.5);
  EXPECT_GT(progress[1], 0.5);
}

// Layered learning's two sets in one walk: the straight set while heading for the target, the
// turning set while turning toward it (a target 90 degrees to the left); the episode counts the
// switches, and without a switch configured there are none.
TEST(EpisodeIntegration, GaitSwitchUsesTheTurningSetWhileTurning) {
  SimServer sim;
  ASSERT_TRUE(sim.ok()) << "gaitswarm sim did not start";
  RunnerOptions o = sim.options();
  // The committed layered sets: the straight set, and a turning set that turns more per step.
  const std::filesystem::path walk_dir = std::filesystem::path(GAITSWARM_SOURCE_DIR) / "configs/walk";
  const auto table = walk_engine::load_parameter_table(walk_dir / "parameters.json");
  const auto defaults = walk_engine::load_walk_parameters(walk_dir / "default.json", table);
  const walk_engine::WalkParameters straight =
      walk_engine::load_walk_parameter_file(walk_dir / "layered_straight.json", defaults, table);
  walk_engine::WalkParameters turn = straight;
  turn.turn_per_step = 0.35;
  o.gait_switch = GaitSwitch{straight, 0.15, 0.4};
  EpisodeGoal goal;
  goal.kind = EpisodeGoal::Kind::Targets;
  goal.targets = {Eigen::Vector2d(0.0, 3.0)};
  goal.time_limit = 20.0;
  {
    EpisodeRunner runner(o);
    ASSERT_FALSE(runner.connect().has_value());
    const EpisodeOutcome out = runner.run(turn, goal, Eigen::Vector3d(-5.0, 0.0, 0.0), 3);
    ASSERT_TRUE(out.ok()) << out.error->message;
    EXPECT_FALSE(out.result->fell);
    EXPECT_GE(out.result->gait_switches, 2) << "turning set in, straight set back";
    EXPECT_EQ(out.result->arrival_times.size(), 1u);
  }  // disconnects: the simulator serves the next runner

  RunnerOptions plain = sim.options();
  EpisodeRunner runner2(plain);
  ASSERT_FALSE(runner2.connect().has_value());
  const EpisodeOutcome out2 = runner2.run(turn, goal, Eigen::Vector3d(-5.0, 0.0, 0.0), 3);
  ASSERT_TRUE(out2.ok()) << out2.error->message;
  EXPECT_EQ(out2.result->gait_switches, 0);
}

TEST(EpisodeIntegration, ResetThatCannotSucceedIsAnErrorNotAFitness) {
  SimServer sim;
  ASSERT_TRUE(sim.ok()) << "gaitswarm sim did not start";
  RunnerOptions o = sim.options();
  // mypos has 2 decimals: a start 3 mm off the grid can never be within 1 mm
  o.fitness.episode.jitter_xy = 0;
  o.fitness.episode.reset_tolerance_xy = 0.001;
  o.fitness.episode.start = {-5.003, 0.0, 0.0};
  NaoFitnessBackend off_grid(o, walk_engine::WalkParameters{}, {});
  try {
    off_grid.evaluate(walk_engine::WalkParameters{}, 1);
    FAIL() << "no EvaluationError";
  } catch (const EvaluationError& e) {
    EXPECT_EQ(e.kind(), EpisodeErrorKind::ResetFailed);
    EXPECT_NE(std::string(e.what()).find("2 times"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitswarm::fitness
