// Agent effector commands: encoding (agent side) and decoding (simulator side), spec section 4.
#include "gaitswarm/simspark/command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "simspark/detail/wire.hpp"

namespace gaitswarm::simspark {
namespace {

using detail::kDegToRad;
using detail::kRadToDeg;

bool is_plain_token(std::string_view s) noexcept {
  if (s.empty()) return false;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u >= 0x7F || c == '(' || c == ')') return false;
  }
  return true;
}

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + " is not a finite number");
}

struct Encoder {
  std::string& out;
  int robot_type;

  void operator()(const SceneCommand& c) const {
    if (!is_plain_token(c.path)) throw std::invalid_argument("scene path is empty or has spaces/parentheses");
    out += "(scene ";
    out += c.path;
    if (c.robot_type) {
      out += ' ';
      detail::append_int(out, *c.robot_type);
    }
    out += ')';
  }
  void operator()(const InitCommand& c) const {
    if (!is_plain_token(c.team_name))
      throw std::invalid_argument("team name '" + c.team_name + "' is empty or has spaces/parentheses");
    if (c.unum < 0 || c.unum > 11) throw std::invalid_argument("unum must be 0..11");
    out += "(init (unum ";
    detail::append_int(out, c.unum);
    out += ")(teamname ";
    out += c.team_name;
    out += "))";
  }
  void operator()(const BeamCommand& c) const {
    require_finite(c.x, "beam x");
    require_finite(c.y, "beam y");
    require_finite(c.yaw, "beam yaw");
    out += "(beam ";
    append_number(out, c.x);
    out += ' ';
    append_number(out, c.y);
    out += ' ';
    append_number(out, c.yaw * kRadToDeg);
    out += ')';
  }
  void operator()(const JointVelocityCommand& c) const {
    const nao::RobotType& t = nao::robot_type(robot_type);
    if (!t.has_joint(c.joint))
      throw std::invalid_argument("robot type " + std::to_string(robot_type) + " has no joint " +
                                  std::string(nao::info(c.joint).effector));
    require_finite(c.velocity, "joint velocity");
    const double vmax = t.max_speed(c.joint);
    out += '(';
    out += nao::info(c.joint).effector;
    out += ' ';
    append_number(out, std::clamp(c.velocity, -vmax, vmax));
    out += ')';
  }
  void operator()(const SayCommand& c) const {
    if (auto err = say_message_error(c.message)) throw std::invalid_argument(*err);
    out += "(say ";
    out += c.message;
    out += ')';
  }
  void operator()(const SynCommand&) const { out += "(syn)"; }
  void operator()(const PassCommand&) const { out += "(pass)"; }
};

// ---------------------------------------------------------------- decoding

struct Decoder {
  AgentMessage& out;

  void invalid(SexpNode pred, std::string reason) const {
    out.invalid.push_back({std::string(pred.head()), std::move(reason), pred.offset()});
  }

  void scene(SexpNode pred) const {
    const SexpNode path = pred.first().next();
    if (!path.is_atom()) return invalid(pred, "scene needs a path");
    SceneCommand c;
    c.path.assign(path.atom());
    c.robot_type.reset();
    if (const SexpNode t = path.next()) {
      const auto v = parse_int(t.atom());
      if (!v) return invalid(pred, "scene robot type is not an integer");
      c.robot_type = *v;
    }
    out.commands.emplace_back(std::move(c));
  }
  void init(SexpNode pred) const {
    InitCommand c;
    bool has_team = false;
    for (SexpNode s = pred.first().next(); s; s = s.next()) {
      if (!s.is_list()) continue;
      const SexpNode v = s.first().next();
      if (s.head() == "unum") {
        const auto u = parse_int(v.atom());
        if (!u) return invalid(pred, "init unum is not an integer");
        c.unum = *u;
      } else if (s.head() == "teamname") {
        if (!v.is_atom()) return invalid(pred, "init teamname is missing");
        c.team_name.assign(v.atom());
        has_team = true;
      }
    }
    if (!has_team) return invalid(pred, "init without teamname");
    out.commands.emplace_back(std::move(c));
  }
  void beam(SexpNode pred) const {
    double v[3];
    SexpNode a = pred.first().next();
    for (double& x : v) {
      const auto d = parse_double(a.atom());
      if (!d) return invalid(pred, "beam needs three finite numbers");
      x = *d;
      a = a.next();
    }
    out.commands.emplace_back(BeamCommand{v[0], v[1], v[2] * kDegToRad});
  }
  void say(SexpNode pred) const {
    const SexpNode m = pred.first().next();
    if (!m.is_atom() || m.next()) return invalid(pred, "say needs exactly one word");
    if (auto err = say_message_error(m.atom())) return invalid(pred, *err);
    out.commands.emplace_back(SayCommand{std::string(m.atom())});
  }
  void joint(SexpNode pred, nao::Joint j) const {
    const SexpNode a = pred.first().next();
    const auto v = parse_double(a.atom());
    if (!v || a.next()) return invalid(pred, "joint velocity needs one finite number");
    out.commands.emplace_back(JointVelocityCommand{j, *v});
  }
};

}  // namespace

void append_number(std::string& out, double v) {
  char buf[400];
  int n = std::snprintf(buf, sizeof buf, "%.4f", v);
  if (n <= 0) return;
  std::size_t len = std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buf - 1);
  std::string_view s(buf, len);
  if (s.find('.') != std::string_view::npos) {
    while (s.back() == '0') s.remove_suffix(1);
    if (s.back() == '.') s.remove_suffix(1);
  }
  if (s.empty() || s == "-0") s = "0";
  out += s;
}

std::optional<std::string> say_message_error(std::string_view message) {
  if (message.empty()) return "say message is empty";
  if (message.size() > kMaxSayLength)
    return "say message has " + std::to_string(message.size()) + " characters, at most " +
           std::to_string(kMaxSayLength) + " are allowed";
  for (std::size_t i = 0; i < message.size(); ++i) {
    const auto c = static_cast<unsigned char>(message[i]);
    if (c < 0x21 || c > 0x7E || c == '(' || c == ')') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      return "say message character " + std::to_string(i) + " (" + hex +
             ") is not allowed: only printable ASCII 0x21-0x7E without parentheses";
    }
  }
  return std::nullopt;
}

SceneCommand SceneCommand::for_type(int type) {
  (void)nao::robot_type(type);  // throws std::out_of_range
  SceneCommand c;
  if (type == 0) {
    c.path = std::string(kNaoScenePath);
  } else {
    c.path = std::string(kNaoHeteroScenePath);
    c.robot_type = type;
  }
  return c;
}

std::optional<int> SceneCommand::effective_type() const noexcept {
  if (path == kNaoScenePath) return robot_type.value_or(0) == 0 ? std::optional(0) : std::nullopt;
  if (path == kNaoHeteroScenePath) {
    const int t = robot_type.value_or(0);
    if (t >= 0 && t < nao::kRobotTypeCount) return t;
  }
  return std::nullopt;
}

void append_command(std::string& out, const AgentCommand& cmd, int robot_type) {
  std::visit(Encoder{out, robot_type}, cmd);
}

std::string encode_commands(std::span<const AgentCommand> cmds, int robot_type) {
  std::string out;
  for (const auto& c : cmds) append_command(out, c, robot_type);
  return out;
}

Status decode_agent_message(std::string_view text, AgentMessage& out, SexpDocument& doc) {
  const Decoder d{out};
  return detail::decode_each(text, out, doc, [&](SexpNode pred, std::string_view h) {
    if (h == "syn") {
      out.commands.emplace_back(SynCommand{});
    } else if (auto j = detail::joint_from_effector_name(h)) {
      d.joint(pred, *j);
    } else if (h == "beam") {
      d.beam(pred);
    } else if (h == "scene") {
      d.scene(pred);
    } else if (h == "init") {
      d.init(pred);
    } else if (h == "say") {
      d.say(pred);
    } else if (h == "pass") {
      out.commands.emplace_back(PassCommand{});
    } else {
      return false;
    }
    return true;
  });
}

Expected<AgentMessage> parse_agent_message(std::string_view text) {
  return detail::parse_with<AgentMessage>(text, [](std::string_view t, AgentMessage& m, SexpDocument& d) { return decode_agent_message(t, m, d); });
}

}  // namespace gaitswarm::simspark
