// Fidelity of sim::World against traffic recorded from a real rcssserver3d 0.7.3: every trace in
// GAITSWARM_FIXTURES_DIR/traces is replayed with the server's timing and compared per frame.
// Tolerances: docs/simulator.md "Fidelity".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "sim/trace_replay.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::sim::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> trace_files() {
  std::vector<std::string> out;
  const fs::path dir = fs::path(GAITSWARM_FIXTURES_DIR) / "traces";
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".jsonl") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

struct Tolerance {
  double joint_deg;
  double tilt_deg;
  double fall_s;
};

void expect_within(const std::string& trace, PhysicsMode mode, const Tolerance& tol) {
  SCOPED_TRACE(trace);
  const ReplayResult r = replay_trace(trace, mode);
  ASSERT_EQ(r.sim.size() + 1, r.records.size());
  const TraceErrors e = compare(r);
  EXPECT_GT(e.frames, 200);
  EXPECT_LE(e.joint_max_deg, tol.joint_deg) << "first frame over 1 deg: " << e.first_joint_divergence;
  EXPECT_LE(e.tilt_max_deg, tol.tilt_deg);
  // Foot forces within 10 % or 1 N, and the same feet present in every frame.
  EXPECT_EQ(e.frp_out_of_tol, 0) << "max |dfz| " << e.frp_max_abs << " N";
  EXPECT_EQ(e.frp_presence_mismatch, 0);
  EXPECT_EQ(e.fall_rec_s.has_value(), e.fall_sim_s.has_value());
  if (e.fall_rec_s && e.fall_sim_s) {
    EXPECT_LE(std::abs(*e.fall_rec_s - *e.fall_sim_s), tol.fall_s);
  }
}

TEST(PhysicsFidelity, FixtureDirectoryHasTheTraces) {
  const auto traces = trace_files();
  EXPECT_GE(traces.size(), 13u);
}

TEST(PhysicsFidelity, ExactModeMatchesEveryTrace) {
  for (const auto& t : trace_files()) expect_within(t, PhysicsMode::Exact, {1.0, 2.0, 0.1});
}

TEST(PhysicsFidelity, FastModeWithinTwiceTheExactTolerances) {
  // Fast mode on every trace, falls included (docs/simulator.md "Fast mode"): it never diverges,
  // and it is within twice the exact tolerances in every quantity: joints 2 deg, tilt 4 deg, foot
  // forces 20 % or 2 N with the same feet in contact, falls within 0.2 s; head position within 3 cm.
  for (const auto& t : trace_files()) {
    SCOPED_TRACE(t);
    const TraceErrors e = compare(replay_trace(t, PhysicsMode::Fast));
    EXPECT_TRUE(e.finite);
    EXPECT_GT(e.frames, 200);
    EXPECT_LE(e.joint_max_deg, 2.0) << "first frame over 1 deg: " << e.first_joint_divergence;
    EXPECT_LE(e.tilt_max_deg, 4.0);
    EXPECT_EQ(e.frp_out_of_twice_tol, 0) << "max |dfz| " << e.frp_max_abs << " N";
    EXPECT_EQ(e.frp_presence_mismatch, 0);
    EXPECT_EQ(e.fall_rec_s.has_value(), e.fall_sim_s.has_value());
    if (e.fall_rec_s && e.fall_sim_s) {
      EXPECT_LE(std::abs(*e.fall_rec_s - *e.fall_sim_s), 0.2);
    }
    EXPECT_LE(e.mypos_max, 0.03);
  }
}

// The joint sag of Fast mode (FastTree::sag): the type-4 robot stands on foot and toe boxes, a
// statically indeterminate support whose load split follows ODE's soft hinge rows. With rigid
// joints the split is 1.3 N off at rest (592 frames beyond the exact tolerance); with the sag
// only the touchdown transient is.
TEST(PhysicsFidelity, FastModeJointSagSplitsTheToeLoadAsTheRecording) {
  const std::string t = std::string(GAITSWARM_FIXTURES_DIR) + "/traces/stand_idle_type4.jsonl";
  const TraceErrors e = compare(replay_trace(t, PhysicsMode::Fast));
  EXPECT_LE(e.frp_out_of_tol, 5) << "max |dfz| " << e.frp_max_abs << " N";
  EXPECT_EQ(e.frp_presence_mismatch, 0);
}

/// Fast mode's errors on `trace` with the switch `option` on (the default) and off.
std::pair<TraceErrors, TraceErrors> fast_with_and_without(const char* trace, bool WorldParams::*option) {
  const std::string t = std::string(GAITSWARM_FIXTURES_DIR) + "/traces/" + trace + ".jsonl";
  WorldParams params;
  params.physics = PhysicsMode::Fast;
  params.*option = true;
  const TraceErrors with = compare(replay_trace(t, params));
  params.*option = false;
  return {with, compare(replay_trace(t, params))};
}

// Fast mode's contact drift correction (FastTree::drift_pos): while a NAO squats, advancing the
// leg joints by h times their rates lifts the held feet by a few micrometres per step; without the
// correction the soles rise into the contact surface layer, the front edge loses contact once per
// squat and comes back as a single-frame ACC spike of about 12 deg.
TEST(PhysicsFidelity, FastModeContactDriftKeepsASquattingRobotsFeetDown) {
  const auto [with, without] = fast_with_and_without("squat_open", &WorldParams::fast_contact_drift);
  EXPECT_LE(with.tilt_max_deg, 1.0);
  EXPECT_LE(with.frp_max_abs, 1.0);
  EXPECT_GT(without.tilt_max_deg, 4.0);  // the switch does what it says
}

// Fast mode hands a falling robot to dWorldStep (WorldParams::fast_exact_falls): the joint-space
// stepper keeps every joint exact where ODE's soft rows give, and at the impact on the ground that
// difference reaches the torso (30 deg of ACC tilt and 58 N in single frames of fall_backward).
TEST(PhysicsFidelity, FastModeFallsSteppedExactlyMatchTheImpact) {
  const auto [with, without] = fast_with_and_without("fall_backward", &WorldParams::fast_exact_falls);
  EXPECT_LE(with.tilt_max_deg, 2.0);
  EXPECT_LE(with.frp_max_abs, 2.0);
  EXPECT_GT(without.tilt_max_deg, 10.0);  // the switch does what it says
  EXPECT_GT(without.frp_max_abs, 20.0);
}

// Fast mode's leg compliance within the step (FastParams::leg_compliance): when lean_side's lifted
// foot lands (frame 314), ODE's soft hinge rows in series between foot and torso give within the
// step, and the landing foot takes 14 N of the load; with joints rigid within the step it took
// 29 N, and the split stayed 2-3.6 N off for the next frames.
TEST(PhysicsFidelity, FastModeLegComplianceSplitsALandingAsTheRecording) {
  const auto [with, without] = fast_with_and_without("lean_side", &WorldParams::fast_leg_compliance);
  EXPECT_EQ(with.frp_out_of_twice_tol, 0) << "max |dfz| " << with.frp_max_abs << " N";
  EXPECT_LE(with.frp_max_abs, 2.5);
  EXPECT_EQ(with.frp_presence_mismatch, 0);
  EXPECT_GT(without.frp_max_abs, 10.0);  // the switch does what it says
  EXPECT_GT(without.frp_out_of_twice_tol, 0);
}

TEST(PhysicsFidelity, RecordedFramesParse) {
  const auto traces = trace_files();
  ASSERT_FALSE(traces.empty());
  const auto records = load_trace(traces.front());
  ASSERT_GT(records.size(), 2u);
  const FrameValues& v = *records[1].recv;
  EXPECT_EQ(v.hj_deg.size() >= 22u, true);
  EXPECT_TRUE(v.mypos.has_value());  // frame 0 carries See with mypos (training config)
}

TEST(PhysicsFidelity, ReplayDetectsAWrongCommand) {
  // The comparison must be able to fail: replay stand_idle with a knee command spliced into the
  // settle phase (record of frame 29) and check that the joint error is reported.
  const std::string trace = std::string(GAITSWARM_FIXTURES_DIR) + "/traces/stand_idle.jsonl";
  const gaitswarm::test::TempDir dir("bad_trace");
  const fs::path tmp = dir / "bad_stand_idle.jsonl";
  {
    std::ifstream in(trace);
    std::ofstream out(tmp);
    std::string line;
    while (std::getline(in, line)) {
      auto j = nlohmann::json::parse(line);
      if (j.at("cycle").get<int>() == 29) j["sent"] = "(lle4 -1)(rle4 -1)(syn)";
      out << j.dump() << '\n';
    }
  }
  const TraceErrors e = compare(replay_trace(tmp.string(), PhysicsMode::Exact));
  fs::remove(tmp);
  EXPECT_GT(e.joint_max_deg, 10.0);
  EXPECT_EQ(e.first_joint_divergence, 31);  // applied before the step of frame 31
}

}  // namespace
}  // namespace gaitswarm::sim::testing
