// Integration: `gaitswarm walk` against a `gaitswarm sim --training` process over TCP (and one
// without --training, which it must refuse).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "sim/sim_process.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

/// Runs argv (output inherited) to its end, at most `timeout` (then killed); its exit code, or -1.
int run_to_end(const std::vector<std::string>& argv, std::chrono::seconds timeout) {
  gaitswarm::test::Child c(argv);
  return c.wait_exit(timeout) ? c.exit_code() : -1;
}

/// A NAO that only runs cycles: scene, then (syn) in reply to `cycles` frames, then it leaves.
/// No init, so it takes no team or init slot (those would move the next robot's start: a second
/// team is the right one, mirrored on the field). False if a frame did not come.
bool run_cycles_without_init(int port, int cycles) {
  gaitswarm::sim::test::FramedClient c(port);
  bool ok = c.connected() && c.send("(scene rsg/agent/nao/nao.rsg)");
  for (int i = 0; ok && i < cycles; ++i) ok = c.receive().has_value() && c.send("(syn)");
  return ok;
}

}  // namespace

TEST(WalkCommand, WalksForwardAgainstGaitswarmSimWithoutFalling) {
  const gaitswarm::test::TempDir dir("walk-cmd");
  const fs::path out = dir / "walk.json";
  gaitswarm::sim::test::SimProcess sim({"--training"});
  ASSERT_TRUE(sim.ok()) << "sim did not write its ports";
  EXPECT_EQ(run_to_end({GAITSWARM_BINARY, "walk", "--host", "127.0.0.1", "--port", std::to_string(sim.agent_port()),
                        "--monitor-port", std::to_string(sim.monitor_port()), "--distance", "1.0", "--time", "8",
                        "--json", out.string()},
                       std::chrono::seconds(90)),
            0);
  ASSERT_TRUE(fs::exists(out));
  const auto r = nlohmann::json::parse(std::ifstream(out));
  EXPECT_FALSE(r.at("fell").get<bool>());
  EXPECT_GE(r.at("distance_m").get<double>(), 1.0);
  EXPECT_GT(r.at("speed_mps").get<double>(), 0.25);
  EXPECT_LE(r.at("time_s").get<double>(), 8.0);
  // It stood until still after the beam: longer than the 0.5 s minimum (the drop makes it rock),
  // well before the 3 s cap.
  EXPECT_GT(r.at("settle_s").get<double>(), 0.6);
  EXPECT_LT(r.at("settle_s").get<double>(), 2.5);
}

// When the robot joins a sync-mode server depends on wall-clock timing (how many cycles the server
// has run before, how fast the client answers during the connect). The walk must not: a robot
// that runs a few cycles first shifts the start, and the telemetry stays the same to the byte.
TEST(WalkCommand, SameWalkWhateverCycleTheRobotJoinsAt) {
  const gaitswarm::test::TempDir dir("walk-cmd-shift");
  std::vector<std::string> telemetry;
  for (const int shift : {0, 2, 7}) {
    const fs::path tel = dir / ("tel_" + std::to_string(shift) + ".csv");
    gaitswarm::sim::test::SimProcess sim({"--training"});
    ASSERT_TRUE(sim.ok()) << "sim did not write its ports";
    if (shift > 0) {
      ASSERT_TRUE(run_cycles_without_init(sim.agent_port(), shift));
    }
    EXPECT_EQ(run_to_end({GAITSWARM_BINARY, "walk", "--host", "127.0.0.1", "--port", std::to_string(sim.agent_port()),
                          "--monitor-port", std::to_string(sim.monitor_port()), "--distance", "2.0", "--time", "8",
                          "--telemetry", tel.string()},
                         std::chrono::seconds(90)),
              0)
        << "shift " << shift;
    std::ifstream in(tel);
    telemetry.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    EXPECT_GT(telemetry.back().size(), 10000u) << "shift " << shift;
  }
  EXPECT_TRUE(telemetry[1] == telemetry[0]) << "a start 2 cycles later changed the walk";
  EXPECT_TRUE(telemetry[2] == telemetry[0]) << "a start 7 cycles later changed the walk";
}

// A server without ground truth in See (a stock rcssserver3d; here `gaitswarm sim` without
// --training) would let the robot walk its whole time limit and report 0 m: walk stops at once
// with an error that names the problem and the fix (simspark/server_check.hpp).
TEST(WalkCommand, RefusesAServerWithoutGroundTruthAndNamesTheFix) {
  const gaitswarm::test::TempDir dir("walk-cmd-truth");
  gaitswarm::sim::test::SimProcess sim({});
  ASSERT_TRUE(sim.ok()) << "sim did not write its ports";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = gaitswarm::test::run(
      {GAITSWARM_BINARY, "walk", "--host", "127.0.0.1", "--port", std::to_string(sim.agent_port()),
       "--monitor-port", std::to_string(sim.monitor_port()), "--distance", "3", "--json",
       (dir / "walk.json").string()},
      dir / "walk.out", dir / "walk.err", std::chrono::seconds(60));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string err = gaitswarm::test::slurp(dir / "walk.err");
  EXPECT_EQ(rc, 1) << err;
  EXPECT_NE(err.find("ground truth"), std::string::npos) << err;
  EXPECT_NE(err.find("scripts/rcssserver3d/launch"), std::string::npos) << err;
  EXPECT_NE(err.find("127.0.0.1:" + std::to_string(sim.agent_port())), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "walk.json")) << "no result for a walk that never started";
  EXPECT_LT(wall, 10.0) << "refused on the first frames, not after the time limit";
}
