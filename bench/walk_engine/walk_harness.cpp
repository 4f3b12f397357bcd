// Walk harness: runs the walk engine in-process against the embedded simulator's World with the
// server's timing (the reply to frame k is applied before the step producing frame k+2), and
// reports distance, speed and falls per trial. Optional CSV telemetry for the plots of
// docs/walk_engine.md. The trial loop is walk_trial.hpp's (shared with physics_transfer).
//
//   gaitswarm_walk_harness --params configs/walk/default.json --trials 20 --distance 15
//   gaitswarm_walk_harness --turn 1.0 --time 10 --csv turn.csv
//   gaitswarm_walk_harness --turn 0.8 --path "f:4,t:2,f:3,r:2,f:3" --csv path.csv
//   gaitswarm_walk_harness --waypoints "2,0;3,1;3,2;1,2" --time 60 --csv waypoints.csv
//
// Straight walks (no --path/--waypoints, no --side/--turn) steer onto the start line (world +x)
// with the HeadingEstimator (gyro yaw; --absolute-yaw adds the sim's torso yaw like myorien) and
// follow_line(); --no-steer walks open loop.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"
#include "walk_trial.hpp"

namespace we = gaitswarm::walk_engine;
namespace sim = gaitswarm::sim;
namespace nao = gaitswarm::nao;
namespace bench = gaitswarm::bench;

namespace {

std::vector<bench::Segment> parse_path(const std::string& text) {
  std::vector<bench::Segment> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.size() < 3 || item[1] != ':') throw std::invalid_argument("bad path segment " + item);
    const double seconds = std::stod(item.substr(2));
    if (std::string("fstrw").find(item[0]) == std::string::npos || !(seconds >= 0))
      throw std::invalid_argument("bad path segment " + item + " (kind f/s/t/r/w, seconds >= 0)");
    out.push_back({item[0], seconds});
  }
  return out;
}

std::vector<we::Waypoint> parse_waypoints(const std::string& text) {
  std::vector<we::Waypoint> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ';')) {
    const auto comma = item.find(',');
    if (comma == std::string::npos) throw std::invalid_argument("bad waypoint " + item);
    out.push_back({std::stod(item.substr(0, comma)), std::stod(item.substr(comma + 1)), std::nullopt});
  }
  return out;
}

/// One telemetry line per cycle (columns: the header written in main).
void write_telemetry(std::ostream& out, const bench::CycleView& c, int robot_type) {
  int saturated = 0;  // bit mask (nao::Joint index) of joints commanded at their max speed
  for (const auto& ji : nao::joints()) {
    const auto i = static_cast<std::size_t>(nao::index(ji.joint));
    if (std::abs(c.output.velocity[i]) >= nao::robot_type(robot_type).max_speed(ji.joint) - 1e-9) saturated |= 1 << i;
  }
  const Eigen::Vector3d p = c.sense.torso.translation();
  const auto& tl = c.output.telemetry;
  out << c.time << ' ' << static_cast<int>(tl.phase) << ' ' << static_cast<int>(tl.support) << ' ' << tl.step << ' '
      << tl.com_planned.x() << ' ' << tl.com_planned.y() << ' ' << tl.zmp_planned.x() << ' '
      << tl.zmp_planned.y() << ' ' << (tl.cop_measured ? tl.cop_measured->x() : NAN) << ' '
      << (tl.cop_measured ? tl.cop_measured->y() : NAN) << ' ' << tl.swing_x << ' ' << tl.swing_z << ' '
      << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << tl.left_foot.x << ' ' << tl.left_foot.y << ' '
      << tl.right_foot.x << ' ' << tl.right_foot.y << ' ' << (tl.com_measured ? tl.com_measured->x() : NAN)
      << ' ' << (tl.com_measured ? tl.com_measured->y() : NAN) << ' ' << tl.left_measured.x << ' '
      << tl.left_measured.y << ' ' << tl.right_measured.x << ' ' << tl.right_measured.y << ' ' << c.yaw_est << ' '
      << c.yaw_true << ' ' << saturated << ' ' << tl.left_measured_z << ' ' << tl.right_measured_z << '\n';
}

/// One line per cycle of every leg joint's target (for frame k+2), measured angle (frame k) and
/// commanded velocity, rad and rad/s: the joint tracking and speed use of docs/walk_engine.md.
void write_joints(std::ostream& out, const bench::CycleView& c) {
  out << c.time;
  for (const auto side : {nao::Side::Left, nao::Side::Right})
    for (const auto j : nao::leg_joints(side)) {
      const auto i = static_cast<std::size_t>(nao::index(j));
      out << ' ' << c.output.target[i] << ' ' << c.sense.joint_angle[i] << ' ' << c.output.velocity[i];
    }
  out << ' ' << c.output.telemetry.time_scale << '\n';
}

std::string joints_header() {
  std::string h = "t";
  for (const auto side : {nao::Side::Left, nao::Side::Right})
    for (const auto j : nao::leg_joints(side)) {
      const std::string n(nao::info(j).perceptor);
      h += " " + n + "_target " + n + "_q " + n + "_v";
    }
  return h + " time_scale\n";
}

/// Each joint's measured range while walking and how often it is within 1 deg of a stop.
struct JointRanges {
  std::array<double, nao::kJointCount> q_min, q_max, near_stop{};
  int walking_cycles = 0;

  JointRanges() {
    q_min.fill(1e9);
    q_max.fill(-1e9);
  }
  void add(const sim::RobotSense& sense) {
    ++walking_cycles;
    for (const auto& ji : nao::joints()) {
      const auto i = static_cast<std::size_t>(nao::index(ji.joint));
      const double q = sense.joint_angle[i] * 180 / std::numbers::pi;
      q_min[i] = std::min(q_min[i], q);
      q_max[i] = std::max(q_max[i], q);
      if (q < ji.min_deg + 1 || q > ji.max_deg - 1) near_stop[i] += 1;
    }
  }
  void print() const {
    for (const auto& ji : nao::joints()) {
      const auto i = static_cast<std::size_t>(nao::index(ji.joint));
      if (ji.joint < nao::Joint::LHipYawPitch || ji.joint > nao::Joint::RAnkleRoll) continue;
      std::cout << "joint " << ji.perceptor << " range_deg " << q_min[i] << " .. " << q_max[i] << " stops "
                << ji.min_deg << " .. " << ji.max_deg << " near_stop_fraction "
                << near_stop[i] / std::max(1, walking_cycles) << "\n";
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"walk engine against the embedded simulator"};
  std::string params_file = "configs/walk/default.json", table_file = "configs/walk/parameters.json";
  std::string csv, joints_csv, path_text;
  int trials = 1;
  unsigned seed = 1;
  double distance = 15, max_time = 60, forward = 1.0, side = 0, turn = 0, noise_xy = 0.05, noise_yaw = 0.17;
  app.add_option("--params", params_file, "walk config or training result (over configs/walk/default.json)");
  app.add_option("--table", table_file);
  app.add_option("--trials", trials);
  app.add_option("--seed", seed);
  app.add_option("--distance", distance, "stop a trial after this distance (m)");
  app.add_option("--time", max_time, "stop a trial after this time (s)");
  app.add_option("--forward", forward);
  app.add_option("--side", side);
  app.add_option("--turn", turn);
  app.add_option("--path", path_text, "segments kind:seconds, kind f/s/t/r/w (forward, side, turn, turn back, wait; uses --forward/--side/--turn)");
  app.add_option("--noise-xy", noise_xy, "start position noise (m), like beam noise");
  app.add_option("--noise-yaw", noise_yaw, "start yaw noise (rad)");
  app.add_option("--csv", csv, "telemetry of the first trial");
  app.add_option("--joints-csv", joints_csv, "leg joints of the first trial: target, measured angle, commanded velocity");
  std::string waypoints_text;
  bool no_steer = false, absolute_yaw = false;
  std::string physics = "exact";
  bool joint_ranges = false;
  app.add_flag("--joint-ranges", joint_ranges, "print each leg joint's measured range and cycles near a stop (first trial)");
  app.add_option("--physics", physics, "simulator physics: exact or fast (as gaitswarm sim --physics)")
      ->check(CLI::IsMember({"exact", "fast"}));
  app.add_option("--waypoints", waypoints_text, "x,y;x,y;... targets relative to the start (start heading = +x)");
  app.add_flag("--no-steer", no_steer, "straight walk without heading control");
  app.add_flag("--absolute-yaw", absolute_yaw, "feed the sim's torso yaw to the heading estimator (like myorien)");
  std::string switch_file;
  double switch_at = 0, switch_blend = 0.5;
  app.add_option("--switch-params", switch_file, "walk config to switch to while walking (set_parameters)");
  app.add_option("--switch-at", switch_at, "walk time of the switch (s)");
  app.add_option("--switch-blend", switch_blend, "blend time of the switch (s)");
  CLI11_PARSE(app, argc, argv);

  const auto table = we::load_parameter_table(table_file);
  // A walk config, or a training result over configs/walk/default.json (as gaitswarm eval reads it).
  const auto params =
      we::load_walk_parameter_file(params_file, we::load_walk_parameters("configs/walk/default.json", table), table);
  bench::WalkPlan plan;
  plan.forward = forward;
  plan.side = side;
  plan.turn = turn;
  plan.path = path_text.empty() ? std::vector<bench::Segment>{} : parse_path(path_text);
  plan.waypoints = waypoints_text.empty() ? std::vector<we::Waypoint>{} : parse_waypoints(waypoints_text);
  plan.steer = !no_steer && plan.path.empty() && plan.waypoints.empty() && side == 0 && turn == 0;
  plan.absolute_yaw = absolute_yaw;
  if (!switch_file.empty()) {
    plan.switch_params = we::load_walk_parameter_file(
        switch_file, we::load_walk_parameters("configs/walk/default.json", table), table);
    plan.switch_at = switch_at;
    plan.switch_blend = switch_blend;
  }
  std::mt19937 rng(seed);
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    out << "t phase support step com_x com_y zmp_x zmp_y cop_x cop_y swing_x swing_z torso_x torso_y torso_z "
           "lf_x lf_y rf_x rf_y comm_x comm_y lfm_x lfm_y rfm_x rfm_y yaw_est yaw_true saturated lfm_z rfm_z\n";
  }
  std::ofstream jout;
  if (!joints_csv.empty()) {
    jout.open(joints_csv);
    jout << joints_header();
  }
  int falls = 0;
  double sum_speed = 0, min_speed = 1e9, max_speed = 0, sum_turn_rate = 0, sum_path = 0;
  for (int trial = 0; trial < trials; ++trial) {
    bench::TrialParams tp;
    tp.physics = physics == "fast" ? sim::PhysicsMode::Fast : sim::PhysicsMode::Exact;
    tp.start = bench::noisy_start(rng, noise_xy, noise_yaw);
    tp.distance = distance;
    tp.max_time = max_time;
    JointRanges ranges;
    bench::CycleObserver observe;
    if (trial == 0 && (out.is_open() || jout.is_open() || joint_ranges)) {
      observe = [&](const bench::CycleView& c) {
        if (out.is_open()) write_telemetry(out, c, params.robot_type);
        if (jout.is_open()) write_joints(jout, c);
        if (joint_ranges && c.walking) ranges.add(c.sense);
      };
    }
    const bench::TrialResult res = bench::run_trial(params, plan, tp, observe);
    if (joint_ranges && trial == 0) ranges.print();
    falls += res.fell ? 1 : 0;
    const double speed = res.speed();
    sum_speed += speed;
    min_speed = std::min(min_speed, speed);
    sum_turn_rate += res.time > 0 ? res.turned / res.time : 0;
    sum_path += res.path;
    max_speed = std::max(max_speed, speed);
    std::cout << "trial " << trial << " distance_m " << res.distance << " time_s " << res.time << " speed_mps "
              << speed << " yaw_deg " << res.yaw * 180 / std::numbers::pi << " lateral_m " << res.lateral
              << " turned_deg " << res.turned * 180 / std::numbers::pi << " path_m " << res.path << " fell " << res.fell
              << "\n";
  }
  std::cout << "summary physics " << physics << " trials " << trials << " falls " << falls << " mean_speed_mps "
            << sum_speed / trials << " min_speed_mps " << min_speed << " max_speed_mps " << max_speed << " mean_turn_rate_dps "
            << sum_turn_rate / trials * 180 / std::numbers::pi << " mean_path_m " << sum_path / trials << "\n";
  return 0;
}
