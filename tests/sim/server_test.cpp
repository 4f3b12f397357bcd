// The real `gaitswarm sim` process over TCP: fixture replay (structure byte-exact, values
// approximately), robustness against bad agents, killsim, and the stand / fall / trainer-move
// scenario. Label: integration.
#include <gtest/gtest.h>

#include <thread>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitswarm/simspark/perception.hpp"
#include "sim/sim_process.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::sim {
namespace {

using test::FramedClient;
using test::SimProcess;

// Top-level predicates of a frame with the (n NAME) of HJ/FRP: "time GS GYR ACC HJ:hj1 ...".
std::vector<std::string> structure(const std::string& frame, std::string* gs = nullptr) {
  std::vector<std::string> out;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (frame[i] == '(') {
      if (depth++ == 0) start = i;
    } else if (frame[i] == ')' && --depth == 0) {
      const std::string pred = frame.substr(start, i - start + 1);
      std::string name = pred.substr(1, pred.find_first_of(" ()", 1) - 1);
      if (name == "HJ" || name == "FRP") {
        const auto n = pred.find("(n ");
        name.push_back(':');
        name.append(pred, n + 3, pred.find(')', n) - n - 3);
      }
      if (name == "GS" && gs) *gs = pred;
      out.push_back(name);
    }
  }
  return out;
}

std::vector<nlohmann::json> load_trace(const std::string& name) {
  std::ifstream f(std::string(GAITSWARM_FIXTURES_DIR) + "/traces/" + name + ".jsonl");
  std::vector<nlohmann::json> recs;
  std::string line;
  while (std::getline(f, line))
    if (!line.empty()) recs.push_back(nlohmann::json::parse(line));
  return recs;
}

struct ReplayResult {
  int frames = 0, structure_equal = 0, gs_equal = 0, see_equal = 0, frp_sets_equal = 0;
  bool times_ok = true;
  simspark::Perception last;
};

// Replays the agent side of a recorded trace against a fresh `gaitswarm sim --training`.
ReplayResult replay(const std::string& name, const std::vector<std::string>& extra = {}) {
  ReplayResult r;
  const auto recs = load_trace(name);
  EXPECT_GT(recs.size(), 10u) << name;
  std::vector<std::string> args = {"--training", "--physics", "exact"};
  args.insert(args.end(), extra.begin(), extra.end());
  SimProcess sim(args);
  EXPECT_TRUE(sim.ok());
  if (!sim.ok()) return r;
  FramedClient agent(sim.agent_port());
  EXPECT_TRUE(agent.connected());
  bool has_trainer = false;
  for (const auto& rec : recs) has_trainer = has_trainer || rec.contains("trainer");
  std::unique_ptr<FramedClient> trainer;
  if (has_trainer) trainer = std::make_unique<FramedClient>(sim.monitor_port());
  std::optional<std::string> trainer_pending;
  EXPECT_TRUE(agent.send(recs[0]["sent"].get<std::string>().substr(
      0, recs[0]["sent"].get<std::string>().find(")(syn)") + 6)));  // (scene ...)(syn)
  double prev_time = -1;
  for (std::size_t i = 1; i < recs.size(); ++i) {
    const auto& rec = recs[i];
    const auto frame = agent.receive();
    EXPECT_TRUE(frame.has_value()) << name << " record " << i;
    if (!frame) break;
    const std::string want = rec["recv"].get<std::string>();
    std::string gs_got, gs_want;
    auto s_got = structure(*frame, &gs_got), s_want = structure(want, &gs_want);
    ++r.frames;
    r.gs_equal += gs_got == gs_want;
    const bool see_got = std::find(s_got.begin(), s_got.end(), "See") != s_got.end();
    const bool see_want = std::find(s_want.begin(), s_want.end(), "See") != s_want.end();
    r.see_equal += see_got == see_want;
    auto strip_frp = [](std::vector<std::string> v) {
      std::erase_if(v, [](const std::string& s) { return s.rfind("FRP", 0) == 0; });
      return v;
    };
    r.frp_sets_equal += s_got == s_want;
    r.structure_equal += strip_frp(s_got) == strip_frp(s_want);
    auto p = simspark::parse_perception(*frame);
    EXPECT_TRUE(p.has_value());
    if (p.has_value()) {
      if (prev_time >= 0 && std::abs(*p->time - prev_time - 0.02) > 1e-6) r.times_ok = false;
      prev_time = *p->time;
      r.last = *p;
    }
    // The recorder's rule (fixtures README 6.3): a trainer command goes out only right after
    // a monitor frame that followed the agent frame just received, else one cycle later.
    if (i + 1 < recs.size() && recs[i + 1].contains("trainer")) {
      while (trainer->receive(std::chrono::milliseconds(20))) {}  // drain older monitor frames
    }
    if (rec.contains("trainer")) trainer_pending = rec["trainer"].get<std::string>();
    if (trainer_pending) {
      bool fresh = false;
      while (trainer->receive(std::chrono::milliseconds(20))) fresh = true;
      if (fresh) {
        EXPECT_TRUE(trainer->send(*trainer_pending));
        trainer_pending.reset();
      }
    }
    if (rec["sent"].is_null()) break;
    EXPECT_TRUE(agent.send(rec["sent"].get<std::string>()));
  }
  return r;
}

TEST(ServerReplay, StandIdleMatchesTheRecordedFrameStructure) {
  const ReplayResult r = replay("stand_idle");
  EXPECT_GT(r.frames, 500);
  EXPECT_EQ(r.structure_equal, r.frames);  // predicate order and presence (FRP aside)
  EXPECT_EQ(r.gs_equal, r.frames);         // GS byte-exact, unum/team in frame 2 only
  EXPECT_EQ(r.see_equal, r.frames);        // See in frames 0, 3, 6, ...
  EXPECT_TRUE(r.times_ok);
  EXPECT_GE(r.frp_sets_equal, r.frames * 9 / 10);
  // Still standing at rest at the end (trace summary: ACC (0, 0, 9.81)).
  ASSERT_TRUE(r.last.acc.has_value());
  EXPECT_NEAR(r.last.acc->z(), 9.81, 0.3);
}

TEST(ServerReplay, FallForwardFallsAndMatchesStructure) {
  const ReplayResult r = replay("fall_forward");
  EXPECT_EQ(r.structure_equal, r.frames);
  EXPECT_EQ(r.gs_equal, r.frames);
  EXPECT_EQ(r.see_equal, r.frames);
  EXPECT_TRUE(r.times_ok);
}

TEST(ServerReplay, TrainerMoveTakesEffectWithAgentLatency) {
  const ReplayResult r = replay("trainer_move");
  EXPECT_EQ(r.structure_equal, r.frames);
  EXPECT_EQ(r.gs_equal, r.frames);
  EXPECT_EQ(r.see_equal, r.frames);
}

// Connects a NAO with raw frames: scene, init, beam; returns after `settle` frames.
void start_nao(FramedClient& c, double x = -3, int settle = 50) {
  ASSERT_TRUE(c.send("(scene rsg/agent/nao/nao.rsg)(syn)"));
  ASSERT_TRUE(c.receive());
  ASSERT_TRUE(c.send("(init (unum 1)(teamname ref))(syn)"));
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(c.receive());
    ASSERT_TRUE(c.send(i == 2 ? "(beam " + std::to_string(x) + " 0 0)(syn)" : "(syn)"));
  }
  for (int i = 0; i < settle; ++i) {
    ASSERT_TRUE(c.receive());
    ASSERT_TRUE(c.send("(syn)"));
  }
}

// Head height from the next vision frame (answering with `reply` meanwhile).
double head_z(FramedClient& c, const std::string& reply = "(syn)") {
  for (int i = 0; i < 4; ++i) {
    const auto f = c.receive();
    if (!f) return -1;
    auto p = simspark::parse_perception(*f);
    EXPECT_TRUE(c.send(reply));
    if (p.has_value() && p->see && p->see->mypos) return p->see->mypos->z();
  }
  return -1;
}

TEST(ServerProcess, StandsSixtySecondsFallsAndTrainerMovePutsItBack) {
  SimProcess sim({"--training"});
  ASSERT_TRUE(sim.ok());
  FramedClient c(sim.agent_port());
  start_nao(c);
  double min_z = 10;
  for (int i = 0; i < 1000; ++i) min_z = std::min(min_z, head_z(c));  // 3000 cycles = 60 s
  EXPECT_GT(min_z, 0.5);
  for (int i = 0; i < 15; ++i) {
    ASSERT_TRUE(c.receive());
    ASSERT_TRUE(c.send("(lle5 1)(rle5 1)(syn)"));
  }
  ASSERT_TRUE(c.receive());
  ASSERT_TRUE(c.send("(lle5 0)(rle5 0)(syn)"));
  double z = 1;
  for (int i = 0; i < 40; ++i) z = head_z(c);
  EXPECT_LT(z, 0.3);  // lying
  FramedClient trainer(sim.monitor_port());
  // A monitor message comes after every second cycle: keep the agent stepping until it arrives.
  bool got = false;
  for (int i = 0; i < 10 && !got; ++i) {
    got = trainer.receive(std::chrono::milliseconds(200)).has_value();
    if (!got) {
      ASSERT_TRUE(c.receive());
      ASSERT_TRUE(c.send("(syn)"));
    }
  }
  ASSERT_TRUE(got) << "no monitor message";
  ASSERT_TRUE(trainer.send("(agent (unum 1) (team Left) (move -3 0 0.4 -90))"));
  for (int i = 0; i < 40; ++i) z = head_z(c);
  EXPECT_GT(z, 0.5);  // standing again
}

TEST(ServerProcess, MalformedAndOversizedFramesDropOnlyThatAgent) {
  SimProcess sim({"--training"});
  ASSERT_TRUE(sim.ok());
  FramedClient good(sim.agent_port());
  start_nao(good, -3, 2);
  // (Connections without a scene are waited for after their 5 exempt cycles, so these two
  // connect only now and send their scene at once.)
  FramedClient bad(sim.agent_port()), huge(sim.agent_port());
  ASSERT_TRUE(bad.send("(scene rsg/agent/nao/nao.rsg)(syn)"));
  ASSERT_TRUE(huge.send("(scene rsg/agent/nao/nao.rsg)(syn)"));
  ASSERT_TRUE(bad.send("((he1 1)"));          // unbalanced: not S-expression text
  ASSERT_TRUE(huge.send_raw(std::string("\x7f\xff\xff\xff", 4)));  // 2 GiB declared
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(good.receive()) << "the good agent stalled at frame " << i;
    ASSERT_TRUE(good.send("(syn)"));
  }
  while (bad.receive()) {}
  EXPECT_TRUE(bad.closed_by_peer());
  while (huge.receive()) {}
  EXPECT_TRUE(huge.closed_by_peer());
}

TEST(ServerProcess, KillsimStopsTheServer) {
  SimProcess sim({"--training"});
  ASSERT_TRUE(sim.ok());
  FramedClient c(sim.agent_port());
  FramedClient trainer(sim.monitor_port());
  start_nao(c, -3, 2);
  ASSERT_TRUE(trainer.send("(killsim)"));
  for (int i = 0; i < 5 && c.receive(); ++i) c.send("(syn)");
  ASSERT_TRUE(sim.wait_exit(std::chrono::seconds(5)));
  ASSERT_TRUE(sim.status());
  EXPECT_TRUE(WIFEXITED(*sim.status()));
  EXPECT_EQ(WEXITSTATUS(*sim.status()), 0);
}

}  // namespace
// --real-time: cycles are paced to the wall clock (a person watching), and a monitor (as
// RoboViz) that connects first receives the scene while a `gaitswarm walk` walks the robot.
TEST(ServerProcess, RealTimePacesCyclesAndAMonitorWatchesAWalk) {
  SimProcess sim({"--training", "--real-time"});
  ASSERT_TRUE(sim.ok());
  FramedClient monitor(sim.monitor_port());
  ASSERT_TRUE(monitor.connected());
  const gaitswarm::test::TempDir dir("rt-walk");
  const auto walk_json = dir / "walk.json";
  std::string cmd = std::string(GAITSWARM_BINARY) + " --log-level warn walk --host 127.0.0.1 --port " +
                    std::to_string(sim.agent_port()) + " --monitor-port " + std::to_string(sim.monitor_port()) +
                    " --time 3 --distance 10 --json " + walk_json.string() + " >/dev/null 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  std::thread walker([&] { EXPECT_EQ(std::system(cmd.c_str()), 0); });
  // The monitor's time is the game time, which starts running with the walk's PlayOn (sent
  // when the robot stands still after the beam); the pacing is measured from there.
  double first_time = -1, last_time = -1;
  int frames = 0, frames_at_first = 0;
  std::size_t most_moved = 0;  // transforms in the busiest delta
  std::string last;
  while (auto m = monitor.receive()) {
    ++frames;
    const auto t = m->find("(time ");
    if (t != std::string::npos) {
      const double time = std::stod(m->substr(t + 6));
      if (first_time < 0 && time > 0) {
        first_time = time;
        frames_at_first = frames;
      }
      if (first_time >= 0) last_time = time;
    }
    last = *m;
    std::size_t slts = 0;
    for (auto i = m->find("(SLT"); i != std::string::npos; i = m->find("(SLT", i + 1)) ++slts;
    if (m->find("(RDS 0 1)") != std::string::npos) most_moved = std::max(most_moved, slts);
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(30)) break;
    if (std::filesystem::exists(walk_json) && frames > 0 && std::filesystem::file_size(walk_json) > 0) break;
  }
  walker.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ifstream in(walk_json);
  const auto result = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(result.is_discarded());
  EXPECT_FALSE(result["fell"].get<bool>());
  EXPECT_GT(result["distance_m"].get<double>(), 0.5);  // 3 s of walking at ~0.4 m/s
  // Paced: the simulated time the monitor saw cannot run ahead of the wall clock (sync mode
  // alone runs ~100x faster), and a message arrived every second cycle (25 per simulated s).
  ASSERT_GT(first_time, 0) << "the game time never started";
  ASSERT_GT(last_time, first_time);
  const double sim_span = last_time - first_time;
  EXPECT_GE(sim_span, 3.0);
  EXPECT_LE(sim_span, wall + 0.1) << "simulated " << sim_span << " s in " << wall << " s of wall time";
  EXPECT_NEAR((frames - frames_at_first) / sim_span, 25.0, 3.0);
  EXPECT_NE(last.find("(RDS 0 1)"), std::string::npos);
  // A walking robot: most of its bodies moved more than 5 mm between two messages, so deltas
  // carry their transforms (a standing one sends none).
  EXPECT_GE(most_moved, 10u);
}

}  // namespace gaitswarm::sim
