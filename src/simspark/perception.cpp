// Decoding of server sense messages into Perception (spec section 3).
#include "gaitswarm/simspark/perception.hpp"

#include <algorithm>
#include <cmath>

#include "simspark/detail/wire.hpp"

namespace gaitswarm::simspark {
namespace {

using detail::kDegToRad;

// Reads exactly `n` numbers from the atoms following `first` (inclusive). `first` may be null.
Status read_numbers(SexpNode first, double* out, int n, std::size_t parent_offset) {
  SexpNode a = first;
  for (int i = 0; i < n; ++i) {
    if (!a) return {Errc::missing_field, parent_offset};
    if (!a.is_atom()) return {Errc::bad_structure, a.offset()};
    const auto v = parse_double(a.atom());
    if (!v) return {Errc::bad_number, a.offset()};
    out[i] = *v;
    a = a.next();
  }
  return {};
}

Status read_vec3(SexpNode list, Eigen::Vector3d& v, double scale = 1.0) {
  double x[3];
  if (Status s = read_numbers(list.first().next(), x, 3, list.offset())) return s;
  v = Eigen::Vector3d(x[0] * scale, x[1] * scale, x[2] * scale);
  return {};
}

Status read_int(SexpNode atom, std::size_t parent_offset, int& out) {
  if (!atom) return {Errc::missing_field, parent_offset};
  if (!atom.is_atom()) return {Errc::bad_structure, atom.offset()};
  const auto v = parse_int(atom.atom());
  if (!v) return {Errc::bad_number, atom.offset()};
  out = *v;
  return {};
}

// (pol D A E) -> Polar with angles in rad.
Status read_polar(SexpNode pol, Polar& p) {
  if (!pol.is_list() || pol.head() != "pol") return {Errc::bad_structure, pol.offset()};
  double x[3];
  if (Status s = read_numbers(pol.first().next(), x, 3, pol.offset())) return s;
  p = Polar{x[0], x[1] * kDegToRad, x[2] * kDegToRad};
  return {};
}

Status decode_time(SexpNode pred, Perception& out) {
  for (SexpNode c = pred.first().next(); c; c = c.next()) {
    if (c.is_list() && c.head() == "now") {
      double t = 0.0;
      if (Status s = read_numbers(c.first().next(), &t, 1, c.offset())) return s;
      out.time = t;
    }
  }
  return {};
}

Status decode_gs(SexpNode pred, Perception& out) {
  GameState& g = out.game;
  out.has_game = true;
  for (SexpNode c = pred.first().next(); c; c = c.next()) {
    if (!c.is_list()) continue;
    const std::string_view h = c.head();
    const SexpNode v = c.first().next();
    if (h == "unum") {
      int u = 0;
      if (Status s = read_int(v, c.offset(), u)) return s;
      g.unum = u;
    } else if (h == "team") {
      const std::string_view t = v.atom();
      if (t == "left") {
        g.team = TeamSide::Left;
      } else if (t == "right") {
        g.team = TeamSide::Right;
      } else {
        out.note_dropped({Errc::bad_value, c.offset()});  // an unknown side: the field is dropped
      }
    } else if (h == "sl" || h == "sr") {
      int score = 0;
      if (Status s = read_int(v, c.offset(), score)) return s;
      (h == "sl" ? g.score_left : g.score_right) = score;
    } else if (h == "t") {
      double t = 0.0;
      if (Status s = read_numbers(v, &t, 1, c.offset())) return s;
      g.game_time = t;
    } else if (h == "pm") {
      if (!v.is_atom()) return {Errc::missing_field, c.offset()};
      g.play_mode.assign(v.atom());
    }
  }
  return {};
}

// (hear [TEAM] TIME self|DIR MSG). Malformed content is reported to the caller, which drops the
// entry (a message is never worth the frame).
Status decode_hear(SexpNode pred, Perception& out) {
  SexpNode a[4];
  std::size_t n = 0;
  for (SexpNode c = pred.first().next(); c; c = c.next()) {
    if (!c.is_atom()) return {Errc::bad_structure, c.offset()};
    if (n == 4) return {Errc::bad_structure, c.offset()};
    a[n++] = c;
  }
  if (n < 3) return {Errc::missing_field, pred.offset()};
  Heard h;
  std::size_t i = 0;
  if (n == 4) h.team = std::string(a[i++].atom());
  const auto t = parse_double(a[i].atom());
  if (!t) return {Errc::bad_number, a[i].offset()};
  h.game_time = *t;
  ++i;
  if (a[i].atom() == "self") {
    h.self = true;
  } else {
    const auto d = parse_double(a[i].atom());
    if (!d) return {Errc::bad_number, a[i].offset()};
    h.direction = *d * kDegToRad;
  }
  ++i;
  h.message.assign(a[i].atom());
  out.heard.push_back(std::move(h));
  return {};
}

// (GYR (n torso) (rt X Y Z)) / (ACC (n torso) (a X Y Z))
Status decode_torso_vec(SexpNode pred, std::string_view key, double scale,
                        std::optional<Eigen::Vector3d>& dst) {
  for (SexpNode c = pred.first().next(); c; c = c.next()) {
    if (c.is_list() && c.head() == key) {
      Eigen::Vector3d v;
      if (Status s = read_vec3(c, v, scale)) return s;
      dst = v;
      return {};
    }
  }
  return {Errc::missing_field, pred.offset()};
}

Status decode_hj(SexpNode pred, Perception& out) {
  std::optional<nao::Joint> joint;
  std::optional<double> ax;
  for (SexpNode c = pred.first().next(); c; c = c.next()) {
    if (!c.is_list()) continue;
    const std::string_view h = c.head();
    if (h == "n") {
      joint = detail::joint_from_hj(c.first().next().atom());
      if (!joint) return {};  // a joint this model does not know: skipped like an unknown predicate
    } else if (h == "ax") {
      double v = 0.0;
      if (Status s = read_numbers(c.first().next(), &v, 1, c.offset())) return s;
      ax = v;
    }
  }
  if (!joint || !ax) return {Errc::missing_field, pred.offset()};
  out.set_angle(*joint, *ax * kDegToRad);
  return {};
}

std::optional<FootSensor> foot_from_name(std::string_view n) noexcept {
  if (n == "rf") return FootSensor::RightFoot;
  if (n == "lf") return FootSensor::LeftFoot;
  if (n == "rf1") return FootSensor::RightToe;
  if (n == "lf1") return FootSensor::LeftToe;
  return std::nullopt;
}

Status decode_frp(SexpNode pred, Perception& out) {
  std::optional<FootSensor> foot;
  ForceResistance r;
  bool has_c = false;
  bool has_f = false;
  for (SexpNode c = pred.first().next(); c; c = c.next()) {
    if (!c.is_list()) continue;
    const std::string_view h = c.head();
    if (h == "n") {
      foot = foot_from_name(c.first().next().atom());
      if (!foot) return {};  // unknown sensor: skipped
    } else if (h == "c") {
      if (Status s = read_vec3(c, r.center)) return s;
      has_c = true;
    } else if (h == "f") {
      if (Status s = read_vec3(c, r.force)) return s;
      has_f = true;
    }
  }
  if (!foot || !has_c || !has_f) return {Errc::missing_field, pred.offset()};
  out.frp[static_cast<std::size_t>(*foot)] = r;
  return {};
}

std::optional<Landmark> landmark_from_name(std::string_view n) noexcept {
  if (n.size() == 1) return n[0] == 'B' ? std::optional(Landmark::Ball) : std::nullopt;
  if (n.size() != 3 || (n[0] != 'F' && n[0] != 'G') || (n[1] != '1' && n[1] != '2') ||
      (n[2] != 'L' && n[2] != 'R'))
    return std::nullopt;
  const int base = n[0] == 'F' ? 0 : 4;
  const int side = n[2] == 'L' ? 0 : 2;
  return static_cast<Landmark>(base + side + (n[1] - '1'));
}

std::optional<BodyPart> part_from_name(std::string_view n) noexcept {
  if (n == "head") return BodyPart::Head;
  if (n == "rlowerarm") return BodyPart::RLowerArm;
  if (n == "llowerarm") return BodyPart::LLowerArm;
  if (n == "rfoot") return BodyPart::RFoot;
  if (n == "lfoot") return BodyPart::LFoot;
  return std::nullopt;
}

Status decode_player(SexpNode entry, Vision& v) {
  SeenPlayer p;
  bool has_team = false;
  bool has_id = false;
  for (SexpNode c = entry.first().next(); c; c = c.next()) {
    if (!c.is_list()) continue;
    const std::string_view h = c.head();
    if (h == "team") {
      if (!c.first().next().is_atom()) return {Errc::missing_field, c.offset()};
      p.team.assign(c.first().next().atom());
      has_team = true;
    } else if (h == "id") {
      if (Status s = read_int(c.first().next(), c.offset(), p.id)) return s;
      has_id = true;
    } else if (const auto part = part_from_name(h)) {
      if (p.part_count == kBodyPartCount) return {Errc::too_many_items, c.offset()};
      SeenPart& sp = p.parts[static_cast<std::size_t>(p.part_count)];
      sp.part = *part;
      if (Status s = read_polar(c.first().next(), sp.pol)) return s;
      ++p.part_count;
    }
  }
  if (!has_team || !has_id) return {Errc::missing_field, entry.offset()};
  v.objects.emplace_back(std::move(p));
  return {};
}

// One See element into `v`. An error here concerns this element only: decode_see drops it.
Status decode_see_item(SexpNode c, Vision& v) {
  const std::string_view h = c.head();
  if (const auto lm = landmark_from_name(h)) {
    SeenLandmark s{*lm, {}};
    if (Status st = read_polar(c.first().next(), s.pol)) return st;
    v.objects.emplace_back(s);
  } else if (h == "P") {
    return decode_player(c, v);
  } else if (h == "L") {
    SeenLine l;
    const SexpNode a = c.first().next();
    if (!a || !a.next()) return {Errc::missing_field, c.offset()};
    if (Status st = read_polar(a, l.begin)) return st;
    if (Status st = read_polar(a.next(), l.end)) return st;
    v.lines.push_back(l);
  } else if (h == "mypos" || h == "ballpos") {
    Eigen::Vector3d p;
    if (Status st = read_vec3(c, p)) return st;
    (h == "mypos" ? v.mypos : v.ballpos) = p;
  } else if (h == "myorien") {
    double deg = 0.0;
    if (Status st = read_numbers(c.first().next(), &deg, 1, c.offset())) return st;
    v.myorien = deg * kDegToRad;
  }
  return {};
}

// See: a vision object, line or ground-truth entry with a non-finite or unusable value is dropped
// alone (counted in Perception::dropped), never the frame: rcssserver3d 0.7.3 sends
// `(pol nan nan nan)` for a line endpoint on some vision cycles while a robot walks
// (fixtures messages/vision_nan_line.txt).
Status decode_see(SexpNode pred, Perception& out) {
  if (!out.see) {
    out.see.emplace();
  } else {
    out.see->clear();
  }
  Vision& v = *out.see;
  for (SexpNode c = pred.first().next(); c; c = c.next()) {
    if (!c.is_list()) continue;
    if (Status st = decode_see_item(c, v)) out.note_dropped(st);
  }
  return {};
}

}  // namespace

Status decode_perception(std::string_view text, Perception& out, SexpDocument& doc) {
  out.clear();
  if (Status s = doc.parse(text)) return s;
  bool saw_see = false;
  for (SexpNode pred : doc) {
    if (!pred.is_list()) continue;
    const std::string_view h = pred.head();
    Status s;
    if (h == "HJ") {
      s = decode_hj(pred, out);
    } else if (h == "time") {
      s = decode_time(pred, out);
    } else if (h == "GS") {
      s = decode_gs(pred, out);
    } else if (h == "GYR") {
      s = decode_torso_vec(pred, "rt", kDegToRad, out.gyro);
    } else if (h == "ACC") {
      s = decode_torso_vec(pred, "a", 1.0, out.acc);
    } else if (h == "FRP") {
      s = decode_frp(pred, out);
    } else if (h == "See") {
      saw_see = true;
      s = decode_see(pred, out);
    } else if (h == "hear") {
      if (Status hs = decode_hear(pred, out)) out.note_dropped(hs);
    }
    if (s) return s;
  }
  if (!saw_see) out.see.reset();
  return {};
}

Expected<Perception> parse_perception(std::string_view text) {
  SexpDocument doc;
  Perception p;
  if (Status s = decode_perception(text, p, doc)) return s;
  return p;
}

void Vision::clear() {
  objects.clear();
  mypos.reset();
  myorien.reset();
  ballpos.reset();
  lines.clear();
}

const Polar* Vision::find(Landmark l) const noexcept {
  for (const auto& o : objects)
    if (const auto* s = std::get_if<SeenLandmark>(&o); s != nullptr && s->id == l) return &s->pol;
  return nullptr;
}

const Polar* SeenPlayer::find(BodyPart b) const noexcept {
  for (int i = 0; i < part_count; ++i)
    if (parts[static_cast<std::size_t>(i)].part == b) return &parts[static_cast<std::size_t>(i)].pol;
  return nullptr;
}

void Perception::clear() {
  time.reset();
  game.unum.reset();
  game.team.reset();
  game.score_left.reset();
  game.score_right.reset();
  game.game_time.reset();
  game.play_mode.clear();
  has_game = false;
  heard.clear();
  gyro.reset();
  acc.reset();
  joint_angle.fill(0.0);
  joint_present.fill(false);
  for (auto& f : frp) f.reset();
  dropped = 0;
  first_dropped = {};
  if (see) see->clear();  // keeps capacity; reset by the decoder if the frame has no See
}

int Perception::joint_count() const noexcept {
  int n = 0;
  for (bool b : joint_present) n += b ? 1 : 0;
  return n;
}

double tilt_from_acc(const Eigen::Vector3d& acc) noexcept {
  const double norm = acc.norm();
  if (norm <= 0.0) return 0.0;
  return std::acos(std::clamp(acc.z() / norm, -1.0, 1.0));
}

}  // namespace gaitswarm::simspark
