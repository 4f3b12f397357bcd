#include "sim/trace_replay.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "support/traces.hpp"

namespace gaitswarm::sim::testing {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kG = 9.81;

void skip_space(std::string_view s, std::size_t& i) {
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
}

Sexp parse_one(std::string_view s, std::size_t& i) {
  Sexp node;
  if (s[i] != '(') {
    const std::size_t start = i;
    while (i < s.size() && s[i] != '(' && s[i] != ')' && s[i] != ' ' && s[i] != '\t' && s[i] != '\n') ++i;
    node.atom = std::string(s.substr(start, i - start));
    return node;
  }
  ++i;  // '('
  for (;;) {
    skip_space(s, i);
    if (i >= s.size()) throw std::runtime_error("unbalanced S-expression");
    if (s[i] == ')') {
      ++i;
      return node;
    }
    node.items.push_back(parse_one(s, i));
  }
}

double num(const Sexp& s) { return std::stod(s.atom); }

std::array<double, 3> vec3(const Sexp& list) {
  if (list.items.size() < 4) throw std::runtime_error("expected 3 numbers in (" + list.head() + " ...)");
  return {num(list.items[1]), num(list.items[2]), num(list.items[3])};
}

const Sexp* child(const Sexp& list, std::string_view head) {
  for (const auto& it : list.items)
    if (it.head() == head) return &it;
  return nullptr;
}

/// Applies one agent message (`sent`) or trainer command to the World.
void apply_message(World& w, int robot, const std::string& text) {
  constexpr double kRad = std::numbers::pi / 180.0;
  for (const auto& e : parse_sexps(text)) {
    const std::string& h = e.head();
    if (h.empty() || h == "syn" || h == "scene" || h == "say") continue;
    if (h == "init") {
      w.place_robot(robot, {-14.2, 9.2, 0.4}, -90.0 * kRad);
    } else if (h == "beam" && e.items.size() >= 4) {
      w.place_robot(robot, {num(e.items[1]), num(e.items[2]), 0.4}, (num(e.items[3]) - 90.0) * kRad,
                    World::PlaceTiming::AfterSensors);
    } else if (h == "agent") {
      if (const Sexp* mv = child(e, "move"); mv != nullptr && mv->items.size() >= 5) {
        w.place_robot(robot, {num(mv->items[1]), num(mv->items[2]), num(mv->items[3])}, num(mv->items[4]) * kRad);
      } else if (const Sexp* pos = child(e, "pos"); pos != nullptr) {
        const auto p = vec3(*pos);
        w.translate_robot(robot, {p[0], p[1], p[2]});
      }
    } else if (e.items.size() == 2) {
      if (const auto joint = nao::joint_from_effector(h)) w.set_joint_velocity(robot, *joint, num(e.items[1]));
    }
  }
}

int scene_type(const std::string& sent) {
  for (const auto& e : parse_sexps(sent)) {
    if (e.head() != "scene") continue;
    if (e.items.size() >= 3) return std::stoi(e.items[2].atom);
    return 0;
  }
  throw std::runtime_error("connect record has no (scene ...)");
}

}  // namespace

const std::string& Sexp::head() const {
  static const std::string empty;
  if (items.empty() || !items.front().is_atom()) return empty;
  return items.front().atom;
}

std::vector<Sexp> parse_sexps(std::string_view text) {
  std::vector<Sexp> out;
  std::size_t i = 0;
  for (;;) {
    skip_space(text, i);
    if (i >= text.size()) return out;
    if (text[i] != '(') throw std::runtime_error("S-expression text outside a list");
    out.push_back(parse_one(text, i));
  }
}

FrameValues parse_frame(std::string_view frame) {
  FrameValues v;
  for (const auto& e : parse_sexps(frame)) {
    const std::string& h = e.head();
    if (h == "HJ") {
      const Sexp* n = child(e, "n");
      const Sexp* ax = child(e, "ax");
      if (n != nullptr && ax != nullptr) v.hj_deg[n->items.at(1).atom] = num(ax->items.at(1));
    } else if (h == "ACC") {
      v.acc = vec3(*child(e, "a"));
    } else if (h == "GYR") {
      v.gyr = vec3(*child(e, "rt"));
    } else if (h == "FRP") {
      FrameValues::Frp f;
      f.c = vec3(*child(e, "c"));
      f.f = vec3(*child(e, "f"));
      v.frp[child(e, "n")->items.at(1).atom] = f;
    } else if (h == "See") {
      if (const Sexp* p = child(e, "mypos")) v.mypos = vec3(*p);
      if (const Sexp* o = child(e, "myorien")) v.myorien_deg = num(o->items.at(1));
    }
  }
  return v;
}

std::vector<TraceRecord> load_trace(const std::string& path) {
  std::vector<TraceRecord> out;
  for (const auto& raw : gaitswarm::test::read_trace_file(path)) {
    TraceRecord r;
    r.cycle = raw.cycle;
    r.phase = raw.phase;
    if (raw.recv) r.recv = parse_frame(*raw.recv);
    r.sent = raw.sent.value_or("");
    r.trainer = raw.trainer.value_or("");
    out.push_back(std::move(r));
  }
  if (out.empty() || out.front().recv) throw std::runtime_error(path + ": first record must be the connect record");
  return out;
}

FrameValues sense_values(const World& w, int robot) {
  const RobotSense s = w.sense(robot);
  const auto& type = nao::robot_type(w.robot_type(robot));
  FrameValues v;
  for (const auto& info : nao::joints())
    if (type.has_joint(info.joint))
      v.hj_deg[std::string(info.perceptor)] = s.joint_angle[static_cast<std::size_t>(nao::index(info.joint))] * kDeg;
  v.acc = {s.acc.x(), s.acc.y(), s.acc.z()};
  v.gyr = {s.gyro.x() * kDeg, s.gyro.y() * kDeg, s.gyro.z() * kDeg};
  static const std::array<const char*, 4> names{"rf", "lf", "rf1", "lf1"};
  for (std::size_t f = 0; f < 4; ++f) {
    if (!s.feet[f].touching) continue;
    const auto& ff = s.feet[f];
    v.frp[names[f]] = {{ff.centre.x(), ff.centre.y(), ff.centre.z()}, {ff.force.x(), ff.force.y(), ff.force.z()}};
  }
  const auto& h = s.head.translation();
  v.mypos = std::array<double, 3>{h.x(), h.y(), h.z()};
  const Eigen::Vector3d fwd = s.head.linear().col(1);
  v.myorien_deg = std::atan2(fwd.y(), fwd.x()) * kDeg;
  return v;
}

ReplayResult replay_trace(const std::string& path, const WorldParams& params) {
  ReplayResult r;
  r.records = load_trace(path);
  r.robot_type = scene_type(r.records.front().sent);
  World w(params);
  const int robot = w.add_robot(r.robot_type);
  w.step();  // the step of the cycle that imported the robot; frame 0 follows the next one
  const std::size_t frames = r.records.size() - 1;
  for (std::size_t k = 0; k < frames; ++k) {
    if (k >= 2) {
      const TraceRecord& reply = r.records[k - 1];  // record of frame k-2
      if (!reply.trainer.empty()) apply_message(w, robot, reply.trainer);
      apply_message(w, robot, reply.sent);
    }
    w.step();
    r.sim.push_back(sense_values(w, robot));
  }
  return r;
}

double tilt_deg(const std::array<double, 3>& a) { return std::atan2(std::hypot(a[0], a[1]), a[2]) * kDeg; }

TraceErrors compare(const ReplayResult& r, int from, int to) {
  TraceErrors e;
  const int n = static_cast<int>(r.sim.size());
  if (to < 0 || to > n) to = n;
  double joint_sum = 0;
  long joint_count = 0;
  std::optional<std::array<double, 3>> last_rec_pos, last_sim_pos;
  for (int k = from; k < to; ++k) {
    const FrameValues& rec = *r.records[static_cast<std::size_t>(k + 1)].recv;
    const FrameValues& sim = r.sim[static_cast<std::size_t>(k)];
    ++e.frames;
    for (double v : sim.acc) e.finite = e.finite && std::isfinite(v);
    for (const auto& [name, deg] : sim.hj_deg) e.finite = e.finite && std::isfinite(deg);
    for (const auto& [name, deg] : rec.hj_deg) {
      const auto it = sim.hj_deg.find(name);
      if (it == sim.hj_deg.end()) continue;
      const double d = std::abs(it->second - deg);
      e.joint_max_deg = std::max(e.joint_max_deg, d);
      joint_sum += d;
      ++joint_count;
      if (d > 1.0 && e.first_joint_divergence < 0) e.first_joint_divergence = k;
    }
    for (int i = 0; i < 3; ++i)
      e.acc_max = std::max(e.acc_max, std::abs(sim.acc[static_cast<std::size_t>(i)] - rec.acc[static_cast<std::size_t>(i)]));
    const double rec_norm = std::hypot(rec.acc[0], rec.acc[1], rec.acc[2]);
    if (rec_norm > 0.8 * kG && rec_norm < 1.2 * kG)
      e.tilt_max_deg = std::max(e.tilt_max_deg, std::abs(tilt_deg(sim.acc) - tilt_deg(rec.acc)));
    for (const char* foot : {"rf", "lf", "rf1", "lf1"}) {
      const auto a = rec.frp.find(foot);
      const auto b = sim.frp.find(foot);
      const bool in_rec = a != rec.frp.end();
      const bool in_sim = b != sim.frp.end();
      if (in_rec != in_sim) {
        ++e.frp_presence_mismatch;
        continue;
      }
      if (!in_rec) continue;
      const double d = std::abs(b->second.f[2] - a->second.f[2]);
      e.frp_max_abs = std::max(e.frp_max_abs, d);
      if (d > std::max(1.0, 0.1 * std::abs(a->second.f[2]))) ++e.frp_out_of_tol;
      if (d > std::max(2.0, 0.2 * std::abs(a->second.f[2]))) ++e.frp_out_of_twice_tol;
    }
    if (rec.mypos && sim.mypos) {
      for (int i = 0; i < 3; ++i)
        e.mypos_max = std::max(e.mypos_max, std::abs((*sim.mypos)[static_cast<std::size_t>(i)] -
                                                     (*rec.mypos)[static_cast<std::size_t>(i)]));
      if (rec.myorien_deg && sim.myorien_deg) {
        double d = std::abs(*sim.myorien_deg - *rec.myorien_deg);
        if (d > 180) d = 360 - d;
        e.myorien_max_deg = std::max(e.myorien_max_deg, d);
      }
      const double t = (k - from) * nao::kCycle;
      if (k > 10 && !e.fall_rec_s && (*rec.mypos)[2] < 0.35) e.fall_rec_s = t;
      if (k > 10 && !e.fall_sim_s && (*sim.mypos)[2] < 0.35) e.fall_sim_s = t;
      last_rec_pos = rec.mypos;
      last_sim_pos = sim.mypos;
    }
  }
  e.joint_mean_deg = joint_count > 0 ? joint_sum / static_cast<double>(joint_count) : 0.0;
  if (last_rec_pos && last_sim_pos)
    e.final_pos_err = std::hypot((*last_sim_pos)[0] - (*last_rec_pos)[0], (*last_sim_pos)[1] - (*last_rec_pos)[1],
                                 (*last_sim_pos)[2] - (*last_rec_pos)[2]);
  return e;
}

}  // namespace gaitswarm::sim::testing
