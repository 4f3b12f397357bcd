// Every public fixture trace (traces/*.jsonl) replayed against a fresh real rcssserver3d: the
// client sends exactly the recorded strings (fixtures README 2: the connect record as its scene
// and a (syn) poke every 10 ms until the first frame; README 6.3: a trainer command on the
// monitor port 30 ms before its record's `sent`), and every frame must equal the recorded one
// byte for byte once `(time (now ..))` and the `(See ..)` block are removed (README 4: fresh
// servers are deterministic apart from absolute time and vision noise); the ground truth inside
// See (mypos, myorien) is noise-free and must be equal too. Label: rcssserver3d.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/sim_process.hpp"
#include "sim/trace_replay.hpp"
#include "support/rcssserver3d.hpp"
#include "support/traces.hpp"

namespace {

namespace fs = std::filesystem;
using gaitswarm::sim::test::FramedClient;
using gaitswarm::sim::testing::FrameValues;
using gaitswarm::sim::testing::parse_frame;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

using Record = gaitswarm::test::TraceRecord;

std::vector<Record> load(const std::string& name) { return gaitswarm::test::fixture_trace(name); }

/// The public traces, by name (the repeats/ subdirectory holds second runs of three of them).
std::vector<std::string> public_traces() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(GAITSWARM_FIXTURES_DIR) / "traces"))
    if (e.is_regular_file() && e.path().extension() == ".jsonl") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// The frame without its top-level (time ..) and (See ..) expressions, all else byte for byte.
std::string without_time_and_see(const std::string& f) {
  std::string out;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i] == '(' && depth++ == 0) start = i;
    if (f[i] == ')' && --depth == 0) {
      const std::string_view e(f.data() + start, i - start + 1);
      if (e.rfind("(time ", 0) != 0 && e.rfind("(See ", 0) != 0) out.append(e);
    }
    if (depth == 0 && f[i] != ')') out.push_back(f[i]);
  }
  return out;
}

double now_of(const std::string& f) {
  const auto p = f.find("(now ");
  return p == std::string::npos ? -1.0 : std::stod(f.substr(p + 5));
}
/// Parity of the server's cycle count at a frame: trainer commands are picked up, and monitor
/// messages sent, only every second cycle of it (README 6.3).
int cycle_parity(const std::string& f) { return static_cast<int>(std::llround(now_of(f) / 0.02) % 2); }

struct Replay {
  std::vector<std::string> frames;  ///< frames[i] answers records[i + 1]
  int pokes = 0;
  int attempts = 0;
  bool extra_frame = false;
  std::string restart;  ///< why it stopped after the first frame: "vision" or "monitor" phase
  double startup_s = 0, wall_s = 0;
};

/// One replay against a fresh `server` (or only its first frame when `restart` says why not).
Replay replay_once(gaitswarm::test::RealServer& server, const std::vector<Record>& recs) {
  Replay r;
  const auto t0 = Clock::now();
  r.startup_s = server.startup_s();
  FramedClient agent(server.agent_port());
  EXPECT_TRUE(agent.connected());
  const bool trainer = std::any_of(recs.begin(), recs.end(), [](const Record& x) { return x.trainer.has_value(); });
  std::optional<FramedClient> monitor;
  if (trainer) {
    monitor.emplace(server.monitor_port());
    EXPECT_TRUE(monitor->connected());
  }
  const std::string& connect = recs.at(0).sent.value();
  EXPECT_TRUE(agent.send(connect.substr(0, connect.find(")(syn)") + 1)));  // (scene ...)
  std::optional<std::string> frame;
  for (const auto deadline = Clock::now() + 20s; !frame && Clock::now() < deadline && !agent.closed_by_peer();) {
    EXPECT_TRUE(agent.send("(syn)"));
    ++r.pokes;
    frame = agent.receive(10ms);
  }
  EXPECT_TRUE(frame.has_value()) << "no first frame after " << r.pokes << " pokes";
  if (!frame) return r;
  r.frames.push_back(*frame);
  const std::string& first = recs.at(1).recv.value();
  if ((frame->find("(See ") == std::string::npos) != (first.find("(See ") == std::string::npos)) {
    r.restart = "vision";
    return r;
  }
  if (trainer && cycle_parity(*frame) != cycle_parity(first)) {
    r.restart = "monitor";
    return r;
  }
  for (std::size_t i = 1; i < recs.size() && recs[i].sent; ++i) {
    if (monitor) monitor->drain();
    if (recs[i].trainer) {
      std::this_thread::sleep_for(30ms);  // the recorder's pauses around a trainer command
      monitor->drain();
      EXPECT_TRUE(monitor->send(*recs[i].trainer));
      std::this_thread::sleep_for(30ms);
    }
    EXPECT_TRUE(agent.send(*recs[i].sent)) << "record " << i;
    if (i + 1 == recs.size()) break;
    frame = agent.receive(10s);
    EXPECT_TRUE(frame.has_value()) << "no frame for record " << i + 1 << " of " << recs.size();
    if (!frame) break;
    r.frames.push_back(*frame);
  }
  // Sync mode: without a reply to the last frame no further frame may come.
  r.extra_frame = agent.receive(200ms).has_value();
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

struct Errors {
  int identical = 0, see_phase_diff = 0, truth_diff = 0, hj_set_diff = 0, frp_set_diff = 0;
  double hj_deg = 0, acc = 0, gyr = 0, frp_c = 0, frp_f = 0, mypos = 0, myorien = 0;
  int first_diff = -1;
};

double max_diff(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

Errors compare(const std::vector<std::string>& got, const std::vector<Record>& recs) {
  Errors e;
  for (std::size_t i = 0; i < got.size() && i + 1 < recs.size(); ++i) {
    const std::string& want = recs[i + 1].recv.value();
    const bool same = without_time_and_see(got[i]) == without_time_and_see(want);
    e.identical += same;
    if (!same && e.first_diff < 0) e.first_diff = static_cast<int>(i);
    const FrameValues g = parse_frame(got[i]), w = parse_frame(want);
    e.see_phase_diff += (got[i].find("(See ") == std::string::npos) != (want.find("(See ") == std::string::npos);
    for (const auto& [name, deg] : w.hj_deg) {
      const auto it = g.hj_deg.find(name);
      if (it == g.hj_deg.end()) ++e.hj_set_diff;
      else e.hj_deg = std::max(e.hj_deg, std::abs(it->second - deg));
    }
    e.hj_set_diff += g.hj_deg.size() != w.hj_deg.size();
    e.acc = std::max(e.acc, max_diff(g.acc, w.acc));
    e.gyr = std::max(e.gyr, max_diff(g.gyr, w.gyr));
    for (const auto& [foot, f] : w.frp) {
      const auto it = g.frp.find(foot);
      if (it == g.frp.end()) {
        ++e.frp_set_diff;
        continue;
      }
      e.frp_c = std::max(e.frp_c, max_diff(it->second.c, f.c));
      e.frp_f = std::max(e.frp_f, max_diff(it->second.f, f.f));
    }
    e.frp_set_diff += g.frp.size() != w.frp.size();
    if (w.mypos && g.mypos) e.mypos = std::max(e.mypos, max_diff(*g.mypos, *w.mypos));
    if (w.myorien_deg && g.myorien_deg) e.myorien = std::max(e.myorien, std::abs(*g.myorien_deg - *w.myorien_deg));
    if (w.mypos.has_value() != g.mypos.has_value() || w.myorien_deg.has_value() != g.myorien_deg.has_value())
      ++e.truth_diff;
  }
  return e;
}

class RealServerReplay : public gaitswarm::test::RealServerTest,
                         public ::testing::WithParamInterface<std::string> {};

TEST_P(RealServerReplay, FramesEqualTheRecordingApartFromTimeAndSee) {
  const std::string name = GetParam();
  const auto recs = load(name);
  ASSERT_GT(recs.size(), 100u) << name;
  ASSERT_FALSE(recs.front().recv.has_value()) << name << ": the first record must be the connect record";
  // Two phases are set by the connect's timing, not by the recorded strings, and are taken from
  // the first frame; a fresh server is started until both are as recorded (12 tries):
  // * vision (See every third frame): the recordings have See in frame 0. On a loaded host the
  //   pokes can be used up in two server cycles instead of one; the robot hangs frozen before
  //   init, so only the vision counter shows it (seen once: 203 frames with See in other cycles);
  // * monitor, for a trace with a trainer command: the server picks up trainer commands every
  //   second cycle of its clock, which runs freely until the first frame, so a fresh server has
  //   either parity, and in the other one the command lands one frame later (README 6.3).
  Replay r;
  int vision_restarts = 0, monitor_restarts = 0;
  for (int attempt = 1; attempt <= 12; ++attempt) {
    auto server = start_server(name + "_" + std::to_string(attempt));
    ASSERT_TRUE(server->ok()) << server->log();
    r = replay_once(*server, recs);
    r.attempts = attempt;
    if (HasFailure()) {
      ADD_FAILURE() << server->log();
      return;
    }
    if (r.restart.empty()) break;
    (r.restart == "vision" ? vision_restarts : monitor_restarts)++;
  }
  ASSERT_TRUE(r.restart.empty()) << "12 fresh servers, none in the recorded " << r.restart << " phase";
  const Errors e = compare(r.frames, recs);
  const int frames = static_cast<int>(r.frames.size());
  std::printf("replay %-17s frames %3d/%3zu identical (w/o time, See) %3d | max |d| HJ %.2f deg, ACC %.2f, "
              "GYR %.2f, FRP c %.2f m f %.2f N, mypos %.2f m, myorien %.2f deg | differing sets FRP %d HJ %d See %d "
              "mypos %d | "
              "pokes %d, servers %d (restarts for vision %d, monitor %d), start %.2f s, replay %.2f s\n",
              name.c_str(), frames, recs.size() - 1, e.identical, e.hj_deg, e.acc, e.gyr, e.frp_c, e.frp_f,
              e.mypos, e.myorien, e.frp_set_diff, e.hj_set_diff, e.see_phase_diff, e.truth_diff, r.pokes, r.attempts,
              vision_restarts, monitor_restarts, r.startup_s, r.wall_s);
  EXPECT_EQ(frames, static_cast<int>(recs.size()) - 1);
  EXPECT_EQ(e.identical, frames) << "first difference at frame " << e.first_diff << ":\n  got  "
                                 << (e.first_diff >= 0 ? r.frames[static_cast<std::size_t>(e.first_diff)] : "")
                                 << "\n  want " << (e.first_diff >= 0 ? *recs[static_cast<std::size_t>(e.first_diff) + 1].recv : "");
  EXPECT_FALSE(r.extra_frame) << "a frame came without a (syn)";
  // Identical frames mean these are 0; they say by how much when frames are not.
  EXPECT_EQ(e.hj_deg, 0.0);
  EXPECT_EQ(e.acc, 0.0);
  EXPECT_EQ(e.gyr, 0.0);
  EXPECT_EQ(e.frp_c, 0.0);
  EXPECT_EQ(e.frp_f, 0.0);
  EXPECT_EQ(e.frp_set_diff, 0);
  EXPECT_EQ(e.hj_set_diff, 0);
  EXPECT_EQ(e.see_phase_diff, 0) << "frames with See where the recording has none, or the reverse";
  EXPECT_EQ(e.truth_diff, 0) << "See frames without the recorded ground truth (mypos, myorien), or the reverse";
  EXPECT_EQ(e.mypos, 0.0);
  EXPECT_EQ(e.myorien, 0.0);
}

INSTANTIATE_TEST_SUITE_P(PublicTraces, RealServerReplay, ::testing::ValuesIn(public_traces()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
