// sim::Simulation driven in-process: connect sequence, GS, vision phase, beam, trainer latency,
// play mode, fall rule, dead and malformed agents, determinism.
#include "gaitswarm/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>

#include "sim/sim_test_util.hpp"

namespace gaitswarm::sim {
namespace {

using test::connect_nao;
using test::parse;
using test::standing_nao;
using test::step;
using test::training_params;
constexpr double kDeg = 180.0 / std::numbers::pi;

TEST(Simulation, RejectsBadParameters) {
  SimulationParams p;
  p.max_agents = 0;
  EXPECT_THROW(Simulation{p}, std::invalid_argument);
}

TEST(Simulation, FirstFrameAfterSceneIsTheFallingRobotAtTheCreationPoint) {
  Simulation sim(training_params());
  EXPECT_FALSE(sim.ready());  // sync mode: nothing to run without agents
  std::string first;
  connect_nao(sim, &first);
  const auto p = parse(first);
  ASSERT_TRUE(p.see.has_value());
  EXPECT_FALSE(p.game.unum.has_value());
  EXPECT_EQ(p.game.play_mode, "BeforeKickOff");
  ASSERT_TRUE(p.see->mypos.has_value());
  EXPECT_NEAR(p.see->mypos->x(), 0.0, 0.01);
  EXPECT_NEAR(p.see->mypos->y(), -1.0, 0.01);
  EXPECT_NEAR(p.see->mypos->z(), 1.64, 0.015);  // head centre, two steps of free fall
  EXPECT_NEAR(*p.see->myorien * kDeg, 90.0, 0.01);
  EXPECT_EQ(p.joint_count(), 22);
  for (const auto& f : p.frp) EXPECT_FALSE(f.has_value());
}

TEST(Simulation, NoFrameWithoutSceneAndSyncWaitsAfterTheExemption) {
  Simulation sim(training_params());
  const auto a = sim.connect_agent();
  ASSERT_TRUE(a);
  int cycles = 0;
  while (sim.ready() && cycles < 100) {
    sim.run_cycle();
    EXPECT_TRUE(sim.sense_frame(*a).empty());
    ++cycles;
  }
  EXPECT_EQ(cycles, 5);  // the five exempt cycles after accept, then it waits for the scene
  ASSERT_TRUE(sim.on_agent_bytes(*a, "(scene rsg/agent/nao/nao.rsg)"));
  EXPECT_TRUE(sim.ready());
}

TEST(Simulation, InitTeamAndUnumAppearInExactlyOneGsTheSecondFrameAfterInit) {
  Simulation sim(training_params());
  const AgentId a = connect_nao(sim);
  std::vector<simspark::Perception> frames;
  frames.push_back(parse(step(sim, a, "(init (unum 0)(teamname ref))")));
  for (int i = 0; i < 6; ++i) frames.push_back(parse(step(sim, a)));
  int with_unum = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].game.unum) {
      ++with_unum;
      EXPECT_EQ(i, 1u) << "frame index after the reply";  // frame 2 counted from frame 0
      EXPECT_EQ(*frames[i].game.unum, 1);
      EXPECT_EQ(*frames[i].game.team, simspark::TeamSide::Left);
    }
  }
  EXPECT_EQ(with_unum, 1);
  // Frame 3 (a vision frame) shows the init slot of the left team, facing +x.
  ASSERT_TRUE(frames[2].see && frames[2].see->mypos);
  EXPECT_NEAR(frames[2].see->mypos->x(), -14.2, 0.02);
  EXPECT_NEAR(frames[2].see->mypos->y(), 9.2, 0.02);
  EXPECT_NEAR(*frames[2].see->myorien * kDeg, 0.0, 0.5);
  const auto info = sim.agent_info(a);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->side, Side::Left);
  EXPECT_EQ(info->unum, 1);
}

TEST(Simulation, SecondTeamIsRightThirdTeamIsRejected) {
  SimulationParams params = training_params();
  Simulation sim(params);
  const AgentId a = connect_nao(sim);
  const AgentId b = connect_nao(sim);
  const AgentId c = connect_nao(sim);
  ASSERT_TRUE(sim.on_agent_bytes(a, "(init (unum 1)(teamname aa))(syn)"));
  ASSERT_TRUE(sim.on_agent_bytes(b, "(init (unum 1)(teamname bb))(syn)"));
  ASSERT_TRUE(sim.on_agent_bytes(c, "(init (unum 1)(teamname cc))(syn)"));
  sim.run_cycle();
  EXPECT_EQ(sim.agent_info(a)->side, Side::Left);
  EXPECT_EQ(sim.agent_info(b)->side, Side::Right);
  EXPECT_EQ(sim.agent_info(c)->side, Side::None);
  EXPECT_NEAR(sim.agent_info(b)->torso.translation().x(), 14.2, 0.05);
  EXPECT_NEAR(sim.agent_info(c)->torso.translation().z(), 10.0, 0.05);
  EXPECT_EQ(sim.game().team_left, "aa");
  EXPECT_EQ(sim.game().team_right, "bb");
}

TEST(Simulation, SeeEveryThirdFrameAndTimeAdvancesByOneCycle) {
  Simulation sim(training_params());
  std::string first;
  const AgentId a = connect_nao(sim, &first);
  auto prev = parse(first);
  EXPECT_TRUE(prev.see.has_value());
  for (int k = 1; k < 30; ++k) {
    const auto p = parse(step(sim, a));
    EXPECT_EQ(p.see.has_value(), k % 3 == 0) << "frame " << k;
    EXPECT_NEAR(*p.time - *prev.time, 0.02, 1e-9);
    prev = p;
  }
}

TEST(Simulation, BeamMovesTheRobotInFrameKPlus2OnlyInAllowedModes) {
  Simulation sim(training_params());
  const AgentId a = standing_nao(sim, "ref", 1, -3, 0, 0, 10);
  EXPECT_NEAR(sim.agent_info(a)->torso.translation().x(), -3.0, 0.05);
  step(sim, a, "(beam -5 2 90)");  // reply to frame k; frame k+1 is built in this cycle
  EXPECT_NEAR(sim.agent_info(a)->torso.translation().x(), -5.0, 0.05);
  // The beam target is clamped to the own half and the field; a robot on the halfway line
  // overlaps the opponent half and the BeforeKickOff rule puts it back to x = -2.5.
  step(sim, a, "(beam 4 30 0)");
  EXPECT_NEAR(sim.agent_info(a)->torso.translation().x(), -2.5, 0.05);
  EXPECT_NEAR(sim.agent_info(a)->torso.translation().y(), 10.0, 0.05);
  // In PlayOn a beam is ignored.
  ASSERT_TRUE(sim.on_agent_bytes(a, "(syn)"));
  sim.on_trainer_bytes("(playMode PlayOn)");
  while (sim.game().mode != PlayMode::PlayOn) step(sim, a);
  const double x = sim.agent_info(a)->torso.translation().x();
  step(sim, a, "(beam -8 0 0)");
  step(sim, a);
  EXPECT_NEAR(sim.agent_info(a)->torso.translation().x(), x, 0.1);
}

TEST(Simulation, BeamNoiseOutsideTrainingIsBounded) {
  SimulationParams p;
  p.seed = 7;
  Simulation sim(p);
  const AgentId a = standing_nao(sim, "ref", 1, -3, 1, 0, 0);
  const Eigen::Vector3d t = sim.agent_info(a)->torso.translation();
  EXPECT_LE(std::abs(t.x() + 3.0), 0.05 + 0.02);
  EXPECT_LE(std::abs(t.y() - 1.0), 0.05 + 0.02);
  EXPECT_GT(std::abs(t.x() + 3.0) + std::abs(t.y() - 1.0), 1e-6);  // noise was applied
}

// Sends the trainer command right after a cycle with a monitor frame (or one cycle later) and
// returns the index (relative to the frame k answered next) of the first frame in PlayOn.
int playon_latency(bool off_parity) {
  Simulation sim(training_params());
  sim.set_monitor_enabled(true);
  const AgentId a = standing_nao(sim, "ref", 1, -3, 0, 0, 4);
  while (!sim.has_monitor_frame()) step(sim, a);
  if (off_parity) step(sim, a);
  sim.on_trainer_bytes("(playMode PlayOn)");  // sent before the reply to frame k
  for (int i = 1; i <= 5; ++i) {
    const auto p = parse(step(sim, a));
    if (p.game.play_mode == "PlayOn") {
      EXPECT_NEAR(*p.game.game_time, 0.02, 1e-9);
      return i;
    }
    EXPECT_EQ(p.game.play_mode, "BeforeKickOff");
  }
  return -1;
}

TEST(Simulation, TrainerPlayModeShowsTwoFramesLaterWithTheMonitorParity) {
  EXPECT_EQ(playon_latency(false), 2);
  EXPECT_EQ(playon_latency(true), 3);
}

TEST(Simulation, TrainerMoveSetsPoseWithAbsoluteYaw) {
  Simulation sim(training_params());
  sim.set_monitor_enabled(true);
  const AgentId a = standing_nao(sim, "ref", 1, -3, 0, 0, 10);
  while (!sim.has_monitor_frame()) step(sim, a);
  sim.on_trainer_bytes("(agent (unum 1) (team Left) (move -3 2 0.4 45))");
  step(sim, a);
  step(sim, a);
  const auto t = sim.agent_info(a)->torso;
  EXPECT_NEAR(t.translation().y(), 2.0, 0.02);
  const Eigen::Vector3d fwd = t.rotation().col(1);
  EXPECT_NEAR(std::atan2(fwd.y(), fwd.x()) * kDeg, 135.0, 1.0);  // yaw 45 + 90
}

TEST(Simulation, DeadAgentIsRemovedAtEndOfCycleOthersCarryOn) {
  Simulation sim(training_params());
  const AgentId a = connect_nao(sim);
  const AgentId b = connect_nao(sim);
  ASSERT_TRUE(sim.on_agent_bytes(a, "(syn)"));
  ASSERT_TRUE(sim.on_agent_bytes(b, "(syn)"));
  sim.run_cycle();
  sim.disconnect_agent(a);
  const std::string fb = step(sim, b);
  EXPECT_FALSE(fb.empty());
  EXPECT_EQ(sim.agents(), std::vector<AgentId>{b});
  EXPECT_FALSE(step(sim, b).empty());
}

TEST(Simulation, MalformedFrameDropsOnlyThatAgent) {
  Simulation sim(training_params());
  const AgentId a = connect_nao(sim);
  const AgentId b = connect_nao(sim);
  EXPECT_FALSE(sim.on_agent_bytes(a, "(he1 1))(syn"));
  EXPECT_EQ(sim.take_dropped(), std::vector<AgentId>{a});
  EXPECT_FALSE(step(sim, b).empty());
  EXPECT_EQ(sim.agents(), std::vector<AgentId>{b});
  // Unknown predicates are not fatal.
  EXPECT_TRUE(sim.on_agent_bytes(b, "(frobnicate 1)(syn)"));
}

TEST(Simulation, SameSeedSameFramesOtherSeedOtherVisionNoise) {
  auto run = [](std::uint64_t seed) {
    SimulationParams p;  // stock noise, beam noise on
    p.seed = seed;
    Simulation sim(p);
    const AgentId a = standing_nao(sim, "ref", 1, -3, 0, 0, 5);
    std::string all;
    for (int i = 0; i < 12; ++i) all += step(sim, a, i % 2 ? "(he1 0.5)(lae1 1)" : "(he1 -0.5)");
    return all;
  };
  const std::string a = run(11), b = run(11), c = run(12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// A robot that was built, stepped and removed before must not change the physics of the next
// one. It leaves without an init: an init would take the team's first init slot and the first
// team name (rcssserver3d keeps both), which places the next robot elsewhere or on the other side
// before its beam. Vision noise is off (its stream is per agent id); the clocks differ, so time
// and game time are cut out of the frames before comparing.
TEST(Simulation, ARobotThatLeftDoesNotChangeTheNextOnesPhysics) {
  auto run = [](PhysicsMode mode, bool robot_before) {
    SimulationParams p = training_params();
    p.physics = mode;
    p.vision_noise = false;
    Simulation sim(p);
    if (robot_before) {
      const AgentId early = connect_nao(sim);
      for (int i = 0; i < 7; ++i) step(sim, early, "(lle3 1)(rae1 -1)");
      sim.disconnect_agent(early);
      sim.run_cycle();
    }
    const AgentId a = standing_nao(sim, "ref", 1, -3, 0, 0, 30);
    std::string all;
    for (int i = 0; i < 60; ++i) all += step(sim, a, i < 30 ? "(lle4 -1)(rae1 1)" : "(lle4 1)(rae1 -1)");
    static const std::regex clock(R"(\(now [-0-9.]+\)|\(t [-0-9.]+\))");
    return std::regex_replace(all, clock, "");
  };
  for (const PhysicsMode mode : {PhysicsMode::Fast, PhysicsMode::Exact}) {
    const std::string fresh = run(mode, false), after = run(mode, true);
    ASSERT_GT(fresh.size(), 10000u);
    std::size_t at = 0;
    while (at < fresh.size() && at < after.size() && fresh[at] == after[at]) ++at;
    EXPECT_EQ(at, fresh.size()) << (mode == PhysicsMode::Fast ? "fast" : "exact") << ": first difference at "
                                << at << ": " << fresh.substr(at > 40 ? at - 40 : 0, 120) << " | "
                                << after.substr(at > 40 ? at - 40 : 0, 120);
  }
}

TEST(Simulation, HearSelfInTheSecondFrameAfterSay) {
  Simulation sim(training_params());
  const AgentId a = standing_nao(sim, "ref", 1, -3, 0, 0, 2);
  const auto p1 = parse(step(sim, a, "(say hello)"));
  EXPECT_TRUE(p1.heard.empty());
  const auto p2 = parse(step(sim, a));
  ASSERT_EQ(p2.heard.size(), 1u);
  EXPECT_TRUE(p2.heard[0].self);
  EXPECT_EQ(p2.heard[0].message, "hello");
  EXPECT_EQ(p2.heard[0].team.value_or(""), "ref");
}

TEST(Simulation, FallRuleCountsOnlyWhenNotPausedAndMoveStandsItUp) {
  Simulation sim(training_params());
  sim.set_monitor_enabled(true);
  const AgentId a = standing_nao(sim, "ref", 2, -3, 0, 0, 30);
  EXPECT_FALSE(sim.agent_info(a)->fallen);
  for (int i = 0; i < 15; ++i) step(sim, a, "(lle5 1)(rle5 1)");
  step(sim, a, "(lle5 0)(rle5 0)");
  for (int i = 0; i < 100; ++i) step(sim, a);
  const AgentInfo fallen = sim.agent_info(a).value();
  EXPECT_TRUE(fallen.fallen);
  EXPECT_EQ(fallen.not_standing_cycles, 0);  // BeforeKickOff is paused: no counting
  while (!sim.has_monitor_frame()) step(sim, a);
  sim.on_trainer_bytes("(playMode PlayOn)");
  for (int i = 0; i < 20; ++i) step(sim, a);
  EXPECT_GT(sim.agent_info(a)->not_standing_cycles, 10);
  while (!sim.has_monitor_frame()) step(sim, a);
  sim.on_trainer_bytes("(agent (unum 2) (team Left) (move -3 0 0.4 -90))");
  for (int i = 0; i < 100; ++i) step(sim, a);
  const AgentInfo up = sim.agent_info(a).value();
  EXPECT_FALSE(up.fallen);
  EXPECT_GT(up.torso.translation().z(), 0.3);
}

TEST(Simulation, MonitorSendsFullStateThenDeltas) {
  Simulation sim(training_params());
  sim.set_monitor_enabled(true);
  const AgentId a = standing_nao(sim, "ref", 1, -3, 0, 0, 2);
  int full = 0, delta = 0;
  for (int i = 0; i < 10; ++i) {
    step(sim, a, "(he1 1)");
    if (!sim.has_monitor_frame()) continue;
    const std::string_view m = sim.monitor_frame();
    if (m.find("(RSG 0 1)") != std::string_view::npos) ++full;
    if (m.find("(RDS 0 1)") != std::string_view::npos) ++delta;
  }
  EXPECT_EQ(full + delta, 5);  // every second cycle
  EXPECT_GE(delta, 4);
  const std::string f = sim.monitor_full_state();
  EXPECT_NE(f.find("(FieldLength 30)"), std::string::npos);
  EXPECT_NE(f.find("(team_left ref)"), std::string::npos);
  sim.on_trainer_bytes("(reqfullstate)");
  for (int i = 0; i < 4; ++i) step(sim, a);
  // killsim
  sim.on_trainer_bytes("(killsim)");
  for (int i = 0; i < 2; ++i) step(sim, a);
  EXPECT_TRUE(sim.kill_requested());
}

}  // namespace
}  // namespace gaitswarm::sim
