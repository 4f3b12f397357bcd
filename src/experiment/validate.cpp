#include "gaitswarm/experiment/validate.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "gaitswarm/experiment/protocol_jobs.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/fitness/episode.hpp"
#include "gaitswarm/report/csv.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::experiment {

namespace fs = std::filesystem;
namespace we = walk_engine;

ValidateOptions parse_validate_options(const nlohmann::json& j, const std::string& where) {
  ConfigReader r(j, where, "validate");
  ValidateOptions o;
  r.read("candidates", o.candidates, 1, 200);
  r.read("trials", o.trials, 1, 10000);
  r.read("workers", o.workers, 1, 64);
  r.read("seed", o.seed);
  std::string protocol = "straight";
  r.read("protocol", protocol, {"straight", "turn"});
  o.protocol = protocol == "turn" ? fitness::Protocol::Turn : fitness::Protocol::Straight;
  r.read("physics", o.physics, {"fast", "exact"});
  r.read("include_base", o.include_base);
  r.finish();
  return o;
}

namespace {

struct Candidate {
  int rank = 0;               ///< 0 = best training fitness
  double fitness = 0, cost = 0;
  nlohmann::json parameters;  ///< name -> value
  we::WalkParameters walk;
  std::vector<fitness::TrialRecord> records;
  int falls = 0, errors = 0, finished = 0;
  double speed = 0;
  bool is_base = false;       ///< the straight set, used for turning too
};

/// The best `n` distinct parameter vectors of history.csv, best training fitness first.
std::vector<Candidate> top_candidates(const fs::path& history, int n, const std::vector<std::string>& names) {
  const report::CsvTable csv = report::read_csv(history);
  const auto fit = csv.column("fitness");
  const auto cost = csv.column("cost");
  std::vector<std::size_t> cols;
  for (const auto& name : names) {
    const auto c = csv.column(name);
    if (!fit || !cost || !c) throw std::runtime_error(history.string() + ": no column \"" + name + "\" or fitness/cost");
    cols.push_back(*c);
  }
  struct Row {
    double fitness, cost;
    std::vector<double> x;
  };
  std::vector<Row> rows;
  for (const auto& f : csv.rows) {
    const auto fv = report::parse_number(f[*fit]);
    const auto cv = report::parse_number(f[*cost]);
    if (!fv || !cv || !std::isfinite(*fv)) continue;  // not evaluated
    Row r{*fv, *cv, {}};
    bool ok = true;
    for (const std::size_t c : cols) {
      const auto v = report::parse_number(f[c]);
      ok = ok && v.has_value();
      r.x.push_back(v.value_or(0.0));
    }
    if (ok) rows.push_back(std::move(r));
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.fitness > b.fitness; });
  std::vector<Candidate> out;
  std::vector<std::vector<double>> seen;
  for (const Row& r : rows) {
    if (static_cast<int>(out.size()) >= n) break;
    const bool dup = std::any_of(seen.begin(), seen.end(), [&](const std::vector<double>& s) {
      for (std::size_t i = 0; i < s.size(); ++i)
        if (std::abs(s[i] - r.x[i]) > 1e-9 * std::max(1.0, std::abs(s[i]))) return false;
      return true;
    });
    if (dup) continue;
    seen.push_back(r.x);
    Candidate c;
    c.rank = static_cast<int>(out.size());
    c.fitness = r.fitness;
    c.cost = r.cost;
    for (std::size_t i = 0; i < names.size(); ++i) c.parameters[names[i]] = r.x[i];
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

fs::path validate_stage(const fs::path& stage_dir, const ValidateOptions& o) {
  auto log = logger("train");
  const auto best = nlohmann::json::parse(gaitswarm::read_file(stage_dir / "best.json"));
  const auto dir = we::find_config_dir();
  // The table the stage was trained with (its extension rows are optimised parameters too).
  fs::path table_file = dir / "walk/parameters.json";
  if (const auto ps = best.find("config"); ps != best.end() && ps->is_object() && ps->contains("objective") &&
                                           ps->at("objective").contains("parameter_space")) {
    const fs::path t = ps->at("objective").at("parameter_space").get<std::string>();
    table_file = t.is_absolute() || fs::exists(t) ? t : dir.parent_path() / t;
  }
  const auto table = we::load_parameter_table(table_file);
  const auto names = we::table_names(table);
  std::vector<Candidate> cands = top_candidates(stage_dir / "history.csv", o.candidates, names);
  if (cands.empty()) throw std::runtime_error(stage_dir.string() + "/history.csv: no evaluated candidate");

  const auto defaults = we::load_walk_parameters(dir / "walk/default.json", table);
  // Each candidate on the same base as best.json (its objective's base walk file).
  we::WalkParameters base = defaults;
  if (best.contains("describe") && best.at("describe").contains("base"))
    base = fitness::load_gait_file(best.at("describe").at("base").get<std::string>(), table);
  for (Candidate& c : cands) {
    we::WalkParameters w = base;
    std::vector<double> x;
    for (const auto& name : names) x.push_back(c.parameters.at(name).get<double>());
    c.walk = we::from_vector(w, x, table);
  }
  std::optional<fitness::GaitSwitch> sw;
  if (o.straight_params) {
    fitness::GaitSwitch g;
    g.straight = fitness::load_gait_file(o.straight_params->string(), table);
    g.turn_threshold = o.switch_turn_rate;
    g.blend_s = o.switch_blend_s;
    sw = g;
    if (o.include_base) {
      Candidate c;
      c.rank = -1;
      c.is_base = true;
      c.fitness = c.cost = std::numeric_limits<double>::quiet_NaN();  // not a row of this stage
      c.walk = g.straight;
      const std::vector<double> x = we::to_vector(g.straight, table);
      for (std::size_t i = 0; i < x.size(); ++i) c.parameters[names[i]] = x[i];
      cands.push_back(std::move(c));
    }
  }

  fitness::ProtocolParams pp;
  pp.protocol = o.protocol;
  pp.trials = o.trials;
  pp.seed = o.seed;
  const int angles = static_cast<int>(fitness::protocol_angles(pp).size());

  // One protocol job per candidate, the same trial seeds for each (run_protocol_jobs seeds every
  // job from pp.seed, as `gaitswarm eval --seed` does), on o.workers own simulators; a simulator
  // that dies is restarted there.
  std::vector<ProtocolJob> jobs;
  for (const Candidate& c : cands) {
    ProtocolJob job;
    job.label = c.is_base ? std::string("base") : "candidate " + std::to_string(c.rank);
    job.walk = c.walk;
    job.params = pp;
    jobs.push_back(std::move(job));
  }
  const int total = static_cast<int>(cands.size()) * o.trials * angles;
  log->info("validating {} candidates of {}: {} {} trials each on {} simulators", cands.size(), stage_dir.string(),
            o.trials * angles, o.protocol == fitness::Protocol::Straight ? "straight" : "turn", o.workers);
  const std::atomic<bool> never_stop{false};
  int logged = 0;
  run_protocol_jobs(jobs, (dir / "fitness/f1.json").string(), o.physics, o.workers, never_stop,
                    [&](int done, int) {
                      if (done / 100 > logged / 100 || (done == total && logged != total)) {
                        log->info("validation: {}/{} trials", done, total);
                        logged = done;
                      }
                    }, sw, o.executable);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (!jobs[i].complete || jobs[i].records.size() != static_cast<std::size_t>(o.trials * angles))
      throw std::runtime_error("validation of " + stage_dir.string() + ": " + jobs[i].label +
                               " did not finish its trials (no simulator could be started or reached)");
    cands[i].records = std::move(jobs[i].records);
  }

  nlohmann::json table_json = nlohmann::json::array();
  for (Candidate& c : cands) {
    int finished = 0;
    double speed_sum = 0;
    for (const auto& s : fitness::summarise_trials(pp, c.records)) {
      c.falls += s.falls;
      c.errors += s.errors;
      finished += s.finished;
      speed_sum += s.mean_speed_mps * s.finished;
    }
    c.finished = finished;
    c.speed = finished > 0 ? speed_sum / finished : 0.0;
    nlohmann::json row = {{"rank", c.rank}, {"training_fitness", c.fitness}, {"falls", c.falls}, {"errors", c.errors},
                          {"finished", c.finished}, {"trials", static_cast<int>(c.records.size())},
                          {"mean_speed_mps", c.speed}, {"parameters", c.parameters}};
    if (c.is_base) {
      row["training_fitness"] = nullptr;
      row["base"] = true;
      log->info("validation: the straight set for turning too: {} falls, {} errors, {:.3f} m/s", c.falls, c.errors, c.speed);
    } else {
      log->info("validation: candidate {} (training fitness {:.3f}): {} falls, {} errors, {:.3f} m/s", c.rank, c.fitness,
                c.falls, c.errors, c.speed);
    }
    table_json.push_back(std::move(row));
  }
  // Fewest falls, then fewest errors, then the fastest; ties keep the training order.
  const auto chosen = std::min_element(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
    if (a.falls != b.falls) return a.falls < b.falls;
    if (a.errors != b.errors) return a.errors < b.errors;
    return a.speed > b.speed;
  });
  nlohmann::json out = best;
  out["parameters"] = chosen->parameters;
  if (out.contains("position")) {  // best.json's vector, in the order of the names: the chosen one's
    nlohmann::json pos = nlohmann::json::array();
    for (const auto& name : names) pos.push_back(chosen->parameters.at(name));
    out["position"] = std::move(pos);
  }
  out["fitness"] = chosen->is_base ? nlohmann::json(nullptr) : nlohmann::json(chosen->fitness);
  out["cost"] = chosen->is_base ? nlohmann::json(nullptr) : nlohmann::json(chosen->cost);
  out["validation"] = {{"protocol", o.protocol == fitness::Protocol::Straight ? "straight" : "turn"},
                       {"trials_per_candidate", chosen->records.size()},
                       {"physics", o.physics},
                       {"seed", o.seed},
                       {"chosen_rank", chosen->rank},
                       {"chosen_index", static_cast<int>(chosen - cands.begin())},
                       {"chosen_base", chosen->is_base},
                       {"candidates", table_json}};
  const fs::path file = stage_dir / "validated.json";
  gaitswarm::atomic_write_file(file, out.dump(2) + "\n");
  if (chosen->is_base)
    log->info("validation: no turning candidate beats the straight set: kept it for turning too ({} falls in {} trials, "
              "{:.3f} m/s): {}", chosen->falls, chosen->records.size(), chosen->speed, file.string());
  else
    log->info("validation: chose candidate {} ({} falls in {} trials, {:.3f} m/s): {}", chosen->rank, chosen->falls,
              chosen->records.size(), chosen->speed, file.string());
  return file;
}

}  // namespace gaitswarm::experiment
