#include "gaitswarm/sim/monitor.hpp"

#include "monitor_scene.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace gaitswarm::sim {
namespace {

constexpr std::string_view kEnvironment =
    "(FieldLength 30)(FieldWidth 20)(FieldHeight 40)(GoalWidth 2.1)(GoalDepth 0.6)"
    "(GoalHeight 0.8)(BorderSize 0)(FreeKickDistance 2)(WaitBeforeKickOff 30)(AgentRadius 0.4)"
    "(BallRadius 0.042)(BallMass 0.026)(RuleGoalPauseTime 3)(RuleKickInPauseTime 1)"
    "(RuleHalfTime 300)(PassModeMinOppBallDist 1)(PassModeDuration 4)";

void append_num(std::string& out, double v) {
  char buf[32];
  if (std::abs(v) < 1e-30) v = 0.0;
  const int n = std::snprintf(buf, sizeof buf, "%g", v);
  out.append(buf, static_cast<std::size_t>(n));
}
void append_int(std::string& out, int v) {
  char buf[16];
  const int n = std::snprintf(buf, sizeof buf, "%d", v);
  out.append(buf, static_cast<std::size_t>(n));
}

std::array<double, 16> slt(const Eigen::Isometry3d& pose) {
  std::array<double, 16> m{};
  const Eigen::Matrix4d& mat = pose.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[static_cast<std::size_t>(4 * c + r)] = mat(r, c);
  return m;
}

// How rcssserver3d draws each NAO body (fixtures monitor/00_full_state.sexp): a mesh of the
// league's model set (RoboViz and rcssmonitor3d ship them), under a fixed mesh rotation for the
// torso and the head, or a small primitive (SMN) for the joint bodies. "{T}" is the robot type,
// "{U}" the uniform number, "{S}" the team material (matLeft / matRight).
enum class Look { MeshRotated, Mesh, Primitive };
struct PartLook {
  std::string_view name;
  Look look;
  std::string_view load;       // model path or primitive with its arguments
  double scale;                // uniform sSc of meshes and spheres
  std::string_view materials;  // resetMaterials (meshes) or sMat (primitives)
};
constexpr std::array<PartLook, 23> kNaoLooks{{
    {"torso", Look::MeshRotated, "models/naobody{T}.obj", 0.1, "matNum{U} {S} matType{T} naowhite"},
    {"neck", Look::Primitive, "StdCapsule 0.015 0.08", 1.0, "matDarkGrey"},
    {"head", Look::MeshRotated, "models/naohead.obj", 0.1, "{S} naoblack naogrey naowhite"},
    {"rshoulder", Look::Primitive, "StdUnitSphere", 0.01, "matYellow"},
    {"rupperarm", Look::Mesh, "models/rupperarm{T}.obj", 0.07, "{S} matType{T} naowhite"},
    {"relbow", Look::Primitive, "StdUnitSphere", 0.01, "matYellow"},
    {"rlowerarm", Look::Mesh, "models/rlowerarm.obj", 0.05, "{S} naowhite"},
    {"lshoulder", Look::Primitive, "StdUnitSphere", 0.01, "matYellow"},
    {"lupperarm", Look::Mesh, "models/lupperarm{T}.obj", 0.07, "{S} matType{T} naowhite"},
    {"lelbow", Look::Primitive, "StdUnitSphere", 0.01, "matYellow"},
    {"llowerarm", Look::Mesh, "models/llowerarm.obj", 0.05, "{S} naowhite"},
    {"rhip1", Look::Primitive, "StdUnitSphere", 0.01, "matYellow"},
    {"rhip2", Look::Primitive, "StdUnitSphere", 0.01, "matYellow"},
    {"rthigh", Look::Mesh, "models/rthigh.obj", 0.07, "matNum{U} {S} naowhite"},
    {"rshank", Look::Mesh, "models/rshank{T}.obj", 0.08, "{S} matType{T} naowhite"},
    {"rankle", Look::Primitive, "StdUnitSphere", 0.01, "matRed"},
    {"rfoot", Look::Mesh, "models/rfoot.obj", 0.08, "{S} naowhite"},
    {"lhip1", Look::Primitive, "StdUnitSphere", 0.01, "matYellow"},
    {"lhip2", Look::Primitive, "StdUnitSphere", 0.01, "matYellow"},
    {"lthigh", Look::Mesh, "models/lthigh.obj", 0.07, "{S} naowhite"},
    {"lshank", Look::Mesh, "models/lshank{T}.obj", 0.08, "{S} matType{T} naowhite"},
    {"lankle", Look::Primitive, "StdUnitSphere", 0.01, "matRed"},
    {"lfoot", Look::Mesh, "models/lfoot.obj", 0.08, "{S} naowhite"},
}};
// The toes of robot type 4 (not in the recording): a flat box.
constexpr PartLook kToeLook{"toe", Look::Primitive, "StdUnitBox", 1.0, "naowhite"};

constexpr std::string_view kMeshRotation =
    "(SLT -1 3.82137e-15 8.74228e-08 -0 8.74228e-08 4.37114e-08 1 0 0 1 -4.37114e-08 0 0 0 0 1)";
constexpr std::string_view kIdentity = "(SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)";

const PartLook& look_of(std::string_view name) {
  for (const auto& l : kNaoLooks)
    if (l.name == name) return l;
  return kToeLook;
}

std::string expand(std::string_view text, const MonitorRobot& robot) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '{' && i + 2 < text.size() && text[i + 2] == '}') {
      switch (text[i + 1]) {
        case 'T': out += std::to_string(robot.type); break;
        case 'U': out += std::to_string(robot.unum); break;
        case 'S': out += robot.side == Side::Right ? "matRight" : "matLeft"; break;
        default: out.append(text.substr(i, 3));
      }
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

void MonitorWriter::game_predicates(const GameState& game, bool full, std::string& out) {
  out += '(';
  if (full) {
    out += kEnvironment;
    out += "(play_modes";
    for (int i = 0; i < simspark::kPlayModeCount; ++i) {
      out += ' ';
      out += play_mode_name(static_cast<PlayMode>(i));
    }
    out += ')';
  }
  out += "(time ";
  append_num(out, game.game_time);
  out += ')';
  if (!game.team_left.empty() && (full || !team_left_sent_)) {
    out += "(team_left " + game.team_left + ')';
    team_left_sent_ = true;
  }
  if (!game.team_right.empty() && (full || !team_right_sent_)) {
    out += "(team_right " + game.team_right + ')';
    team_right_sent_ = true;
  }
  const int pm = static_cast<int>(game.mode);
  if (full || game.half != half_) { out += "(half "; append_int(out, game.half); out += ')'; }
  if (full || game.score_left != score_left_) {
    out += "(score_left "; append_int(out, game.score_left); out += ')';
  }
  if (full || game.score_right != score_right_) {
    out += "(score_right "; append_int(out, game.score_right); out += ')';
  }
  if (full || pm != play_mode_) { out += "(play_mode "; append_int(out, pm); out += ')'; }
  half_ = game.half;
  score_left_ = game.score_left;
  score_right_ = game.score_right;
  play_mode_ = pm;
  out += ')';
}

void MonitorWriter::transform_node(const Eigen::Isometry3d& pose, bool full, std::size_t slot,
                                   bool update_baseline, std::string& out) {
  const auto m = slt(pose);
  if (last_.size() <= slot) last_.resize(slot + 1, std::array<double, 16>{});
  bool moved = full;
  if (!full) {
    for (std::size_t i = 0; i < 16 && !moved; ++i) moved = std::abs(m[i] - last_[slot][i]) > 0.005;
  }
  out += full ? "(nd TRF" : "(nd";
  if (moved) {
    out += " (SLT";
    for (double v : m) {
      out += ' ';
      append_num(out, v);
    }
    out += ')';
    if (update_baseline) last_[slot] = m;
  }
}

void MonitorWriter::scene(const Eigen::Vector3d& ball, std::span<const MonitorRobot> robots,
                          bool full, bool update_baseline, std::string& out) {
  out += '(';
  // The first delta after a full state repeats every node's visibility (as the server does).
  const bool first_delta = !full && first_delta_;
  const std::string_view visible = first_delta ? " (setVisible 1)" : "";
  out += full ? detail::kStaticSceneFull : first_delta ? detail::kStaticSceneFirstDelta : detail::kStaticSceneDelta;
  std::size_t slot = 0;
  transform_node(Eigen::Isometry3d(Eigen::Translation3d(ball)), full, slot++, update_baseline, out);
  out += full ? "(nd StaticMesh (setVisible 1) (load models/soccerball.obj) (sSc 0.042 0.042 "
                "0.042)(resetMaterials soccerball_rcs-soccerball.png)))"
              : first_delta ? "(nd StaticMesh (setVisible 1)))" : "(nd StaticMesh))";
  for (const auto& robot : robots) {
    out += full ? "(nd TRF " : "(nd";  // the robot's group node (identity, never moves)
    if (full) out += kIdentity;
    // Bodies in the server's order (kNaoLooks), then any the recording does not have (toes).
    std::vector<const BodyPose*> ordered;
    for (const auto& l : kNaoLooks)
      for (const auto& part : robot.parts)
        if (part.name == l.name) ordered.push_back(&part);
    for (const auto& part : robot.parts)
      if (&look_of(part.name) == &kToeLook) ordered.push_back(&part);
    for (const BodyPose* part : ordered) {
      const PartLook& l = look_of(part->name);
      transform_node(part->pose, full, slot++, update_baseline, out);
      if (!full) {
        const std::string_view node = l.look == Look::Primitive ? "SMN" : "StaticMesh";
        if (l.look == Look::MeshRotated) out += "(nd";
        out += "(nd ";
        out += node;
        out += visible;
        out += ')';
        if (l.look == Look::MeshRotated) out += ')';
        if (l.name == "torso") out += first_delta ? "(nd(nd SMN (setVisible 0)))" : "(nd(nd SMN))";
        out += ')';
        continue;
      }
      if (l.look == Look::Primitive) {
        out += "(nd SMN (setVisible 1) (load ";
        out += l.load;
        out += ") (sSc ";
        if (&l == &kToeLook) {
          out += "0.08 0.03 0.01";
        } else if (l.name == "neck") {
          out += "1 1 1";
        } else {
          append_num(out, l.scale); out += ' '; append_num(out, l.scale); out += ' '; append_num(out, l.scale);
        }
        out += ") (sMat ";
        out += expand(l.materials, robot);
        out += "))";
      } else {
        if (l.look == Look::MeshRotated) {
          out += "(nd TRF ";
          out += kMeshRotation;
        }
        out += "(nd StaticMesh (setVisible 1) (load ";
        out += expand(l.load, robot);
        out += ") (sSc ";
        append_num(out, l.scale); out += ' '; append_num(out, l.scale); out += ' '; append_num(out, l.scale);
        out += ")(resetMaterials ";
        out += expand(l.materials, robot);
        out += "))";
        if (l.look == Look::MeshRotated) out += ')';
      }
      if (l.name == "torso") {
        out += "(nd TRF ";
        out += kIdentity;
        out += "(nd SMN (setVisible 0) (setTransparent) (load StdUnitCylinder 1 1) (sSc 0.2 0.2 0.02) (sMat matSelect)))";
      }
      out += ')';
    }
    out += ')';
  }
  out += ')';
  if (update_baseline) first_delta_ = full;
}

void MonitorWriter::write(const GameState& game, const Eigen::Vector3d& ball,
                          std::span<const MonitorRobot> robots, bool full, std::string& out) {
  bool same = sent_any_ && keys_.size() == robots.size();
  for (std::size_t i = 0; same && i < robots.size(); ++i) same = keys_[i] == robots[i].key;
  full = full || !same;
  keys_.clear();
  for (const auto& r : robots) keys_.push_back(r.key);
  sent_any_ = true;
  out.clear();
  game_predicates(game, full, out);
  out += full ? "(RSG 0 1)" : "(RDS 0 1)";
  scene(ball, robots, full, true, out);
}

void MonitorWriter::write_full(const GameState& game, const Eigen::Vector3d& ball,
                               std::span<const MonitorRobot> robots, std::string& out) {
  out.clear();
  // Game predicates of a full state list everything; the change trackers stay as they are.
  MonitorWriter scratch = *this;
  scratch.game_predicates(game, true, out);
  out += "(RSG 0 1)";
  scene(ball, robots, true, false, out);
}

}  // namespace gaitswarm::sim
