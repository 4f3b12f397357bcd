// Trainer (monitor-port) commands and monitor frame headers, spec section 8.
#include "gaitswarm/simspark/trainer.hpp"

#include <cmath>
#include <stdexcept>

#include "simspark/detail/wire.hpp"

namespace gaitswarm::simspark {
namespace {

using detail::kDegToRad;
using detail::kRadToDeg;

void finite(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) throw std::invalid_argument(std::string(what) + " is not finite");
}

void append_vec(std::string& out, const char* key, const Eigen::Vector3d& v) {
  out += '(';
  out += key;
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    append_number(out, v[i]);
  }
  out += ')';
}

void append_who(std::string& out, const PlayerRef& who) {
  if (who.unum) {
    out += " (unum ";
    detail::append_int(out, *who.unum);
    out += ')';
  }
  if (who.team) {
    out += " (team ";
    out += team_word_name(*who.team);
    out += ')';
  }
}

void append_agent_head(std::string& out, int unum, TeamWord team) {
  out += "(agent (unum ";
  detail::append_int(out, unum);
  out += ") (team ";
  out += team_word_name(team);
  out += ") ";
}

struct Encoder {
  std::string& out;
  void operator()(const AgentPosCommand& c) const {
    finite(c.pos, "agent pos");
    append_agent_head(out, c.unum, c.team);
    append_vec(out, "pos", c.pos);
    out += ')';
  }
  void operator()(const AgentMoveCommand& c) const {
    finite(c.pos, "agent move position");
    if (!std::isfinite(c.yaw)) throw std::invalid_argument("agent move yaw is not finite");
    append_agent_head(out, c.unum, c.team);
    out += "(move";
    for (int i = 0; i < 3; ++i) {
      out += ' ';
      append_number(out, c.pos[i]);
    }
    out += ' ';
    append_number(out, c.yaw * kRadToDeg);
    out += "))";
  }
  void operator()(const BallCommand& c) const {
    if (!c.pos && !c.vel) throw std::invalid_argument("ball command needs pos or vel");
    out += "(ball";
    if (c.pos) {
      finite(*c.pos, "ball pos");
      out += ' ';
      append_vec(out, "pos", *c.pos);
    }
    if (c.vel) {
      finite(*c.vel, "ball vel");
      out += ' ';
      append_vec(out, "vel", *c.vel);
    }
    out += ')';
  }
  void operator()(const PlayModeCommand& c) const {
    out += "(playMode ";
    out += play_mode_name(c.mode);
    out += ')';
  }
  void operator()(const KickOffCommand& c) const {
    out += "(kickOff ";
    out += team_word_name(c.team);
    out += ')';
  }
  void operator()(const DropBallCommand&) const { out += "(dropBall)"; }
  void operator()(const SelectCommand& c) const {
    out += "(select";
    append_who(out, c.who);
    out += ')';
  }
  void operator()(const KillCommand& c) const {
    out += "(kill";
    append_who(out, c.who);
    out += ')';
  }
  void operator()(const ReposCommand& c) const {
    out += "(repos";
    append_who(out, c.who);
    out += ')';
  }
  void operator()(const TimeCommand& c) const {
    if (!std::isfinite(c.time) || c.time < 0.0) throw std::invalid_argument("time must be >= 0");
    out += "(time ";
    append_number(out, c.time);
    out += ')';
  }
  void operator()(const ScoreCommand& c) const {
    if (c.left < 0 || c.right < 0) throw std::invalid_argument("scores must be >= 0");
    out += "(score (left ";
    detail::append_int(out, c.left);
    out += ") (right ";
    detail::append_int(out, c.right);
    out += "))";
  }
  void operator()(const ReqFullStateCommand&) const { out += "(reqfullstate)"; }
  void operator()(const KillSimCommand&) const { out += "(killsim)"; }
};

// Reads n numbers following the head of `list`; false if missing or not finite.
bool numbers(SexpNode list, double* v, int n) {
  SexpNode a = list.first().next();
  for (int i = 0; i < n; ++i) {
    const auto d = parse_double(a.atom());
    if (!d) return false;
    v[i] = *d;
    a = a.next();
  }
  return true;
}

struct Decoder {
  TrainerMessage& out;

  void invalid(SexpNode pred, std::string reason) const {
    out.invalid.push_back({std::string(pred.head()), std::move(reason), pred.offset()});
  }

  // Reads (unum N) (team T) sub-lists; false on a malformed unum.
  static bool who(SexpNode pred, PlayerRef& w) {
    for (SexpNode s = pred.first().next(); s; s = s.next()) {
      if (!s.is_list()) continue;
      if (s.head() == "unum") {
        const auto u = parse_int(s.first().next().atom());
        if (!u) return false;
        w.unum = *u;
      } else if (s.head() == "team") {
        w.team = parse_team_word(s.first().next().atom());
      }
    }
    return true;
  }

  void agent(SexpNode pred) const {
    PlayerRef w;
    if (!who(pred, w)) return invalid(pred, "agent unum is not an integer");
    for (SexpNode s = pred.first().next(); s; s = s.next()) {
      if (!s.is_list()) continue;
      if (s.head() == "pos") {
        double v[3];
        if (!numbers(s, v, 3)) return invalid(pred, "agent pos needs three finite numbers");
        if (!w.unum) return invalid(pred, "agent pos needs a unum");
        out.commands.emplace_back(AgentPosCommand{*w.unum, w.team.value_or(TeamWord::None),
                                                  Eigen::Vector3d(v[0], v[1], v[2])});
        return;
      }
      if (s.head() == "move") {
        double v[4];
        if (!numbers(s, v, 4)) return invalid(pred, "agent move needs four finite numbers");
        if (!w.unum) return invalid(pred, "agent move needs a unum");
        out.commands.emplace_back(AgentMoveCommand{*w.unum, w.team.value_or(TeamWord::None),
                                                   Eigen::Vector3d(v[0], v[1], v[2]),
                                                   v[3] * kDegToRad});
        return;
      }
    }
    out.unknown.push_back({"agent", pred.offset()});  // (agent), battery, temperature
  }
  void ball(SexpNode pred) const {
    BallCommand c;
    for (SexpNode s = pred.first().next(); s; s = s.next()) {
      if (!s.is_list()) continue;
      double v[3];
      if (s.head() != "pos" && s.head() != "vel") continue;
      if (!numbers(s, v, 3)) return invalid(pred, "ball pos/vel needs three finite numbers");
      (s.head() == "pos" ? c.pos : c.vel) = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if (!c.pos && !c.vel) return invalid(pred, "ball needs pos or vel");
    out.commands.emplace_back(c);
  }
  void play_mode(SexpNode pred) const {
    const auto m = parse_play_mode(pred.first().next().atom());
    if (!m) return invalid(pred, "unknown play mode");
    out.commands.emplace_back(PlayModeCommand{*m});
  }
  void time(SexpNode pred) const {
    double t = 0.0;
    if (!numbers(pred, &t, 1) || t < 0.0) return invalid(pred, "time needs a number >= 0");
    out.commands.emplace_back(TimeCommand{t});
  }
  void score(SexpNode pred) const {
    ScoreCommand c;
    for (SexpNode s = pred.first().next(); s; s = s.next()) {
      if (!s.is_list() || (s.head() != "left" && s.head() != "right")) continue;
      const auto v = parse_int(s.first().next().atom());
      if (!v || *v < 0) return invalid(pred, "score needs integers >= 0");
      (s.head() == "left" ? c.left : c.right) = *v;
    }
    out.commands.emplace_back(c);
  }
};

}  // namespace

std::string_view team_word_name(TeamWord t) noexcept {
  switch (t) {
    case TeamWord::Left: return "Left";
    case TeamWord::Right: return "Right";
    case TeamWord::None: break;
  }
  return "None";
}

TeamWord parse_team_word(std::string_view w) noexcept {
  if (w == "Left") return TeamWord::Left;
  if (w == "Right") return TeamWord::Right;
  return TeamWord::None;
}

void append_trainer_command(std::string& out, const TrainerCommand& cmd) {
  std::visit(Encoder{out}, cmd);
}

std::string encode_trainer_commands(std::span<const TrainerCommand> cmds) {
  std::string out;
  for (const auto& c : cmds) append_trainer_command(out, c);
  return out;
}

Status decode_trainer_message(std::string_view text, TrainerMessage& out, SexpDocument& doc) {
  const Decoder d{out};
  return detail::decode_each(text, out, doc, [&](SexpNode pred, std::string_view h) {
    if (h == "agent") {
      d.agent(pred);
    } else if (h == "ball") {
      d.ball(pred);
    } else if (h == "playMode") {
      d.play_mode(pred);
    } else if (h == "kickOff") {
      out.commands.emplace_back(KickOffCommand{parse_team_word(pred.first().next().atom())});
    } else if (h == "dropBall") {
      out.commands.emplace_back(DropBallCommand{});
    } else if (h == "select" || h == "kill" || h == "repos") {
      PlayerRef w;
      if (!Decoder::who(pred, w)) {
        d.invalid(pred, "unum is not an integer");
      } else if (h == "select") {
        out.commands.emplace_back(SelectCommand{w});
      } else if (h == "kill") {
        out.commands.emplace_back(KillCommand{w});
      } else {
        out.commands.emplace_back(ReposCommand{w});
      }
    } else if (h == "time") {
      d.time(pred);
    } else if (h == "score") {
      d.score(pred);
    } else if (h == "reqfullstate") {
      out.commands.emplace_back(ReqFullStateCommand{});
    } else if (h == "killsim") {
      out.commands.emplace_back(KillSimCommand{});
    } else {
      return false;
    }
    return true;
  });
}

Expected<TrainerMessage> parse_trainer_message(std::string_view text) {
  return detail::parse_with<TrainerMessage>(text, [](std::string_view t, TrainerMessage& m, SexpDocument& d) { return decode_trainer_message(t, m, d); });
}

Status decode_monitor_header(std::string_view text, MonitorHeader& out, SexpDocument& doc) {
  out = MonitorHeader{};
  if (Status s = doc.parse(text)) return s;
  const SexpNode state = doc.first_root();
  if (!state.is_list()) return {Errc::bad_structure, 0};
  for (SexpNode p = state.first(); p; p = p.next()) {
    if (!p.is_list()) continue;
    const std::string_view h = p.head();
    const std::string_view v = p.first().next().atom();
    auto int_field = [&](std::optional<int>& dst) -> Status {
      const auto i = parse_int(v);
      if (!i) return {Errc::bad_number, p.offset()};
      dst = *i;
      return {};
    };
    Status s;
    if (h == "time") {
      const auto t = parse_double(v);
      if (!t) return {Errc::bad_number, p.offset()};
      out.time = *t;
    } else if (h == "play_mode") {
      s = int_field(out.play_mode);
    } else if (h == "half") {
      s = int_field(out.half);
    } else if (h == "score_left") {
      s = int_field(out.score_left);
    } else if (h == "score_right") {
      s = int_field(out.score_right);
    } else if (h == "team_left") {
      out.team_left = std::string(v);
    } else if (h == "team_right") {
      out.team_right = std::string(v);
    }
    if (s) return s;
  }
  const SexpNode kind = state.next();
  out.full_state = kind.is_list() && kind.head() == "RSG";
  return {};
}

}  // namespace gaitswarm::simspark
