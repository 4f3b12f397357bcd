// `gaitswarm walk` (walk.hpp): one NAO over TCP, the walk engine in the loop, the fall rule of
// the fitness episodes, the result line and JSON, optionally the walk telemetry.
#include "gaitswarm/experiment/walk.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "gaitswarm/experiment/own_simulator.hpp"
#include "gaitswarm/experiment/walk_telemetry.hpp"
#include "gaitswarm/fitness/config.hpp"
#include "gaitswarm/fitness/fall.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/simspark/connection.hpp"
#include "gaitswarm/simspark/server_check.hpp"
#include "gaitswarm/walk_engine/clock.hpp"
#include "gaitswarm/walk_engine/navigation.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/perception_adapter.hpp"
#include "gaitswarm/walk_engine/walk_engine.hpp"

namespace gaitswarm::experiment {

namespace {

namespace we = walk_engine;

struct WalkResult {
  double distance = 0, time = 0;  ///< walked when the stop was requested, m and s
  double final_distance = 0;      ///< at the end, after the stop, m
  bool fell = false, absolute = false;
  bool stood = false;  ///< came to a stand and held it for kStandHold without falling
};

/// After the stop request: the longest stop the walk waits for, and how long the robot must then
/// stand (a gait that falls just after its last step has not stopped).
constexpr double kStopWait = 8.0, kStandHold = 1.0;  // s

std::error_code send_velocities(simspark::Connection& c, const we::JointArray& v, int type) {
  std::vector<simspark::AgentCommand> cmds;
  const int n = nao::robot_type(type).joint_count();
  for (int i = 0; i < n; ++i)
    cmds.emplace_back(simspark::JointVelocityCommand{static_cast<nao::Joint>(i), v[static_cast<std::size_t>(i)]});
  return c.send(cmds);
}

/// The walk of --params over its base (--table's rows), the robot type of --type if given.
we::WalkParameters walk_parameters(const WalkOptions& o) {
  const auto dir = we::find_config_dir();
  const auto table = we::load_parameter_table(o.table.empty() ? dir / "walk/parameters.json" : std::filesystem::path(o.table));
  const auto defaults = we::load_walk_parameters(dir / "walk/default.json", table);
  we::WalkParameters params = o.params.empty() ? defaults : fitness::load_gait_file(o.params, table);
  if (o.type >= 0) params.robot_type = o.type;
  return params;
}

/// Where the walk goes: the host's ports, or those of `own` (started here without a host).
std::pair<simspark::ConnectionOptions, simspark::TrainerOptions> endpoints(const WalkOptions& o, const we::WalkParameters& params,
                                                                         std::unique_ptr<OwnSimulator>& own) {
  simspark::ConnectionOptions co;
  simspark::TrainerOptions to;
  co.port = static_cast<std::uint16_t>(o.port);
  to.port = static_cast<std::uint16_t>(o.monitor_port);
  if (o.host.empty()) {
    own = std::make_unique<OwnSimulator>(o.physics);
    co.port = static_cast<std::uint16_t>(own->agent_port());
    to.port = static_cast<std::uint16_t>(own->monitor_port());
  } else {
    co.host = to.host = o.host;
  }
  co.robot_type = params.robot_type;
  co.beam = simspark::BeamCommand{o.start_x, o.start_y, o.start_yaw_deg * std::numbers::pi / 180};
  return {co, to};
}

/// Connects and checks the server. A server without ground truth would let the robot walk for
/// the whole time limit and report 0 m; one without sync mode drops cycles under load. Both stop
/// here with the fix. False (the reason on stderr) if the walk cannot start.
bool open_walk(simspark::Connection& conn) {
  if (auto ec = conn.connect()) {
    std::cerr << "gaitswarm walk: connect: " << conn.last_error() << " (" << ec.message() << ")\n";
    return false;
  }
  simspark::ServerCheckResult check;
  if (auto ec = simspark::check_training_server(conn, check)) {
    std::cerr << "gaitswarm walk: " << (check.problem.empty() ? conn.last_error() + " (" + ec.message() + ")" : check.problem)
              << "\n";
    return false;
  }
  return true;
}

/// The result line on stdout and, with --json, the result file.
void report_walk(const WalkOptions& o, const WalkResult& res, double settle) {
  const double speed = res.time > 0 ? res.distance / res.time : 0;
  std::cout << "distance_m " << res.distance << " time_s " << res.time << " speed_mps " << speed << " fell "
            << (res.fell ? "yes" : "no") << " stopped_standing " << (res.stood ? "yes" : "no") << " final_distance_m "
            << res.final_distance << (res.absolute ? "" : " (no mypos from the server: distance unknown)") << "\n";
  if (!o.json.empty()) {
    const nlohmann::json j = {{"distance_m", res.distance}, {"time_s", res.time}, {"speed_mps", speed}, {"fell", res.fell},
                              {"stopped_standing", res.stood}, {"final_distance_m", res.final_distance},
                              {"settle_s", settle},
                              {"physics", o.host.empty() ? o.physics : "external " + o.host + ":" + std::to_string(o.port)}};
    std::ofstream(o.json) << j.dump(2) << "\n";
  }
}

}  // namespace

int run_walk(const WalkOptions& o) {
  const we::WalkParameters params = walk_parameters(o);
  std::unique_ptr<OwnSimulator> own;
  const auto [co, to] = endpoints(o, params, own);
  simspark::Connection conn(co);
  if (!open_walk(conn)) return 1;
  // PlayOn so the robot may cross the halfway line (BeforeKickOff sends it back). Sent when the
  // walk starts, not now: the beam just sent is realised after the next frame, and a PlayOn that
  // the server realises first voids it (no beams in PlayOn), so the robot would start wherever
  // init put it, depending on timing.
  simspark::TrainerConnection trainer(to);
  const bool have_trainer = !trainer.connect();
  if (!have_trainer)
    std::cerr << "gaitswarm walk: no monitor port (" << trainer.last_error() << "); staying in the current play mode\n";

  std::unique_ptr<WalkTelemetryWriter> telemetry;
  if (!o.telemetry.empty()) telemetry = std::make_unique<WalkTelemetryWriter>(o.telemetry);
  we::WalkEngine engine(params);
  we::HeadingEstimator heading;
  we::SyncClock clock;
  we::SensorData sensors;
  simspark::Perception frame;
  WalkResult res;
  std::optional<Eigen::Vector2d> start_pos, last_pos;
  double start_time = -1, start_yaw = 0, stop_at = -1, stand_at = -1;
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
      res.final_distance = (*last_pos - *start_pos).norm();
      if (stop_at < 0) res.distance = res.final_distance;
      res.absolute = true;
    }
    tilt.update(sensors.gyro, sensors.acc, 0.02);  // one 20 ms cycle per frame
    const std::optional<double> head_z =
        frame.see && frame.see->mypos ? std::optional<double>(frame.see->mypos->z()) : std::nullopt;
    if (fall.update(t, tilt.tilt(), head_z)) res.fell = true;
    if (stop_at < 0 && (res.fell || res.distance >= o.distance || res.time >= o.time)) stop_at = t;
    if (stop_at >= 0 && stand_at < 0 && engine.phase() == we::WalkPhase::Standing) stand_at = t;
    if (stand_at >= 0 && !res.fell && t >= stand_at + kStandHold) res.stood = true;
    if (stop_at >= 0 && (res.fell || res.stood || t > stop_at + kStopWait + kStandHold)) break;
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
  report_walk(o, res, settle);
  return res.fell ? 4 : 0;
}

}  // namespace gaitswarm::experiment
