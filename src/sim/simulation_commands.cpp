// sim::Simulation: agent effectors (spec 4) and trainer commands (spec 8.2).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <variant>

#include "gaitswarm/common/log.hpp"
#include "sim/simulation_impl.hpp"

namespace gaitswarm::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kAgentRadius = 0.4;  // m, torso centre height after init/beam
constexpr double kBeamNoiseXY = 0.05;
constexpr double kBeamNoiseAngle = 10.0 * kPi / 180.0;
constexpr double kHearRange = 50.0;
const Eigen::Vector3d kFailedInitPos{0, 0, 10};

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

Side side_of(simspark::TeamWord w) {
  switch (w) {
    case simspark::TeamWord::Left: return Side::Left;
    case simspark::TeamWord::Right: return Side::Right;
    default: return Side::None;
  }
}

}  // namespace

void Simulation::Impl::realise(AgentSlot& a, const simspark::AgentCommand& cmd) {
  // Looked up only when something is logged: the registry lookup locks a mutex, and most
  // commands (a joint velocity every cycle per joint) log nothing.
  const auto log = [] { return logger("sim"); };
  std::visit(
      Overloaded{
          [&](const simspark::SceneCommand& c) {
            const auto type = c.effective_type();
            if (!type || *type < 0 || *type >= nao::kRobotTypeCount) {
              log()->warn("agent {}: unknown scene '{}' ignored", a.id, c.path);
            } else if (a.robot >= 0 || a.pending_scene || a.ever_had_robot) {
              log()->warn("agent {}: second scene ignored (one robot per agent)", a.id);
            } else {
              a.pending_scene = *type;
            }
          },
          [&](const simspark::InitCommand& c) {
            if (a.robot >= 0) a.pending_init = c;
            else log()->debug("agent {}: init before the robot exists ignored", a.id);
          },
          [&](const simspark::BeamCommand& c) {
            if (a.robot >= 0) a.pending_beam = c;
          },
          [&](const simspark::JointVelocityCommand& c) {
            if (a.robot >= 0) world_of(a).set_joint_velocity(a.robot, c.joint, c.velocity);
          },
          [&](const simspark::SayCommand& c) {
            if (a.robot >= 0) say(a, c.message);
          },
          [&](const simspark::SynCommand&) { a.synced = true; },
          [&](const simspark::PassCommand&) {
            log()->debug("agent {}: pass mode is not supported; ignored", a.id);
          },
      },
      cmd);
}

void Simulation::Impl::say(AgentSlot& speaker, const std::string& message) {
  const Eigen::Vector3d from = world_of(speaker).torso_pose(speaker.robot).translation();
  for (auto& l : agents) {
    if (!l->alive || l->robot < 0 || l->field != speaker.field) continue;
    simspark::Heard h;
    if (!speaker.team.empty()) h.team = speaker.team;
    h.game_time = game.game_time;
    h.message = message;
    if (l.get() == &speaker) {
      h.self = true;
    } else {
      const Eigen::Vector3d to = world_of(*l).torso_pose(l->robot).translation();
      if ((from - to).norm() > kHearRange) continue;
      int& cap = (l->side == speaker.side) ? l->hear_cap_mate : l->hear_cap_opp;
      if (cap < 2) continue;
      cap -= 2;
      const Eigen::Vector3d d = to_team_frame(from - to, l->side);
      h.direction = std::atan2(d.y(), d.x());
    }
    l->inbox.push_back(std::move(h));
  }
}

void Simulation::Impl::pre_physics(AgentSlot& a) {
  if (a.pending_scene) {
    do_scene(a, *a.pending_scene);
    a.pending_scene.reset();
  }
  if (a.pending_init && a.robot >= 0) do_init(a, *a.pending_init);
  a.pending_init.reset();
  if (a.pending_beam && a.robot >= 0) do_beam(a, *a.pending_beam);
  a.pending_beam.reset();
}

void Simulation::Impl::do_scene(AgentSlot& a, int type) {
  std::size_t f = 0;
  if (params.isolated) {
    while (f < fields.size() && fields[f].world) ++f;
  }
  if (f == fields.size()) fields.emplace_back();
  if (!fields[f].world) {
    WorldParams wp;
    wp.physics = params.physics;
    wp.fast_exact_falls = params.fast_exact_falls;
    fields[f].world = std::make_unique<World>(wp);
  }
  a.field = static_cast<int>(f);
  a.robot = fields[f].world->add_robot(type);
  a.robot_type = type;
  ++fields[f].robots;
  a.ever_had_robot = true;
  a.steps_with_robot = 0;
  logger("sim")->debug("agent {}: robot type {} built on field {}", a.id, type, f);
}

void Simulation::Impl::do_init(AgentSlot& a, const simspark::InitCommand& init) {
  if (a.side != Side::None) return;  // already initialised
  World& w = world_of(a);
  const Side side = game.side_for_team(init.team_name);
  int unum = init.unum;
  if (side != Side::None && unum == 0) {
    for (int n = 1; n <= kMaxUnum && unum == 0; ++n)
      if (find_player(side, n) == nullptr) unum = n;
  }
  const bool ok = side != Side::None && unum >= 1 && unum <= kMaxUnum &&
                  find_player(side, unum) == nullptr;
  if (!ok) {
    logger("sim")->warn("agent {}: init (unum {}) (teamname {}) rejected", a.id, init.unum,
                        init.team_name);
    w.place_robot(a.robot, kFailedInitPos, 0.0);
    return;
  }
  a.side = side;
  a.team = init.team_name;
  a.unum = unum;
  a.announce = true;
  const int k = side == Side::Left ? placed_left++ : placed_right++;
  const int col = k / 17, row = k % 17;
  const double x = 14.2 - 1.2 * col;
  const Eigen::Vector3d pos{side == Side::Left ? -x : x, 9.2 - 1.2 * row, kAgentRadius};
  w.place_robot(a.robot, pos, side == Side::Left ? -kPi / 2 : kPi / 2);
}

void Simulation::Impl::do_beam(AgentSlot& a, const simspark::BeamCommand& beam) {
  if (!game.beam_allowed() || !std::isfinite(beam.x) || !std::isfinite(beam.y)) return;
  double x = beam.x, y = beam.y, yaw = beam.yaw;
  if (!params.training) {
    x += rng.uniform(-1.0, 1.0) * kBeamNoiseXY;
    y += rng.uniform(-1.0, 1.0) * kBeamNoiseXY;
    yaw += rng.uniform(-1.0, 1.0) * kBeamNoiseAngle;
  }
  x = std::clamp(x, -15.0, 0.0);
  y = std::clamp(y, -10.0, 10.0);
  const Side side = a.side == Side::Right ? Side::Right : Side::Left;
  const Eigen::Vector3d pos = from_team_frame({x, y, kAgentRadius}, side);
  world_of(a).place_robot(a.robot, pos, side == Side::Left ? yaw - kPi / 2 : yaw + kPi / 2);
}

void Simulation::Impl::remove_robot(AgentSlot& a) {
  if (a.robot < 0) return;
  Field& f = fields[static_cast<std::size_t>(a.field)];
  f.world->remove_robot(a.robot);
  if (--f.robots == 0 && params.isolated) f.world.reset();
  a.robot = -1;
  a.has_next = false;
  if (selected && selected->first == a.side && selected->second == a.unum) selected.reset();
}

void Simulation::Impl::move_to_sideline(AgentSlot& a) {
  if (a.robot < 0) return;
  World& w = world_of(a);
  const double ball_y = w.ball_position().y();
  const double x = 0.6 * (7 - a.unum) * (a.side == Side::Right ? 1.0 : -1.0);
  w.translate_robot(a.robot, {x, ball_y >= 0 ? -10.5 : 10.5, kAgentRadius});
}

void Simulation::Impl::run_trainer() {
  for (const std::string& payload : trainer_inbox) {
    const simspark::Status st = simspark::decode_trainer_message(payload, trainer_message, trainer_doc);
    if (st) {
      logger("sim")->warn("trainer: malformed frame ignored ({})", st.to_string());
      continue;
    }
    for (const auto& u : trainer_message.unknown)
      logger("sim")->warn("trainer: unknown command '{}' ignored", u.name);
    for (const auto& bad : trainer_message.invalid)
      logger("sim")->warn("trainer: invalid '{}' ignored: {}", bad.name, bad.reason);
    for (const auto& cmd : trainer_message.commands) trainer(cmd);
  }
  trainer_inbox.clear();
}

void Simulation::Impl::trainer(const simspark::TrainerCommand& cmd) {
  auto target = [&](const simspark::PlayerRef& who) -> AgentSlot* {
    if (who.unum && who.team) return find_player(side_of(*who.team), *who.unum);
    if (!who.unum && !who.team && selected) return find_player(selected->first, selected->second);
    return nullptr;
  };
  std::visit(
      Overloaded{
          [&](const simspark::AgentPosCommand& c) {
            if (AgentSlot* a = find_player(side_of(c.team), c.unum))
              world_of(*a).translate_robot(a->robot, c.pos);
          },
          [&](const simspark::AgentMoveCommand& c) {
            if (AgentSlot* a = find_player(side_of(c.team), c.unum))
              world_of(*a).place_robot(a->robot, c.pos, c.yaw);
          },
          [&](const simspark::BallCommand& c) {
            for (auto& f : fields) {
              if (!f.world) continue;
              f.world->set_ball(c.pos.value_or(f.world->ball_position()),
                                c.vel.value_or(Eigen::Vector3d::Zero()));
            }
          },
          [&](const simspark::PlayModeCommand& c) { game.mode = c.mode; },
          [&](const simspark::KickOffCommand& c) {
            game.mode = c.team == simspark::TeamWord::Right ? PlayMode::KickOff_Right
                                                             : PlayMode::KickOff_Left;
          },
          [&](const simspark::DropBallCommand&) { game.mode = PlayMode::PlayOn; },
          [&](const simspark::SelectCommand& c) {
            if (c.who.unum && *c.who.unum == -1 && !c.who.team) {
              selected.reset();
            } else if (c.who.unum && c.who.team) {
              if (find_player(side_of(*c.who.team), *c.who.unum))
                selected = std::make_pair(side_of(*c.who.team), *c.who.unum);
            } else {  // select the next player after the current selection
              bool passed = !selected;
              std::optional<std::pair<Side, int>> first;
              for (auto& a : agents) {
                if (!a->alive || a->robot < 0 || a->side == Side::None) continue;
                const auto key = std::make_pair(a->side, a->unum);
                if (!first) first = key;
                if (passed) {
                  selected = key;
                  return;
                }
                passed = selected && key == *selected;
              }
              selected = first;
            }
          },
          [&](const simspark::KillCommand& c) {
            if (AgentSlot* a = target(c.who)) remove_robot(*a);
          },
          [&](const simspark::ReposCommand& c) {
            if (AgentSlot* a = target(c.who)) move_to_sideline(*a);
          },
          [&](const simspark::TimeCommand& c) { game.game_time = c.time; },
          [&](const simspark::ScoreCommand& c) {
            game.score_left = c.left;
            game.score_right = c.right;
          },
          [&](const simspark::ReqFullStateCommand&) { request_full = true; },
          [&](const simspark::KillSimCommand&) { kill = true; },
      },
      cmd);
}

}  // namespace gaitswarm::sim
