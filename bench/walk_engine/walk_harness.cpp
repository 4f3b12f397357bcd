// Walk harness: runs the walk engine in-process against the embedded simulator's World with the
// server's timing (the reply to frame k is applied before the step producing frame k+2), and
// reports distance, speed and falls per trial. Optional CSV telemetry for the plots of
// docs/walk_engine.md.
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
#include <deque>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gaitswarm/sim/world.hpp"
#include "gaitswarm/walk_engine/navigation.hpp"
#include "gaitswarm/walk_engine/walk_engine.hpp"

namespace we = gaitswarm::walk_engine;
namespace sim = gaitswarm::sim;
namespace nao = gaitswarm::nao;

namespace {

we::SensorData to_sensors(const sim::RobotSense& r, double time) {
  we::SensorData s;
  s.time = time;
  s.joints = r.joint_angle;
  s.gyro = r.gyro;
  s.acc = r.acc;
  auto foot = [&](sim::Foot f) {
    const auto& ff = r.feet[static_cast<std::size_t>(f)];
    return we::FootSensor{ff.touching, ff.centre, ff.force};
  };
  s.left_foot = foot(sim::Foot::Left);
  s.right_foot = foot(sim::Foot::Right);
  s.left_toe = foot(sim::Foot::LeftToe);
  s.right_toe = foot(sim::Foot::RightToe);
  s.torso_position = r.torso.translation();
  const Eigen::Vector3d fwd = r.torso.linear() * Eigen::Vector3d::UnitY();
  s.torso_yaw = std::atan2(fwd.y(), fwd.x());
  return s;
}

struct Segment {
  char kind;     // 'f' forward, 's' side, 't' turn (--turn), 'r' turn the other way (-turn), 'w' wait
  double value;  // seconds
};

std::vector<Segment> parse_path(const std::string& text) {
  std::vector<Segment> out;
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

struct Result {
  double distance = 0, time = 0, yaw = 0, lateral = 0;
  double turned = 0;  ///< torso yaw change since the walk start, unwrapped, rad
  double path = 0;    ///< length of the torso path sampled every 0.2 s, m
  bool fell = false;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"walk engine against the embedded simulator"};
  std::string params_file = "configs/walk/default.json", table_file = "configs/walk/parameters.json";
  std::string csv, path_text;
  int trials = 1;
  unsigned seed = 1;
  double distance = 15, max_time = 60, forward = 1.0, side = 0, turn = 0, noise_xy = 0.05, noise_yaw = 0.17;
  app.add_option("--params", params_file);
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
  CLI11_PARSE(app, argc, argv);

  const auto table = we::load_parameter_table(table_file);
  const auto params = we::load_walk_parameters(params_file, table);
  const auto path = path_text.empty() ? std::vector<Segment>{} : parse_path(path_text);
  const auto waypoints = waypoints_text.empty() ? std::vector<we::Waypoint>{} : parse_waypoints(waypoints_text);
  const bool steer = !no_steer && path.empty() && waypoints.empty() && side == 0 && turn == 0;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    out << "t phase support step com_x com_y zmp_x zmp_y cop_x cop_y swing_x swing_z torso_x torso_y torso_z "
           "lf_x lf_y rf_x rf_y comm_x comm_y lfm_x lfm_y rfm_x rfm_y yaw_est yaw_true saturated lfm_z rfm_z\n";
  }
  int falls = 0;
  double sum_speed = 0, min_speed = 1e9, max_speed = 0, sum_turn_rate = 0, sum_path = 0;
  for (int trial = 0; trial < trials; ++trial) {
    sim::WorldParams wp;
    wp.physics = physics == "fast" ? sim::PhysicsMode::Fast : sim::PhysicsMode::Exact;
    sim::World world(wp);
    const int id = world.add_robot(params.robot_type);
    const Eigen::Vector3d start(-10 + noise_xy * u(rng), noise_xy * u(rng), 0.40);
    world.place_robot(id, start, -std::numbers::pi / 2 + noise_yaw * u(rng));
    we::WalkEngine engine(params);
    std::deque<we::JointArray> pending;  // replies waiting to be applied (server delay)
    Result res;
    double walk_start = -1;
    Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p_last = Eigen::Vector3d::Zero();
    we::HeadingEstimator heading;
    we::WaypointFollower follower(waypoints);
    double yaw_est = 0, yaw_true = 0;
    std::array<double, nao::kJointCount> q_min, q_max, near_stop{};
    q_min.fill(1e9);
    q_max.fill(-1e9);
    int walking_cycles = 0;
    const double settle = 1.0;
    for (int k = 0;; ++k) {
      if (pending.size() == 2) {
        const auto& v = pending.front();
        for (const auto& ji : nao::joints()) world.set_joint_velocity(id, ji.joint, v[static_cast<std::size_t>(nao::index(ji.joint))]);
        pending.pop_front();
      }
      world.step();
      const auto sense = world.sense(id);
      const double t = world.time();
      auto sensors = to_sensors(sense, t);
      yaw_true = *sensors.torso_yaw;
      yaw_est = heading.update(t, sense.gyro.z(), absolute_yaw || k == 0 ? sensors.torso_yaw : std::nullopt);
      const we::Pose2 pose{sense.torso.translation().x(), sense.torso.translation().y(), yaw_est};
      we::WalkRequest req;
      if (t >= settle) {
        if (walk_start < 0) {
          walk_start = t;
          p0 = sense.torso.translation();
          p_last = p0;
        }
        if (!waypoints.empty()) {
          req = follower.update(we::Pose2{pose.x - p0.x(), pose.y - p0.y(), pose.yaw});
        } else if (steer) {
          req = we::follow_line(pose, we::Pose2{p0.x(), p0.y(), 0}, forward);
        } else if (path.empty()) {
          req = {forward, side, turn};
        } else {
          double acc = walk_start;
          req = {};
          for (const auto& s : path) {
            if (t < acc + s.value) {
              if (s.kind == 'f') req = {forward, 0, 0};
              if (s.kind == 's') req = {0, side, 0};
              if (s.kind == 't') req = {0, 0, turn};
              if (s.kind == 'r') req = {0, 0, -turn};
              break;
            }
            acc += s.value;
          }
        }
      }
      const auto o = engine.update(sensors, req);
      pending.push_back(o.velocity);
      int saturated = 0;  // bit mask (nao::Joint index) of joints commanded at their max speed
      for (const auto& ji : nao::joints()) {
        const auto i = static_cast<std::size_t>(nao::index(ji.joint));
        if (std::abs(o.velocity[i]) >= nao::robot_type(params.robot_type).max_speed(ji.joint) - 1e-9) saturated |= 1 << i;
      }
      const Eigen::Vector3d p = sense.torso.translation();
      if (out.is_open() && trial == 0) {
        const auto& tl = o.telemetry;
        out << t << ' ' << static_cast<int>(tl.phase) << ' ' << static_cast<int>(tl.support) << ' ' << tl.step << ' '
            << tl.com_planned.x() << ' ' << tl.com_planned.y() << ' ' << tl.zmp_planned.x() << ' '
            << tl.zmp_planned.y() << ' ' << (tl.cop_measured ? tl.cop_measured->x() : NAN) << ' '
            << (tl.cop_measured ? tl.cop_measured->y() : NAN) << ' ' << tl.swing_x << ' ' << tl.swing_z << ' '
            << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << tl.left_foot.x << ' ' << tl.left_foot.y << ' '
            << tl.right_foot.x << ' ' << tl.right_foot.y << ' ' << (tl.com_measured ? tl.com_measured->x() : NAN)
            << ' ' << (tl.com_measured ? tl.com_measured->y() : NAN) << ' ' << tl.left_measured.x << ' '
            << tl.left_measured.y << ' ' << tl.right_measured.x << ' ' << tl.right_measured.y << ' ' << yaw_est << ' '
            << yaw_true << ' ' << saturated << ' ' << tl.left_measured_z << ' ' << tl.right_measured_z << '\n';
      }
      if (p.z() < 0.25) {
        res.fell = true;
      }
      if (walk_start >= 0) {
        res.time = t - walk_start;
        res.distance = (p - p0).head<2>().norm();
        res.lateral = p.y() - p0.y();
        const Eigen::Vector3d fwd = sense.torso.linear() * Eigen::Vector3d::UnitY();
        const double yaw_now = std::atan2(fwd.y(), fwd.x());
        if (res.time > 0) res.turned += std::remainder(yaw_now - res.yaw, 2 * std::numbers::pi);
        res.yaw = yaw_now;
        if (k % 10 == 0) {
          res.path += (p - p_last).head<2>().norm();
          p_last = p;
        }
      }
      if (joint_ranges && trial == 0 && walk_start >= 0) {
        ++walking_cycles;
        for (const auto& ji : nao::joints()) {
          const auto i = static_cast<std::size_t>(nao::index(ji.joint));
          const double q = sense.joint_angle[i] * 180 / std::numbers::pi;
          q_min[i] = std::min(q_min[i], q);
          q_max[i] = std::max(q_max[i], q);
          if (q < ji.min_deg + 1 || q > ji.max_deg - 1) near_stop[i] += 1;
        }
      }
      const bool finished = !waypoints.empty() && follower.done() && engine.phase() == we::WalkPhase::Standing;
      if (res.fell || res.distance >= distance || res.time >= max_time || (finished && res.time > 1.0)) break;
    }
    if (joint_ranges && trial == 0) {
      for (const auto& ji : nao::joints()) {
        const auto i = static_cast<std::size_t>(nao::index(ji.joint));
        if (ji.joint < nao::Joint::LHipYawPitch || ji.joint > nao::Joint::RAnkleRoll) continue;
        std::cout << "joint " << ji.perceptor << " range_deg " << q_min[i] << " .. " << q_max[i] << " stops "
                  << ji.min_deg << " .. " << ji.max_deg << " near_stop_fraction "
                  << near_stop[i] / std::max(1, walking_cycles) << "\n";
      }
    }
    falls += res.fell ? 1 : 0;
    const double speed = res.time > 0 ? res.distance / res.time : 0;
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
