#include "gaitswarm/fitness/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "fitness/episode_detail.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/fitness/fall.hpp"
#include "gaitswarm/fitness/steering.hpp"
#include "gaitswarm/fitness/support_polygon.hpp"
#include "gaitswarm/nao/kinematics.hpp"
#include "gaitswarm/simspark/server_check.hpp"
#include "gaitswarm/walk_engine/navigation.hpp"
#include "gaitswarm/walk_engine/perception_adapter.hpp"
#include "gaitswarm/walk_engine/walk_engine.hpp"

namespace gaitswarm::fitness {

namespace {

constexpr double kCycle = 0.02;
constexpr int kMoveWaitCycles = 40;  // the move shows within 2-3 cycles; vision every 3rd frame

int cycles_for(double seconds) { return std::max(0, static_cast<int>(std::lround(seconds / kCycle))); }

EpisodeOutcome failure(EpisodeErrorKind kind, std::string message) {
  EpisodeOutcome o;
  o.error = EpisodeError{kind, std::move(message)};
  return o;
}

}  // namespace

/// Per-episode state: the current frame, the walk engine, the last known pose.
struct EpisodeRunner::State {
  simspark::Connection& agent;
  simspark::TrainerConnection& trainer;
  const FitnessConfig& cfg;
  int robot_type;
  walk_engine::WalkEngine engine;
  simspark::Perception frame;
  walk_engine::SensorData sensors;      // of the current frame (joints kept from the last when absent)
  bool have_sensors = false;
  walk_engine::SyncClock clock;           // the engine's and the heading's time: frames read
  walk_engine::HeadingEstimator heading;  // gyro yaw, pulled to myorien - neck yaw when seen
  TiltEstimator tilt;
  std::optional<GroundPose> pose;  // last seen head position / torso heading, team frame
  std::optional<double> head_z;    // of the current frame only
  double raw_yaw = 0;              // last seen myorien - neck yaw, unfiltered
  double wake = 0;                 // extra head-yaw velocity of the next reply (wake pulse)
  int non_finite = 0;              // non-finite engine velocities replaced by 0
  std::optional<EpisodeError> error;
  const std::optional<GaitSwitch>& gait_switch;
  const walk_engine::WalkParameters turn_set;  // the episode's parameters
  bool turning = false;                        // the turning set is (being switched) in use
  int switches = 0;

  State(simspark::Connection& a, simspark::TrainerConnection& t, const FitnessConfig& c,
        const walk_engine::WalkParameters& params, const std::optional<GaitSwitch>& sw)
      : agent(a),
        trainer(t),
        cfg(c),
        robot_type(params.robot_type),
        engine(sw ? sw->straight : params),
        tilt(c.episode.tilt_gain, c.episode.tilt_acc_tolerance),
        gait_switch(sw),
        turn_set(params) {}

  // With a gait switch: the turning set while turning, the straight set otherwise (hysteresis).
  void choose_set(const walk_engine::WalkRequest& request) {
    if (!gait_switch) return;
    const double turn = std::abs(request.turn);
    const bool want = turning ? turn > 0.5 * gait_switch->turn_threshold : turn > gait_switch->turn_threshold;
    if (want == turning) return;
    turning = want;
    ++switches;
    engine.set_parameters(turning ? turn_set : gait_switch->straight, gait_switch->blend_s);
  }

  // Receives the next frame and updates the estimates. False on error (stored in `error`).
  bool receive() {
    const auto timeout = std::chrono::milliseconds(static_cast<long>(cfg.episode.frame_timeout * 1000));
    if (const std::error_code ec = agent.receive(frame, timeout)) {
      error = EpisodeError{ec == simspark::Errc::timeout ? EpisodeErrorKind::Timeout : EpisodeErrorKind::Connection,
                           "agent connection: " + ec.message() + " (" + agent.last_error() + ")"};
      return false;
    }
    trainer.drain();
    sensors = walk_engine::to_sensor_data(frame, have_sensors ? &sensors : nullptr);
    sensors.time = clock.tick();  // frames, not the server's float clock (walk_engine/clock.hpp)
    have_sensors = true;
    tilt.update(frame.gyro.value_or(Eigen::Vector3d::Zero()), frame.acc.value_or(Eigen::Vector3d::Zero()), kCycle);
    double z = 0;
    head_z.reset();
    std::optional<double> seen_yaw;
    if (auto hp = detail::head_pose(frame, &z)) {
      pose = hp;
      head_z = z;
      seen_yaw = hp->yaw;
      raw_yaw = hp->yaw;
    }
    const double yaw = heading.update(sensors.time, sensors.gyro.z(), seen_yaw);
    if (pose) pose->yaw = yaw;
    return true;
  }

  // One engine cycle on the current frame; sends its velocities. Returns the output.
  std::optional<walk_engine::WalkOutput> act(const walk_engine::WalkRequest& request) {
    choose_set(request);
    walk_engine::WalkOutput out = engine.update(sensors, request);
    std::vector<simspark::AgentCommand> cmds;
    const nao::RobotType& type = nao::robot_type(robot_type);
    cmds.reserve(nao::kJointCount);
    for (const auto& j : nao::joints()) {
      if (!type.has_joint(j.joint)) continue;
      double v = out.velocity[static_cast<std::size_t>(nao::index(j.joint))];
      if (!std::isfinite(v)) {  // never send a non-finite number; count it for the report
        ++non_finite;
        v = 0.0;
      }
      if (j.joint == nao::Joint::HeadYaw) v += wake;
      cmds.emplace_back(simspark::JointVelocityCommand{j.joint, v});
    }
    wake = 0;
    if (const std::error_code ec = agent.send(cmds)) {
      error = EpisodeError{EpisodeErrorKind::Connection, "agent send: " + ec.message()};
      return std::nullopt;
    }
    return out;
  }

  bool cycle(const walk_engine::WalkRequest& request) { return receive() && act(request).has_value(); }

  // One reset attempt: the stance, the trainer's move to `commanded` (team frame), the wake
  // pulse, settling. Returns "" when the robot stands still where commanded, else why not;
  // nullopt on a connection error (in `error`).
  std::optional<std::string> reset_once(const Eigen::Vector3d& commanded);

  // Walks toward `goal` from the reset pose `r.start` (straight line or targets), measuring
  // into `r`, `zmp` and `shake` until the goal, a fall (stop_on_fall) or the time limit. False
  // on a connection error (in `error`).
  bool walk(const EpisodeGoal& goal, std::optional<TargetTask>& task, EpisodeResult& r, ZmpAccumulator& zmp,
            ShakeAccumulator& shake);
};

RunnerOptions make_runner_options(const FitnessConfig& fitness, int robot_type, const std::string& host,
                                  int agent_port, int monitor_port) {
  RunnerOptions ro;
  ro.fitness = fitness;
  ro.agent.robot_type = robot_type;
  ro.agent.team_name = "gaitswarm";
  ro.agent.sync_mode = true;
  ro.agent.read_timeout = std::chrono::milliseconds(static_cast<long>(fitness.episode.frame_timeout * 1000));
  ro.agent.host = ro.trainer.host = host;
  ro.agent.port = static_cast<std::uint16_t>(agent_port);
  ro.trainer.port = static_cast<std::uint16_t>(monitor_port);
  return ro;
}

EpisodeRunner::EpisodeRunner(RunnerOptions options)
    : opt_(std::move(options)), agent_(opt_.agent), trainer_(opt_.trainer) {}

EpisodeRunner::~EpisodeRunner() { disconnect(); }

std::optional<EpisodeError> EpisodeRunner::connect() {
  if (connected_) return std::nullopt;
  if (const std::error_code ec = agent_.connect())
    return EpisodeError{EpisodeErrorKind::Connection, "agent port: " + ec.message() + " (" + agent_.last_error() + ")"};
  if (opt_.check_server) {
    simspark::ServerCheckResult check;
    if (const std::error_code ec = simspark::check_training_server(agent_, check)) {
      agent_.disconnect();
      if (ec == simspark::Errc::not_training_profile) return EpisodeError{EpisodeErrorKind::ServerProfile, check.problem};
      return EpisodeError{EpisodeErrorKind::Connection, "agent port: " + ec.message() + " (" + agent_.last_error() + ")"};
    }
  }
  if (const std::error_code ec = trainer_.connect()) {
    agent_.disconnect();
    return EpisodeError{EpisodeErrorKind::Connection,
                        "monitor port: " + ec.message() + " (" + trainer_.last_error() + ")"};
  }
  connected_ = true;
  return std::nullopt;
}

void EpisodeRunner::disconnect() {
  agent_.disconnect();
  trainer_.disconnect();
  connected_ = false;
}

namespace {

// Team frame -> world for trainer commands (right team: x, y negated, heading + pi).
Eigen::Vector3d to_world(const Eigen::Vector3d& team_pose, std::optional<simspark::TeamSide> side) {
  if (side == simspark::TeamSide::Right) return {-team_pose.x(), -team_pose.y(), wrap_angle(team_pose.z() + std::numbers::pi)};
  return team_pose;
}

// Height of the torso centre that puts the lower sole `drop` above the ground (upright torso).
double standing_torso_height(const simspark::Perception& p, int type, double drop) {
  double lowest = 0;
  for (const nao::Side side : {nao::Side::Left, nao::Side::Right}) {
    nao::LegAngles q{};
    const auto ids = nao::leg_joints(side);
    for (std::size_t i = 0; i < ids.size(); ++i) q[i] = p.angle(ids[i]);
    lowest = std::min(lowest, nao::foot_pose(nao::leg_geometry(type, side), q).translation().z());
  }
  return -lowest + drop;
}

}  // namespace

std::optional<std::string> EpisodeRunner::State::reset_once(const Eigen::Vector3d& commanded) {
  const EpisodeParams& ep = cfg.episode;
  const walk_engine::WalkRequest stand{};
  // a) joints to the stance, wherever the robot is
  for (int i = 0; i < std::max(1, cycles_for(ep.prepose_time)); ++i)
    if (!cycle(stand)) return std::nullopt;
  // b) trainer reset, sent before this frame's reply
  if (!receive()) return std::nullopt;
  const Eigen::Vector3d world = to_world(commanded, agent.side());
  simspark::AgentMoveCommand move;
  move.unum = agent.unum();
  move.team = agent.side() == simspark::TeamSide::Right ? simspark::TeamWord::Right : simspark::TeamWord::Left;
  move.pos = {world.x(), world.y(), standing_torso_height(frame, robot_type, ep.drop_height)};
  move.yaw = world.z() - std::numbers::pi / 2;  // trainer yaw 0 faces +y
  simspark::BallCommand ball;
  ball.pos = ep.ball_park;
  ball.vel = Eigen::Vector3d::Zero();
  const std::vector<simspark::TrainerCommand> reset{simspark::TimeCommand{0.0}, ball,
                                                    simspark::PlayModeCommand{simspark::PlayMode::PlayOn}, move};
  if (const std::error_code ec = trainer.send(reset)) {
    error = EpisodeError{EpisodeErrorKind::Connection, "monitor send: " + ec.message()};
    return std::nullopt;
  }
  if (!act(stand)) return std::nullopt;
  // c) wait until the new pose shows, then wake a frozen robot
  bool moved = false;
  for (int i = 0; i < kMoveWaitCycles && !moved; ++i) {
    if (!receive()) return std::nullopt;
    moved = head_z && pose && std::hypot(pose->x - commanded.x(), pose->y - commanded.y()) <= ep.reset_tolerance_xy;
    if (moved) {
      wake = ep.wake_velocity;
      tilt.reset();
      heading.reset(raw_yaw);  // the move is a jump, not a turn
      pose->yaw = raw_yaw;
    }
    if (!act(stand)) return std::nullopt;
  }
  if (!moved) return "the move command did not show in mypos within " + std::to_string(kMoveWaitCycles) + " cycles";
  wake = -ep.wake_velocity;  // undo the pulse
  // d) settle and check
  FallDetector fall(cfg.fall);
  const int settle = std::max(3, cycles_for(ep.settle_time));
  for (int i = 0; i < settle; ++i) {
    if (!receive()) return std::nullopt;
    fall.update(i * kCycle, tilt.tilt(), head_z);
    if (!act(stand)) return std::nullopt;
  }
  const auto& f = frame;
  const bool feet = f.foot(simspark::FootSensor::LeftFoot).has_value() && f.foot(simspark::FootSensor::RightFoot).has_value();
  const double gyro = f.gyro.value_or(Eigen::Vector3d::Zero()).norm();
  const double dxy = std::hypot(pose->x - commanded.x(), pose->y - commanded.y());
  const double dyaw = std::abs(wrap_angle(pose->yaw - commanded.z()));
  if (fall.fallen()) return std::string("fell while settling");
  if (!feet) return std::string("not standing on both feet after settling");
  if (tilt.tilt() > ep.max_standing_tilt) return "torso tilt " + std::to_string(tilt.tilt()) + " rad after settling";
  if (gyro > ep.still_gyro) return "not still after settling (gyro " + std::to_string(gyro) + " rad/s)";
  if (dxy > ep.reset_tolerance_xy) return "position off by " + std::to_string(dxy) + " m";
  if (dyaw > ep.reset_tolerance_yaw) return "heading off by " + std::to_string(dyaw) + " rad";
  return std::string();
}

bool EpisodeRunner::State::walk(const EpisodeGoal& goal, std::optional<TargetTask>& task, EpisodeResult& r,
                                ZmpAccumulator& zmp, ShakeAccumulator& shake) {
  const walk_engine::WalkRequest stand{};
  const Eigen::Vector2d p0(r.start.x, r.start.y);
  const Eigen::Vector2d dir(std::cos(r.start.yaw), std::sin(r.start.yaw));
  FallDetector fall(cfg.fall);
  const int max_cycles = cycles_for(goal.time_limit);
  double t = 0;
  for (int k = 0; k < max_cycles; ++k) {
    if (!receive()) return false;
    t = (k + 1) * kCycle;
    ++r.cycles;
    zmp.add(measure_cop(contact_patches(frame, robot_type), cfg.zmp.min_force));
    if (fall.update(t, tilt.tilt(), head_z) && !r.fell) {
      r.fell = true;
      r.fall_time = t;
    }
    const Eigen::Vector2d pos(pose->x, pose->y);
    if (task && task->update(t, pos)) r.finished = true;
    if (goal.kind == EpisodeGoal::Kind::Straight && (pos - p0).dot(dir) >= goal.distance) r.finished = true;
    if (r.finished || (r.fell && cfg.fall.stop_on_fall)) {
      // reply once more so that the next episode starts with receive()
      if (!act(stand)) return false;
      break;
    }
    // The last stop_hold seconds of an F1 episode ask for a stop: a gait must also come to rest.
    const bool stopping = goal.kind == EpisodeGoal::Kind::Duration && cfg.episode.stop_hold > 0 &&
                          t > goal.time_limit - cfg.episode.stop_hold;
    const auto request = stopping ? stand
                         : task   ? steer(cfg.steering, *pose, task->current_target())
                                  : steer_line(cfg.steering, *pose, r.start);
    const auto out = act(request);
    if (!out) return false;
    if (out->event) {
      r.x_f_planned.push_back(out->event->x_f);
      const double xf = detail::measured_shake_offset(frame, robot_type, tilt.up()).x();
      r.x_f.push_back(xf);
      shake.add(xf);
      r.switch_roll.push_back(tilt.roll());
      r.switch_pitch.push_back(tilt.pitch());
    }
  }
  r.time = t;
  return true;
}

namespace {

/// The episode's measures and fitness (F1 toward a distance, F2 through targets) once walked.
void score(const FitnessConfig& cfg, const EpisodeGoal& goal, const std::optional<TargetTask>& task,
           const ZmpAccumulator& zmp, const ShakeAccumulator& shake, EpisodeResult& r) {
  const Eigen::Vector2d p0(r.start.x, r.start.y);
  const Eigen::Vector2d dir(std::cos(r.start.yaw), std::sin(r.start.yaw));
  const Eigen::Vector2d p1(r.end.x, r.end.y);
  r.distance = (p1 - p0).norm();
  r.progress = task ? task->progress() : (p1 - p0).dot(dir);
  if (task) r.arrival_times = task->arrival_times();
  r.speed = r.time > 0 ? (goal.kind == EpisodeGoal::Kind::Straight && r.finished ? goal.distance : r.progress) / r.time : 0.0;
  r.zmp_mean_ratio = zmp.mean_ratio();
  r.zmp_min_margin = zmp.min_margin();
  r.zmp_mean_margin = zmp.mean_margin();
  r.zmp_edge_share = zmp.edge_share();
  const double f_falling = r.fell ? cfg.fall.penalty : 0.0;
  if (task) {
    r.terms = task->terms();
    r.terms.f_falling = f_falling;
    r.fitness = f2(r.terms);
  } else {
    r.terms.f_dis = distance_term(cfg.distance_weight, p0, p1, cfg.distance_mode, r.start.yaw);
    r.terms.f_zmp = zmp.term();
    r.terms.f_falling = f_falling;
    r.terms.f_shake = shake.term();
    r.fitness = f1(r.terms);
  }
}

}  // namespace

EpisodeOutcome EpisodeRunner::run(const walk_engine::WalkParameters& params, const EpisodeGoal& goal,
                                  const Eigen::Vector3d& start, std::uint64_t seed) {
  auto log = gaitswarm::logger("fitness");
  if (auto err = connect()) return failure(err->kind, err->message);
  const FitnessConfig& cfg = opt_.fitness;
  const EpisodeParams& ep = cfg.episode;
  Rng rng(seed);
  const Eigen::Vector3d commanded(start.x() + rng.uniform(-ep.jitter_xy, ep.jitter_xy),
                                  start.y() + rng.uniform(-ep.jitter_xy, ep.jitter_xy),
                                  wrap_angle(start.z() + rng.uniform(-ep.jitter_yaw, ep.jitter_yaw)));

  std::optional<State> st;
  int attempt = 0;
  std::string why;
  for (attempt = 1; attempt <= ep.reset_attempts; ++attempt) {
    st.emplace(agent_, trainer_, cfg, params, opt_.gait_switch);
    const auto outcome = st->reset_once(commanded);
    if (!outcome) return failure(st->error->kind, st->error->message);
    if (outcome->empty()) break;
    why = *outcome;
    log->warn("reset attempt {} failed: {}", attempt, why);
  }
  if (attempt > ep.reset_attempts)
    return failure(EpisodeErrorKind::ResetFailed, "reset failed " + std::to_string(ep.reset_attempts) + " times: " + why);

  // ---- walk ----
  State& s = *st;
  EpisodeResult r;
  r.seed = seed;
  r.reset_attempts = attempt;
  r.start = *s.pose;
  const Eigen::Vector2d p0(r.start.x, r.start.y);
  const Eigen::Vector2d dir(std::cos(r.start.yaw), std::sin(r.start.yaw));
  const Eigen::Vector2d left(-dir.y(), dir.x());
  std::vector<Eigen::Vector2d> targets;
  if (goal.kind == EpisodeGoal::Kind::Targets) {
    for (const auto& t : goal.targets) targets.push_back(goal.relative_targets ? Eigen::Vector2d(p0 + t.x() * dir + t.y() * left) : t);
    if (targets.empty()) return failure(EpisodeErrorKind::Protocol, "a Targets goal needs targets");
  }
  TargetParams tp = cfg.target;
  tp.time_limit = goal.time_limit;
  std::optional<TargetTask> task;
  if (!targets.empty()) task.emplace(targets, tp);

  ZmpAccumulator zmp(cfg.zmp);
  ShakeAccumulator shake(cfg.shake);
  if (!s.walk(goal, task, r, zmp, shake)) return failure(s.error->kind, s.error->message);
  r.end = *s.pose;
  r.non_finite_commands = s.non_finite;
  r.gait_switches = s.switches;
  if (s.non_finite > 0) log->warn("walk engine produced {} non-finite joint velocities (sent as 0)", s.non_finite);
  score(cfg, goal, task, zmp, shake, r);
  EpisodeOutcome o;
  o.result = std::move(r);
  return o;
}

}  // namespace gaitswarm::fitness
