#include "gaitswarm/fitness/config.hpp"

#include <cmath>
#include <numbers>

namespace gaitswarm::fitness {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void read_deg(ConfigReader& r, std::string_view key, double& rad, double lo_deg, double hi_deg) {
  double deg = rad / kDeg;
  r.read(key, deg, lo_deg, hi_deg);
  rad = deg * kDeg;
}

void read_zmp(ConfigReader r, ZmpParams& z) {
  r.read("weight", z.weight, 0.0, 100.0);
  r.read("edge_weight", z.edge_weight, 0.0, 100.0);
  r.read("min_margin", z.min_margin, 0.0, 0.05);
  r.read("min_force", z.min_force, 0.0, 50.0);
  r.finish();
}

void read_shake(ConfigReader r, ShakeParams& s) {
  r.read("threshold", s.threshold, 0.0, 0.2);
  r.read("penalty", s.penalty, 0.0, 100.0);
  r.finish();
}

void read_fall(ConfigReader r, FallParams& f) {
  read_deg(r, "max_tilt_deg", f.max_tilt, 10.0, 90.0);
  r.read("tilt_hold_cycles", f.tilt_hold_cycles, 1, 100);
  r.read("min_torso_height", f.min_torso_height, 0.0, 0.4);
  r.read("head_above_torso", f.head_above_torso, 0.0, 0.3);
  r.read("penalty", f.penalty, 0.0, 1000.0);
  r.read("stop_on_fall", f.stop_on_fall);
  r.finish();
}

void read_f2(ConfigReader r, FitnessConfig& c) {
  if (r.has("targets")) {
    auto list = r.children("targets");
    if (list.empty()) r.fail("targets", "needs at least one target");
    c.targets.clear();
    for (auto& t : list) {
      Eigen::Vector2d v{0, 0};
      t.require("x", v.x(), -30.0, 30.0);
      t.require("y", v.y(), -20.0, 20.0);
      t.finish();
      c.targets.push_back(v);
    }
  }
  TargetParams& p = c.target;
  r.read("arrival_radius", p.arrival_radius, 0.05, 5.0);
  r.read("time_limit", p.time_limit, 1.0, 600.0);
  r.read("punish", p.punish, 0.0, 1000.0);
  r.read("reward", p.reward, 0.0, 1000.0);
  r.read("time_reward", p.time_reward, 0.0, 1000.0);
  r.read("distance_weight", p.distance_weight, 0.0, 100.0);
  r.finish();
}

void read_steering(ConfigReader r, SteeringParams& s) {
  r.read("forward_speed", s.forward_speed, 0.0, 5.0);
  r.read("turn_gain", s.turn_gain, 0.0, 20.0);
  r.read("max_turn_rate", s.max_turn_rate, 0.0, 10.0);
  r.read("side_gain", s.side_gain, 0.0, 20.0);
  r.read("max_side_speed", s.max_side_speed, 0.0, 2.0);
  read_deg(r, "slow_angle_deg", s.slow_angle, 1.0, 180.0);
  r.read("slow_radius", s.slow_radius, 0.0, 5.0);
  r.read("arrive_radius", s.arrive_radius, 0.01, 5.0);
  r.finish();
}

void read_episode(ConfigReader r, EpisodeParams& e) {
  {
    ConfigReader s = r.child("start");
    s.read("x", e.start.x(), -15.0, 15.0);
    s.read("y", e.start.y(), -10.0, 10.0);
    read_deg(s, "heading_deg", e.start.z(), -180.0, 180.0);
    s.finish();
  }
  r.read("jitter_xy", e.jitter_xy, 0.0, 1.0);
  read_deg(r, "jitter_yaw_deg", e.jitter_yaw, 0.0, 45.0);
  r.read("duration", e.duration, 0.5, 600.0);
  r.read("stop_hold", e.stop_hold, 0.0, 60.0);
  if (e.stop_hold >= e.duration) r.fail("stop_hold", "must be shorter than duration (the walk before the stop)");
  r.read("settle_time", e.settle_time, 0.0, 10.0);
  r.read("prepose_time", e.prepose_time, 0.0, 5.0);
  r.read("trials", e.trials, 1, 100);
  r.read("reset_attempts", e.reset_attempts, 1, 10);
  r.read("reset_tolerance_xy", e.reset_tolerance_xy, 0.001, 1.0);
  read_deg(r, "reset_tolerance_yaw_deg", e.reset_tolerance_yaw, 0.1, 45.0);
  read_deg(r, "still_gyro_deg_s", e.still_gyro, 0.1, 180.0);
  read_deg(r, "max_standing_tilt_deg", e.max_standing_tilt, 1.0, 45.0);
  r.read("wake_velocity", e.wake_velocity, 0.001, 1.0);
  r.read("drop_height", e.drop_height, 0.0, 0.1);
  {
    ConfigReader b = r.child("ball_park");
    b.read("x", e.ball_park.x(), -15.0, 15.0);
    b.read("y", e.ball_park.y(), -10.0, 10.0);
    b.read("z", e.ball_park.z(), 0.0, 5.0);
    b.finish();
  }
  r.read("frame_timeout", e.frame_timeout, 0.1, 120.0);
  r.read("tilt_gain", e.tilt_gain, 0.0, 1.0);
  r.read("tilt_acc_tolerance", e.tilt_acc_tolerance, 0.1, 9.81);
  r.finish();
}

}  // namespace

FitnessConfig read_fitness_config(ConfigReader& r) {
  FitnessConfig c;
  std::string fn = "F1";
  r.read("function", fn, {"F1", "F2"});
  c.function = fn == "F2" ? FitnessFunction::F2 : FitnessFunction::F1;
  {
    ConfigReader f1 = r.child("f1");
    f1.read("distance_weight", c.distance_weight, 0.0, 100.0);
    std::string mode = c.distance_mode == DistanceMode::Forward ? "forward" : "norm";
    f1.read("distance_mode", mode, {"norm", "forward"});
    c.distance_mode = mode == "forward" ? DistanceMode::Forward : DistanceMode::Norm;
    f1.finish();
  }
  read_zmp(r.child("zmp"), c.zmp);
  read_shake(r.child("shake"), c.shake);
  read_fall(r.child("fall"), c.fall);
  read_f2(r.child("f2"), c);
  read_steering(r.child("steering"), c.steering);
  read_episode(r.child("episode"), c.episode);
  r.finish();
  return c;
}

FitnessConfig load_fitness_config(const std::filesystem::path& file) {
  ConfigReader r = ConfigReader::from_file(file);
  return read_fitness_config(r);
}

nlohmann::json to_json(const FitnessConfig& c) {
  using nlohmann::json;
  const auto deg = [](double rad) { return rad / kDeg; };
  json targets = json::array();
  for (const auto& t : c.targets) targets.push_back({{"x", t.x()}, {"y", t.y()}});
  const auto& e = c.episode;
  json j{
      {"function", c.function == FitnessFunction::F2 ? "F2" : "F1"},
      {"f1",
       {{"distance_weight", c.distance_weight},
        {"distance_mode", c.distance_mode == DistanceMode::Forward ? "forward" : "norm"}}},
      {"zmp",
       {{"weight", c.zmp.weight}, {"edge_weight", c.zmp.edge_weight}, {"min_margin", c.zmp.min_margin},
        {"min_force", c.zmp.min_force}}},
      {"shake", {{"threshold", c.shake.threshold}, {"penalty", c.shake.penalty}}},
      {"fall",
       {{"max_tilt_deg", deg(c.fall.max_tilt)}, {"tilt_hold_cycles", c.fall.tilt_hold_cycles},
        {"min_torso_height", c.fall.min_torso_height}, {"head_above_torso", c.fall.head_above_torso},
        {"penalty", c.fall.penalty}, {"stop_on_fall", c.fall.stop_on_fall}}},
      {"f2",
       {{"targets", targets}, {"arrival_radius", c.target.arrival_radius}, {"time_limit", c.target.time_limit},
        {"punish", c.target.punish}, {"reward", c.target.reward}, {"time_reward", c.target.time_reward},
        {"distance_weight", c.target.distance_weight}}},
      {"steering",
       {{"forward_speed", c.steering.forward_speed}, {"turn_gain", c.steering.turn_gain},
        {"max_turn_rate", c.steering.max_turn_rate}, {"side_gain", c.steering.side_gain},
        {"max_side_speed", c.steering.max_side_speed}, {"slow_angle_deg", deg(c.steering.slow_angle)},
        {"slow_radius", c.steering.slow_radius}, {"arrive_radius", c.steering.arrive_radius}}},
      {"episode",
       {{"start", {{"x", e.start.x()}, {"y", e.start.y()}, {"heading_deg", deg(e.start.z())}}},
        {"jitter_xy", e.jitter_xy},
        {"jitter_yaw_deg", deg(e.jitter_yaw)},
        {"duration", e.duration},
        {"settle_time", e.settle_time},
        {"prepose_time", e.prepose_time},
        {"trials", e.trials},
        {"reset_attempts", e.reset_attempts},
        {"reset_tolerance_xy", e.reset_tolerance_xy},
        {"reset_tolerance_yaw_deg", deg(e.reset_tolerance_yaw)},
        {"still_gyro_deg_s", deg(e.still_gyro)},
        {"max_standing_tilt_deg", deg(e.max_standing_tilt)},
        {"wake_velocity", e.wake_velocity},
        {"drop_height", e.drop_height},
        {"ball_park", {{"x", e.ball_park.x()}, {"y", e.ball_park.y()}, {"z", e.ball_park.z()}}},
        {"frame_timeout", e.frame_timeout},
        {"tilt_gain", e.tilt_gain},
        {"tilt_acc_tolerance", e.tilt_acc_tolerance}}},
  };
  if (e.stop_hold > 0) j["episode"]["stop_hold"] = e.stop_hold;
  return j;
}

}  // namespace gaitswarm::fitness
