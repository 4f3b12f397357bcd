#include "gaitswarm/fitness/protocol.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "gaitswarm/common/rng.hpp"

namespace gaitswarm::fitness {

namespace {
double deg(double rad) { return rad * 180.0 / std::numbers::pi; }
std::string fmt(double v, int prec) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}
}  // namespace

EpisodeGoal protocol_goal(const ProtocolParams& p, double angle) {
  EpisodeGoal g;
  g.time_limit = p.time_limit;
  if (p.protocol == Protocol::Straight) {
    g.kind = EpisodeGoal::Kind::Straight;
    g.distance = p.distance;
  } else {
    g.kind = EpisodeGoal::Kind::Targets;
    g.relative_targets = true;
    g.targets = {Eigen::Vector2d(p.turn_distance * std::cos(angle), p.turn_distance * std::sin(angle))};
  }
  return g;
}

Eigen::Vector3d protocol_start(const ProtocolParams& p) {
  return p.protocol == Protocol::Straight ? p.straight_start : p.turn_start;
}

ProtocolParams protocol_params(Protocol protocol, int trials, const std::vector<double>& angles_deg, double distance,
                               double time_limit, std::uint64_t seed) {
  ProtocolParams p;
  p.protocol = protocol;
  p.trials = trials;
  p.angles.clear();
  for (const double a : angles_deg) p.angles.push_back(a * std::numbers::pi / 180.0);
  p.distance = p.turn_distance = distance;
  p.time_limit = time_limit;
  p.seed = seed;
  return p;
}

std::vector<double> protocol_angles(const ProtocolParams& p) {
  return p.protocol == Protocol::Straight ? std::vector<double>{0.0} : p.angles;
}

std::vector<TrialRecord> protocol_trials(const ProtocolParams& p) {
  std::vector<TrialRecord> trials;
  Rng seeds(p.seed);
  for (const double angle : protocol_angles(p)) {
    for (int i = 0; i < p.trials; ++i) {
      TrialRecord rec;
      rec.index = i;
      rec.angle = angle;
      rec.seed = seeds.split();
      trials.push_back(std::move(rec));
    }
  }
  return trials;
}

void run_trial(EpisodeRunner& runner, const walk_engine::WalkParameters& walk, const ProtocolParams& p, TrialRecord& rec) {
  rec.outcome = runner.run(walk, protocol_goal(p, rec.angle), protocol_start(p), rec.seed);
}

bool simulator_lost(const EpisodeOutcome& o) {
  return !o.ok() && (o.error->kind == EpisodeErrorKind::Connection || o.error->kind == EpisodeErrorKind::Timeout);
}

std::vector<ProtocolSummary> summarise_trials(const ProtocolParams& p, const std::vector<TrialRecord>& records) {
  const std::vector<double> angles = protocol_angles(p);
  std::vector<ProtocolSummary> out;
  for (const double a : angles) {
    ProtocolSummary s;
    s.angle = a;
    double margin_sum = 0;
    int margin_n = 0;
    for (const auto& rec : records) {
      if (std::abs(rec.angle - a) > 1e-9) continue;
      ++s.trials;
      if (!rec.outcome.ok()) {
        ++s.errors;
        continue;
      }
      const EpisodeResult& r = *rec.outcome.result;
      if (r.fell) ++s.falls;
      if (r.finished && !r.fell) {
        ++s.finished;
        s.mean_time_s += r.time;
        s.mean_speed_mps += r.speed;
      }
      for (const double v : r.x_f) {
        s.x_f_min = s.x_f_min ? std::min(*s.x_f_min, v) : v;
        s.x_f_max = s.x_f_max ? std::max(*s.x_f_max, v) : v;
      }
      for (std::size_t i = 0; i < r.switch_roll.size(); ++i)
        s.max_switch_rotation = std::max({s.max_switch_rotation, std::abs(r.switch_roll[i]), std::abs(r.switch_pitch[i])});
      if (r.zmp_min_margin) s.min_zmp_margin = s.min_zmp_margin ? std::min(*s.min_zmp_margin, *r.zmp_min_margin) : *r.zmp_min_margin;
      margin_sum += r.zmp_mean_margin;
      ++margin_n;
    }
    if (s.finished) {
      s.mean_time_s /= s.finished;
      s.mean_speed_mps /= s.finished;
    }
    if (margin_n) s.mean_zmp_margin = margin_sum / margin_n;
    out.push_back(s);
  }
  return out;
}

nlohmann::json protocol_json(const ProtocolParams& p, const std::vector<ProtocolSummary>& summaries) {
  using nlohmann::json;
  const auto entry = [](const ProtocolSummary& s) {
    json j{{"trials", s.trials},
           {"errors", s.errors},
           {"falls", s.falls},
           {"finished", s.finished},
           {"mean_time_s", s.mean_time_s},
           {"mean_speed_mps", s.mean_speed_mps},
           {"max_switch_rotation_deg", deg(s.max_switch_rotation)},
           {"mean_zmp_margin_m", s.mean_zmp_margin}};
    j["x_f_min_mm"] = s.x_f_min ? json(*s.x_f_min * 1000) : json(nullptr);
    j["x_f_max_mm"] = s.x_f_max ? json(*s.x_f_max * 1000) : json(nullptr);
    j["min_zmp_margin_m"] = s.min_zmp_margin ? json(*s.min_zmp_margin) : json(nullptr);
    return j;
  };
  json out;
  out["seed"] = p.seed;
  out["time_limit_s"] = p.time_limit;
  if (p.protocol == Protocol::Straight) {
    json j = entry(summaries.at(0));
    j["protocol"] = "straight";
    j["distance_m"] = p.distance;
    j["seed"] = p.seed;
    j["time_limit_s"] = p.time_limit;
    return j;
  }
  out["protocol"] = "turn";
  out["distance_m"] = p.turn_distance;
  int trials = 0, falls = 0;
  json angles = json::array();
  for (const auto& s : summaries) {
    json j = entry(s);
    j["angle_deg"] = std::round(deg(s.angle) * 1000) / 1000;
    angles.push_back(j);
    trials += s.trials;
    falls += s.falls;
  }
  out["trials"] = trials;
  out["falls"] = falls;
  out["angles"] = angles;
  return out;
}

std::string trial_csv_header() {
  return "trial,angle_deg,seed,ok,error,fell,finished,time_s,distance_m,progress_m,speed_mps,fitness,"
         "x_f_min_mm,x_f_max_mm,max_switch_rotation_deg,zmp_min_margin_m,zmp_mean_margin_m,reset_attempts";
}

std::string trial_csv_line(const TrialRecord& rec) {
  std::ostringstream os;
  os << rec.index << ',' << deg(rec.angle) << ',' << rec.seed << ',';
  if (!rec.outcome.ok()) {
    std::string msg = rec.outcome.error->message;
    std::replace(msg.begin(), msg.end(), ',', ';');
    std::replace(msg.begin(), msg.end(), '"', '\'');
    os << "0,\"" << msg << "\",,,,,,,,,,,,,";
    return os.str();
  }
  const EpisodeResult& r = *rec.outcome.result;
  double rot = 0;
  for (std::size_t i = 0; i < r.switch_roll.size(); ++i) rot = std::max({rot, std::abs(r.switch_roll[i]), std::abs(r.switch_pitch[i])});
  os << "1,," << r.fell << ',' << r.finished << ',' << r.time << ',' << r.distance << ',' << r.progress << ',' << r.speed
     << ',' << r.fitness << ',';
  if (!r.x_f.empty()) os << *std::min_element(r.x_f.begin(), r.x_f.end()) * 1000;
  os << ',';
  if (!r.x_f.empty()) os << *std::max_element(r.x_f.begin(), r.x_f.end()) * 1000;
  os << ',' << deg(rot) << ',';
  if (r.zmp_min_margin) os << *r.zmp_min_margin;
  os << ',' << r.zmp_mean_margin << ',' << r.reset_attempts;
  return os.str();
}

std::string protocol_table(const ProtocolParams& p, const std::vector<ProtocolSummary>& s) {
  std::ostringstream out;
  out << (p.protocol == Protocol::Straight ? "straight " + fmt(p.distance, 1) + " m"
                                                          : "turn, target " + fmt(p.turn_distance, 1) + " m away")
            << "\n";
  out << std::left << std::setw(8) << "angle" << std::setw(8) << "trials" << std::setw(8) << "errors"
            << std::setw(7) << "falls" << std::setw(10) << "finished" << std::setw(12) << "mean t (s)" << std::setw(14)
            << "mean v (m/s)" << std::setw(20) << "x_f range (mm)" << std::setw(14) << "rot max (deg)"
            << "ZMP margin min/mean (mm)\n";
  for (const auto& e : s) {
    std::string xf = e.x_f_min ? fmt(*e.x_f_min * 1000, 1) + " .. " + fmt(*e.x_f_max * 1000, 1) : "-";
    std::string zm = e.min_zmp_margin ? fmt(*e.min_zmp_margin * 1000, 1) + " / " + fmt(e.mean_zmp_margin * 1000, 1) : "-";
    out << std::left << std::setw(8) << fmt(e.angle * 180 / std::numbers::pi, 0) << std::setw(8) << e.trials
              << std::setw(8) << e.errors << std::setw(7) << e.falls << std::setw(10) << e.finished << std::setw(12)
              << fmt(e.mean_time_s, 2) << std::setw(14) << fmt(e.mean_speed_mps, 3) << std::setw(20) << xf
              << std::setw(14) << fmt(e.max_switch_rotation * 180 / std::numbers::pi, 2) << zm << "\n";
  }
  return out.str();
}

}  // namespace gaitswarm::fitness
