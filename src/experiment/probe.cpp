// `gaitswarm probe` (probe.hpp): one NAO connection, a line per simulated second, a summary.
#include "gaitswarm/experiment/probe.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "gaitswarm/simspark/connection.hpp"

namespace gaitswarm::experiment {

namespace {

namespace ss = gaitswarm::simspark;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double fz(const ss::Perception& p, ss::FootSensor f) {
  const auto& r = p.foot(f);
  return r ? r->force.z() : 0.0;
}

void print_line(const ss::Perception& p) {
  char buf[256];
  const double tilt = p.acc ? ss::tilt_from_acc(*p.acc) * kRadToDeg : std::nan("");
  std::snprintf(buf, sizeof buf, "t=%8.2f  pm=%-14s  tilt=%6.1f deg  FRP lf=%6.2f N rf=%6.2f N",
                p.time.value_or(0.0), p.game.play_mode.c_str(), tilt,
                fz(p, ss::FootSensor::LeftFoot), fz(p, ss::FootSensor::RightFoot));
  std::cout << buf;
  if (p.see && p.see->mypos) {
    std::snprintf(buf, sizeof buf, "  mypos=(%.2f, %.2f, %.2f)", p.see->mypos->x(), p.see->mypos->y(),
                  p.see->mypos->z());
    std::cout << buf;
  }
  std::cout << "\n";
}

}  // namespace

int run_probe(const ProbeOptions& o) {
  ss::ConnectionOptions c;
  c.host = o.host;
  c.port = static_cast<std::uint16_t>(o.port);
  c.robot_type = o.type;
  c.unum = o.unum;
  c.team_name = o.team;
  c.sync_mode = o.sync;
  c.read_timeout = std::chrono::milliseconds(o.timeout_ms);
  c.connect_timeout = std::chrono::milliseconds(o.timeout_ms);
  if (!o.beam.empty()) c.beam = ss::BeamCommand{o.beam[0], o.beam[1], o.beam[2] / kRadToDeg};

  std::unique_ptr<ss::TrainerConnection> trainer;
  if (o.monitor_port > 0) {
    ss::TrainerOptions t;
    t.host = o.host;
    t.port = static_cast<std::uint16_t>(o.monitor_port);
    trainer = std::make_unique<ss::TrainerConnection>(t);
    if (auto ec = trainer->connect()) {
      std::cerr << "gaitswarm probe: " << trainer->last_error() << "\n";
      return 1;
    }
  }

  ss::Connection conn(c);
  const auto wall0 = std::chrono::steady_clock::now();
  if (auto ec = conn.connect()) {
    std::cerr << "gaitswarm probe: " << conn.last_error() << "\n";
    return 1;
  }
  std::cout << "connected to " << o.host << ":" << o.port << " as unum " << conn.unum() << " ("
            << ss::team_side_name(*conn.side()) << "), robot type " << o.type
            << (o.sync ? ", sync mode" : ", real-time mode") << "\n";
  print_line(conn.last_perception());

  ss::Perception p;
  std::optional<double> t_first;
  std::optional<double> t_last;
  double max_tilt = 0.0;
  std::size_t see_frames = 0;
  std::size_t truth_frames = 0;  // See with mypos and myorien (training profile)
  std::size_t monitor_frames = 0;
  int frames = 0;
  int exit_code = 0;
  for (; frames < o.cycles; ++frames) {
    if (auto ec = conn.receive(p)) {
      std::cerr << "gaitswarm probe: " << conn.last_error() << "\n";
      exit_code = 1;
      break;
    }
    if (auto ec = conn.send({})) {  // (syn) in sync mode, nothing otherwise
      std::cerr << "gaitswarm probe: " << conn.last_error() << "\n";
      exit_code = 1;
      break;
    }
    if (trainer) monitor_frames += trainer->drain();
    if (p.time) {
      if (!t_first) t_first = p.time;
      // once per simulated second (50 cycles), on the frame whose time crosses a whole second
      if (t_last && std::floor(*p.time) != std::floor(*t_last)) print_line(p);
      t_last = p.time;
    }
    if (p.see) ++see_frames;
    if (p.see && p.see->mypos && p.see->myorien) ++truth_frames;
    if (p.acc) max_tilt = std::max(max_tilt, ss::tilt_from_acc(*p.acc));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  conn.disconnect();
  if (trainer) trainer->disconnect();

  const double sim_span = (t_first && t_last) ? *t_last - *t_first : 0.0;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "summary: %d frames, %zu with See, sim %.2f s in %.2f s wall (%.1fx real time), "
                "max tilt %.1f deg",
                frames, see_frames, sim_span, wall, wall > 0 ? sim_span / wall : 0.0,
                max_tilt * kRadToDeg);
  std::cout << buf;
  if (trainer) std::cout << ", " << monitor_frames << " monitor frames";
  std::cout << "\n";
  std::cout << "ground truth (mypos, myorien) in " << truth_frames << " of " << see_frames << " See frames"
            << (see_frames > 0 && truth_frames == 0 ? ": not the training profile (docs/rcssserver3d.md)" : "")
            << "; " << conn.elements_dropped() << " unusable elements dropped, " << conn.frames_skipped()
            << " undecodable frames skipped\n";
  return exit_code;
}

}  // namespace gaitswarm::experiment
