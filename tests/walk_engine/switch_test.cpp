// Switching parameter sets while walking (WalkEngine::set_parameters): blend() itself, and the
// engine in-process against the embedded simulator's World switching from the hand-tuned set to
// the trained straight-walk set (and to the trained turning set) in mid-walk without a fall and
// without a jump in the plan.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <numbers>

#include "gaitswarm/sim/world.hpp"
#include "gaitswarm/walk_engine/navigation.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/walk_engine.hpp"
#include "support/world_sensors.hpp"

namespace we = gaitswarm::walk_engine;
namespace sim = gaitswarm::sim;
namespace nao = gaitswarm::nao;

namespace {

struct Sets {
  std::vector<we::ParameterSpec> table;
  we::WalkParameters base, straight, turn;
};

const Sets& sets() {
  static const Sets s = [] {
    const std::string src = GAITSWARM_SOURCE_DIR;
    Sets r;
    r.table = we::load_parameter_table(src + "/configs/walk/parameters.json");
    r.base = we::load_walk_parameters(src + "/configs/walk/default.json", r.table);
    r.straight = we::load_walk_parameter_file(src + "/configs/walk/pclpso_straight.json", r.base, r.table);
    r.turn = we::load_walk_parameter_file(src + "/configs/walk/pclpso_turn.json", r.base, r.table);
    return r;
  }();
  return s;
}

TEST(Blend, EndsAreTheSetsAndTheMiddleIsTheMean) {
  const auto& s = sets();
  const auto a = s.base, b = s.straight;
  ASSERT_NE(a.step_time, b.step_time);
  EXPECT_EQ(we::to_vector(we::blend(a, b, 0.0)), we::to_vector(a));
  EXPECT_EQ(we::to_vector(we::blend(a, b, 1.0)), we::to_vector(b));
  const auto m = we::blend(a, b, 0.5);
  const auto va = we::to_vector(a), vb = we::to_vector(b), vm = we::to_vector(m);
  for (std::size_t i = 0; i < vm.size(); ++i) EXPECT_DOUBLE_EQ(vm[i], 0.5 * (va[i] + vb[i])) << i;
  // Fixed parameters blend too.
  we::WalkParameters c = a;
  c.gyro_roll_gain = a.gyro_roll_gain + 0.1;
  EXPECT_DOUBLE_EQ(we::blend(a, c, 0.25).gyro_roll_gain, a.gyro_roll_gain + 0.025);
  EXPECT_EQ(we::blend(a, c, 0.25).robot_type, a.robot_type);
}

TEST(Blend, RejectsOtherRobotTypesAndFactorsOutsideTheUnitInterval) {
  const auto& s = sets();
  we::WalkParameters other = s.base;
  other.robot_type = 2;
  EXPECT_THROW(we::blend(s.base, other, 0.5), std::invalid_argument);
  EXPECT_THROW(we::blend(s.base, s.straight, 1.5), std::invalid_argument);
  EXPECT_THROW(we::blend(s.base, s.straight, std::nan("")), std::invalid_argument);
  we::WalkEngine engine(s.base);
  EXPECT_THROW(engine.set_parameters(other), std::invalid_argument);
  EXPECT_THROW(engine.set_parameters(s.straight, -1.0), std::invalid_argument);
}

struct SwitchRun {
  double min_z = 1;
  double speed_before = 0, speed_after = 0;  // m/s over [1, switch] and the last 2 s
  double max_com_jump = 0;                   // largest change of the planned COM in one cycle, m
  double max_swing_jump = 0;                 // largest change of the planned swing-foot height, m
  std::vector<double> step_times;            // single-support time of each step, in order
  bool finished_switch = false;
  bool switching_left = false;
};

/// Walks straight for `total_s` (after 0.5 s of settling), switching to `next` at `switch_s`.
SwitchRun walk_and_switch(const we::WalkParameters& first, const we::WalkParameters& next, double switch_s,
                          double blend_s, double total_s, double turn = 0.0) {
  sim::WorldParams wp;
  wp.physics = sim::PhysicsMode::Fast;
  sim::World world(wp);
  const int id = world.add_robot(first.robot_type);
  world.place_robot(id, {-5, 0, 0.40}, -std::numbers::pi / 2);
  we::WalkEngine engine(first);
  we::HeadingEstimator heading;
  std::deque<we::JointArray> pending;
  SwitchRun r;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p_start = p0, p_switch = p0;
  double t_switch = -1;
  std::optional<Eigen::Vector2d> last_com;
  double last_h = 0;
  int last_step = -1;
  std::vector<std::pair<double, Eigen::Vector3d>> track;
  const double settle = 0.5;
  for (int k = 0; world.time() < settle + total_s; ++k) {
    gaitswarm::test::step_replying_late(world, id, pending);
    const auto sense = world.sense(id);
    const double t = world.time();
    we::SensorData s = gaitswarm::test::sensor_data(sense, t);
    const double yaw = heading.update(t, sense.gyro.z(), k == 0 ? std::optional<double>(0.0) : std::nullopt);
    const Eigen::Vector3d p = sense.torso.translation();
    if (k == 0) p0 = p;
    if (t_switch < 0 && t >= settle + switch_s) {
      engine.set_parameters(next, blend_s);
      t_switch = t;
      p_switch = p;
    }
    we::WalkRequest req;
    if (t > settle) {
      req = turn != 0.0 ? we::WalkRequest{0.5, 0.0, turn} : we::follow_line({p.x(), p.y(), yaw}, {p0.x(), p0.y(), 0}, 1.0);
    }
    if (std::abs(t - (settle + 1.0)) < 0.011) p_start = p;
    const auto o = engine.update(s, req);
    pending.push_back(o.velocity);
    const auto& tel = o.telemetry;
    if (engine.phase() != we::WalkPhase::Standing) {
      if (last_com) r.max_com_jump = std::max(r.max_com_jump, (tel.com_planned - *last_com).norm());
      last_com = tel.com_planned;
      r.max_swing_jump = std::max(r.max_swing_jump, std::abs(tel.swing_z - last_h));
      last_h = tel.swing_z;
      if (tel.step != last_step) {
        last_step = tel.step;
        r.step_times.push_back(engine.parameters().step_time);
      }
    }
    track.emplace_back(t, p);
    r.min_z = std::min(r.min_z, p.z());
  }
  r.speed_before = (p_switch.head<2>() - p_start.head<2>()).norm() / (t_switch - settle - 1.0);
  const auto& end = track.back();
  const auto it = std::find_if(track.begin(), track.end(), [&](const auto& e) { return e.first >= end.first - 2.0; });
  r.speed_after = (end.second.head<2>() - it->second.head<2>()).norm() / (end.first - it->first);
  r.switching_left = engine.switching();
  r.finished_switch = !engine.switching() &&
                      we::to_vector(engine.parameters()) == we::to_vector(engine.target_parameters());
  return r;
}

TEST(SwitchWhileWalking, HandTunedToTrainedStraightSetWithoutFallOrJump) {
  const auto& s = sets();
  const SwitchRun r = walk_and_switch(s.base, s.straight, 3.0, 0.6, 7.0);
  // The same walk with the trained set from the start and no switch: the motion's own
  // cycle-to-cycle changes, against which a jump would show.
  const SwitchRun plain = walk_and_switch(s.straight, s.straight, 3.0, 0.6, 7.0);
  EXPECT_GT(r.min_z, 0.28) << "fell";
  EXPECT_TRUE(r.finished_switch);
  // The trained set is faster (docs/results.md: 0.63 vs 0.41 m/s): the speed after the switch
  // shows it was really taken over.
  EXPECT_GT(r.speed_after, r.speed_before + 0.1) << r.speed_before << " -> " << r.speed_after;
  // No jump: the planned COM and swing foot change from cycle to cycle no more than in the
  // walk that never switches (and the COM at walking speed, < 3 cm per cycle).
  EXPECT_LT(r.max_com_jump, 0.03);
  EXPECT_LE(r.max_com_jump, plain.max_com_jump * 1.1 + 1e-3);
  EXPECT_LE(r.max_swing_jump, plain.max_swing_jump * 1.1 + 1e-3);
  // Steps took the new timing gradually: T_s goes from the old value to the new one, no step
  // outside that interval.
  ASSERT_GE(r.step_times.size(), 10u);
  const double lo = std::min(s.base.step_time, s.straight.step_time), hi = std::max(s.base.step_time, s.straight.step_time);
  for (double ts : r.step_times) {
    EXPECT_GE(ts, lo - 1e-12);
    EXPECT_LE(ts, hi + 1e-12);
  }
  EXPECT_DOUBLE_EQ(r.step_times.front(), s.base.step_time);
  EXPECT_DOUBLE_EQ(r.step_times.back(), s.straight.step_time);
  const auto between = std::count_if(r.step_times.begin(), r.step_times.end(),
                                     [&](double ts) { return ts > lo + 1e-9 && ts < hi - 1e-9; });
  EXPECT_GE(between, 1) << "no step with an intermediate timing: the switch was a jump";
}

TEST(SwitchWhileWalking, StraightSetToTurningSetWhileTurning) {
  const auto& s = sets();
  const SwitchRun r = walk_and_switch(s.straight, s.turn, 2.0, 0.6, 6.0, 0.5);
  EXPECT_GT(r.min_z, 0.28) << "fell";
  EXPECT_GT(r.speed_after, 0.1);
  EXPECT_GE(r.step_times.size(), 20u);
  EXPECT_DOUBLE_EQ(r.step_times.back(), s.turn.step_time);
  EXPECT_TRUE(r.finished_switch) << r.switching_left;
  EXPECT_LT(r.max_com_jump, 0.03);
}

}  // namespace
