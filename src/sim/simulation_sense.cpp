// sim::Simulation: game control after the step, sense frames and monitor frames.
#include <cmath>

#include "sim/simulation_impl.hpp"

namespace gaitswarm::sim {
namespace {
const Eigen::Vector3d kBallHome{0, 0, 0.042};  // BallRadius above the centre spot
}  // namespace

void Simulation::Impl::game_control() {
  game.advance(nao::kCycle);
  const bool hold_ball = game.mode == PlayMode::BeforeKickOff && !agents.empty();
  if (hold_ball) {
    for (auto& f : fields)
      if (f.world && f.robots > 0) f.world->set_ball(kBallHome);
  }
  for (auto& ap : agents) {
    AgentSlot& a = *ap;
    if (!a.alive || a.robot < 0) continue;
    World& w = world_of(a);
    const Eigen::Vector3d torso = w.torso_pose(a.robot).translation();
    // BeforeKickOff: robots whose parts overlap the opponent half go back to x = -+2.5 (spec 7.2;
    // the referee tests the colliders' bounding rectangle, approximated here by the part centres).
    // Parts are at most ~0.3 m from the torso, so the part poses are only read near the line.
    if (game.mode == PlayMode::BeforeKickOff && a.side != Side::None) {
      const double sign = a.side == Side::Left ? 1.0 : -1.0;
      bool overlaps = sign * torso.x() > 0;
      if (!overlaps && sign * torso.x() > -0.3) {
        for (const auto& part : w.body_poses(a.robot))
          if (sign * part.pose.translation().x() > 0) overlaps = true;
      }
      if (overlaps) w.translate_robot(a.robot, {-sign * 2.5, torso.y(), torso.z()});
    }
    if (a.side == Side::None) continue;
    switch (a.fall.update(torso.z(), torso.y(), game.paused(), a.unum == 1)) {
      case FallAction::Hold:
        w.translate_robot(a.robot, {torso.x(), torso.y(), a.fall.hold_height()});
        break;
      case FallAction::Reposition:
        move_to_sideline(a);
        break;
      case FallAction::None:
        break;
    }
  }
}

void Simulation::Impl::build_frame(AgentSlot& a) {
  a.hear_cap_mate = std::min(a.hear_cap_mate + 1, 2);
  a.hear_cap_opp = std::min(a.hear_cap_opp + 1, 2);
  if (a.robot < 0 || a.steps_with_robot < kFirstFrameSteps) {
    a.inbox.clear();
    return;
  }
  World& w = world_of(a);
  simspark::Perception& p = a.perception;
  p.clear();
  p.time = time;
  p.has_game = true;
  if (a.announce) {
    p.game.unum = a.unum;
    p.game.team = a.side == Side::Right ? simspark::TeamSide::Right : simspark::TeamSide::Left;
    a.announce = false;
  }
  p.game.score_left = game.score_left;
  p.game.score_right = game.score_right;
  p.game.game_time = game.game_time;
  p.game.play_mode = simspark::play_mode_name(game.mode);
  p.heard.swap(a.inbox);
  a.inbox.clear();

  const RobotSense s = w.sense(a.robot);
  p.gyro = s.gyro;
  p.acc = s.acc;
  const nao::RobotType& type = nao::robot_type(a.robot_type);
  for (const auto& j : nao::joints()) {
    if (type.has_joint(j.joint)) p.set_angle(j.joint, s.joint_angle[static_cast<std::size_t>(nao::index(j.joint))]);
  }
  for (std::size_t f = 0; f < s.feet.size(); ++f) {
    if (s.feet[f].touching) p.frp[f] = simspark::ForceResistance{s.feet[f].centre, s.feet[f].force};
  }

  if (a.frames_built % kVisionInterval == 0) {
    // Robots on the same field (with --isolated only the agent itself), with their part poses.
    std::vector<std::vector<BodyPose>> poses;
    std::vector<VisibleRobot> robots;
    for (const auto& other : agents) {
      if (!other->alive || other->robot < 0 || other->field != a.field) continue;
      poses.push_back(w.body_poses(other->robot));
    }
    std::size_t i = 0;
    for (const auto& other : agents) {
      if (!other->alive || other->robot < 0 || other->field != a.field) continue;
      robots.push_back({other->team, other->unum, poses[i++]});
    }
    if (!p.see) p.see.emplace();
    a.vision->sense(s.head, a.side, w.ball_position(), robots, *p.see);
  } else {
    p.see.reset();
  }
  a.next_frame.clear();
  simspark::append_perception(a.next_frame, p);
  a.has_next = true;
  ++a.frames_built;
}

void Simulation::Impl::build_monitor() {
  std::vector<std::vector<BodyPose>> poses;
  std::vector<MonitorRobot> robots;
  Eigen::Vector3d ball = kBallHome;
  bool have_ball = false;
  for (const auto& a : agents) {
    if (!a->alive || a->robot < 0) continue;
    poses.push_back(world_of(*a).body_poses(a->robot));
    if (!have_ball) {
      ball = world_of(*a).ball_position();
      have_ball = true;
    }
  }
  std::size_t i = 0;
  for (const auto& a : agents) {
    if (!a->alive || a->robot < 0) continue;
    robots.push_back({a->id, a->side, poses[i++], a->unum, a->robot_type});
  }
  monitor.write(game, ball, robots, request_full, monitor_text);
  request_full = false;
  monitor_ready = true;
}

std::string Simulation::monitor_full_state() {
  auto& s = *impl_;
  std::vector<std::vector<BodyPose>> poses;
  std::vector<MonitorRobot> robots;
  Eigen::Vector3d ball = kBallHome;
  for (const auto& a : s.agents) {
    if (!a->alive || a->robot < 0) continue;
    if (poses.empty()) ball = s.world_of(*a).ball_position();
    poses.push_back(s.world_of(*a).body_poses(a->robot));
  }
  std::size_t i = 0;
  for (const auto& a : s.agents) {
    if (!a->alive || a->robot < 0) continue;
    robots.push_back({a->id, a->side, poses[i++], a->unum, a->robot_type});
  }
  std::string out;
  s.monitor.write_full(s.game, ball, robots, out);
  return out;
}

}  // namespace gaitswarm::sim
