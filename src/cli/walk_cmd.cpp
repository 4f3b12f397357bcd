// `gaitswarm walk`: one NAO walks with a parameter file against a simulator over TCP (a real
// rcssserver3d or `gaitswarm sim`), and reports distance, time, speed and falls.
//
// Without --host it starts its own `gaitswarm sim --training` on free ports (this executable,
// subcommand sim) and stops it at the end. Without --params it walks configs/walk/default.json,
// found by walk_engine::find_config_dir() (GAITSWARM_CONFIG_DIR, ./configs, the executable's
// directory and its parents, <prefix>/share/gaitswarm/configs).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cli/commands.hpp"
#include "gaitswarm/experiment/own_simulator.hpp"
#include "gaitswarm/experiment/walk_telemetry.hpp"
#include "gaitswarm/simspark/connection.hpp"
#include "gaitswarm/simspark/server_check.hpp"
#include "gaitswarm/walk_engine/navigation.hpp"
#include "gaitswarm/fitness/config.hpp"
#include "gaitswarm/fitness/fall.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/perception_adapter.hpp"
#include "gaitswarm/walk_engine/walk_engine.hpp"


namespace gaitswarm::cli {
namespace {

namespace we = walk_engine;

struct WalkOptions {
  std::string params, table;
  double forward = 1.0, side = 0, turn = 0;
  double distance = 5.0, time = 120.0;
  std::string host;
  int port = 3100, monitor_port = 3200, type = -1;
  double start_x = -8.0, start_y = 0.0, start_yaw_deg = 0.0;
  std::string json;
  std::string physics = "exact";
  std::string telemetry;
};

struct WalkResult {
  double distance = 0, time = 0;
  bool fell = false, absolute = false;
};

std::error_code send_velocities(simspark::Connection& c, const we::JointArray& v, int type) {
  std::vector<simspark::AgentCommand> cmds;
  const int n = nao::robot_type(type).joint_count();
  for (int i = 0; i < n; ++i)
    cmds.emplace_back(simspark::JointVelocityCommand{static_cast<nao::Joint>(i), v[static_cast<std::size_t>(i)]});
  return c.send(cmds);
}

int run_walk(const WalkOptions& o) {
  const auto dir = we::find_config_dir();
  const auto table = we::load_parameter_table(o.table.empty() ? dir / "walk/parameters.json" : std::filesystem::path(o.table));
  const auto defaults = we::load_walk_parameters(dir / "walk/default.json", table);
  we::WalkParameters params = o.params.empty() ? defaults : fitness::load_gait_file(o.params, table);
  if (o.type >= 0) params.robot_type = o.type;

  std::unique_ptr<experiment::OwnSimulator> own;
  simspark::ConnectionOptions co;
  simspark::TrainerOptions to;
  co.port = static_cast<std::uint16_t>(o.port);
  to.port = static_cast<std::uint16_t>(o.monitor_port);
  if (o.host.empty()) {
    own = std::make_unique<experiment::OwnSimulator>(o.physics);
    co.port = static_cast<std::uint16_t>(own->agent_port());
    to.port = static_cast<std::uint16_t>(own->monitor_port());
  } else {
    co.host = to.host = o.host;
  }
  co.robot_type = params.robot_type;
  co.beam = simspark::BeamCommand{o.start_x, o.start_y, o.start_yaw_deg * std::numbers::pi / 180};
  simspark::Connection conn(co);
  if (auto ec = conn.connect()) {
    std::cerr << "gaitswarm walk: connect: " << conn.last_error() << " (" << ec.message() << ")\n";
    return 1;
  }
  // A server without ground truth would let the robot walk for the whole time limit and report
  // 0 m; one without sync mode drops cycles under load. Both stop here with the fix.
  simspark::ServerCheckResult check;
  if (auto ec = simspark::check_training_server(conn, check)) {
    std::cerr << "gaitswarm walk: " << (check.problem.empty() ? conn.last_error() + " (" + ec.message() + ")" : check.problem)
              << "\n";
    return 1;
  }
  // PlayOn so the robot may cross the halfway line (BeforeKickOff sends it back). Sent when the
  // walk starts, not now: the beam just sent is realised after the next frame, and a PlayOn that
  // the server realises first voids it (no beams in PlayOn), so the robot would start wherever
  // init put it, depending on timing.
  simspark::TrainerConnection trainer(to);
  const bool have_trainer = !trainer.connect();
  if (!have_trainer)
    std::cerr << "gaitswarm walk: no monitor port (" << trainer.last_error() << "); staying in the current play mode\n";

  std::unique_ptr<experiment::WalkTelemetryWriter> telemetry;
  if (!o.telemetry.empty()) telemetry = std::make_unique<experiment::WalkTelemetryWriter>(o.telemetry);
  we::WalkEngine engine(params);
  we::HeadingEstimator heading;
  we::SyncClock clock;
  we::SensorData sensors;
  simspark::Perception frame;
  WalkResult res;
  std::optional<Eigen::Vector2d> start_pos, last_pos;
  double start_time = -1, start_yaw = 0, stop_at = -1;
  // The fall rule of the fitness episodes (configs/fitness/f1.json "fall"), so that `walk` and
  // `eval` agree about a fall.
  const auto fc = fitness::load_fitness_config(we::find_config_dir() / "fitness/f1.json");
  fitness::TiltEstimator tilt(fc.episode.tilt_gain, fc.episode.tilt_acc_tolerance);
  fitness::FallDetector fall(fc.fall);
  const bool straight = o.side == 0 && o.turn == 0;
  // Standing after the beam until the robot is still (the beam drops it and it rocks for a while;
  // a walk started from that swing depends on when exactly it started): at least settle_min,
  // then kStillFrames frames with the gyro below still_gyro, at most settle_max.
  const double settle_min = 0.5, settle_max = 3.0, still_gyro = 0.0873;  // s, s, rad/s (5 deg/s)
  constexpr int kStillFrames = 5;
  int still = 0;
  double settle = -1;  // s after the first frame at which the walk started
  for (int k = 0;; ++k) {
    if (auto ec = conn.receive(frame)) {
      std::cerr << "gaitswarm walk: receive: " << conn.last_error() << " (" << ec.message() << ")\n";
      return 1;
    }
    sensors = we::to_sensor_data(frame, k == 0 ? nullptr : &sensors);
    sensors.time = clock.tick();  // frames, not the server's float clock (walk_engine/clock.hpp)
    const double yaw = heading.update(sensors.time, sensors.gyro.z(), sensors.torso_yaw);
    if (sensors.torso_position) last_pos = sensors.torso_position->head<2>();
    if (k == 0) start_time = sensors.time;
    const double t = we::elapsed_time(start_time, sensors.time);
    we::WalkRequest req;
    still = sensors.gyro.norm() < still_gyro ? still + 1 : 0;
    if (settle < 0 && t >= settle_min && (still >= kStillFrames || t >= settle_max)) {
      settle = t;
      if (have_trainer) {
        const simspark::TrainerCommand play = simspark::PlayModeCommand{simspark::PlayMode::PlayOn};
        (void)trainer.send(std::span(&play, 1));
      }
      if (still < kStillFrames)
        std::cerr << "gaitswarm walk: the robot was not still after " << settle_max << " s; walking anyway\n";
    }
    if (settle >= 0 && stop_at < 0) {
      if (!start_pos && last_pos) start_pos = last_pos;
      if (res.time == 0 && k > 0) start_yaw = yaw;
      res.time = we::elapsed_time(settle, t);
      req = {o.forward, o.side, o.turn};
      if (straight && o.forward > 0) {
        // Heading control: follow the start line when the pose is sensed, else hold the heading.
        if (start_pos && last_pos)
          req = we::follow_line({last_pos->x(), last_pos->y(), yaw}, {start_pos->x(), start_pos->y(), start_yaw}, o.forward);
        else
          req.turn = std::clamp(2.0 * we::wrap_angle(start_yaw - yaw), -1.0, 1.0);
      }
    }
    if (start_pos && last_pos) {
      res.distance = (*last_pos - *start_pos).norm();
      res.absolute = true;
    }
    tilt.update(sensors.gyro, sensors.acc, 0.02);  // one 20 ms cycle per frame
    const std::optional<double> head_z =
        frame.see && frame.see->mypos ? std::optional<double>(frame.see->mypos->z()) : std::nullopt;
    if (fall.update(t, tilt.tilt(), head_z)) res.fell = true;
    if (stop_at < 0 && (res.fell || res.distance >= o.distance || res.time >= o.time)) stop_at = t;
    if (stop_at >= 0 && (res.fell || engine.phase() == we::WalkPhase::Standing || t > stop_at + 3.0)) break;
    const auto out = engine.update(sensors, req);
    if (telemetry) {
      // The engine's plan frame is its stance at the first cycle; the robot stands still until
      // the walk starts, so the pose sensed then anchors the plan frame on the field.
      if (start_pos && heading.absolute()) telemetry->anchor(*start_pos, start_yaw);
      telemetry->row(we::elapsed_time(settle, t), out.telemetry, last_pos);
    }
    if (auto ec = send_velocities(conn, out.velocity, params.robot_type)) {
      std::cerr << "gaitswarm walk: send: " << ec.message() << "\n";
      return 1;
    }
  }
  conn.disconnect();
  const double speed = res.time > 0 ? res.distance / res.time : 0;
  std::cout << "distance_m " << res.distance << " time_s " << res.time << " speed_mps " << speed << " fell "
            << (res.fell ? "yes" : "no") << (res.absolute ? "" : " (no mypos from the server: distance unknown)") << "\n";
  if (!o.json.empty()) {
    const nlohmann::json j = {{"distance_m", res.distance}, {"time_s", res.time}, {"speed_mps", speed}, {"fell", res.fell},
                              {"settle_s", settle},
                              {"physics", o.host.empty() ? o.physics : "external " + o.host + ":" + std::to_string(o.port)}};
    std::ofstream(o.json) << j.dump(2) << "\n";
  }
  return res.fell ? 4 : 0;
}

}  // namespace

void add_walk(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<WalkOptions>();
  auto* sub = app.add_subcommand("walk", "walk one NAO with a parameter file against a simulator over TCP");
  add_params_option(sub, o->params);
  sub->add_option("--table", o->table, "parameter table (default configs/walk/parameters.json)");
  sub->add_option("--forward", o->forward, "forward speed request, m/s (clamped to step_length per step)")->capture_default_str();
  sub->add_option("--side", o->side, "sideways speed request, m/s, + = left")->capture_default_str();
  sub->add_option("--turn", o->turn, "turn rate request, rad/s, + = left")->capture_default_str();
  sub->add_option("--distance", o->distance, "stop after this distance, m")->capture_default_str();
  sub->add_option("--time", o->time, "stop after this walking time, s")->capture_default_str();
  sub->add_option("--host", o->host, "simulator host (default: start an own `gaitswarm sim --training`)");
  sub->add_option("--port", o->port, "agent port")->capture_default_str();
  sub->add_option("--monitor-port", o->monitor_port, "monitor/trainer port")->capture_default_str();
  sub->add_option("--type", o->type, "robot type 0..4 (default: the parameter file's)")->check(CLI::Range(-1, 4));
  sub->add_option("--start-x", o->start_x, "beam x, m (team frame)")->capture_default_str();
  sub->add_option("--start-y", o->start_y, "beam y, m")->capture_default_str();
  sub->add_option("--start-yaw", o->start_yaw_deg, "beam heading, deg (0 = toward the opponent goal)")->capture_default_str();
  sub->add_option("--json", o->json, "write {distance_m, time_s, speed_mps, fell, settle_s (standing before the walk)} here");
  sub->add_option("--physics", o->physics, "physics of the own simulator (without --host): exact (as rcssserver3d) or fast (screening only, "
                  "flatters gaits: docs/simulator.md)")
      ->check(CLI::IsMember({"exact", "fast"}))
      ->capture_default_str();
  sub->add_option("--telemetry", o->telemetry,
                  "write planned/measured COM, ZMP, swing foot and torso path per cycle (walk_telemetry.csv "
                  "of gaitswarm report, docs/report.md)");
  sub->callback([o, &exit_code] { exit_code = run_walk(*o); });
}

}  // namespace gaitswarm::cli
