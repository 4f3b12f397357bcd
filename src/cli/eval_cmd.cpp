// `gaitswarm eval`: the paper's test protocols (Tao et al. 2021 Tables 2 and 3) for one gait.
// Without --host it starts its own `gaitswarm sim --training` on free ports and stops it after.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.hpp"
#include "gaitswarm/experiment/own_simulator.hpp"
#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/fitness/config.hpp"
#include "gaitswarm/fitness/episode.hpp"
#include "gaitswarm/fitness/protocol.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"


namespace gaitswarm::cli {
namespace {

struct EvalOptions {
  std::string params_file;
  std::string straight_params_file;
  double switch_blend_s = 0.5;
  double switch_turn_rate = 0.3;
  bool rate_given = false, blend_given = false;  ///< --switch-turn-rate / --switch-blend given
  std::string table_file;
  std::string fitness_file;
  std::string protocol = "straight";
  int trials = 100;
  std::vector<double> angles_deg{30, 45, 60, 90};
  std::string host;
  int port = 3100;
  int monitor_port = 3200;
  std::string json_file, csv_file;
  std::uint64_t seed = 1;
  double time_limit = 60.0;
  double distance = 15.0;
  std::string physics = "exact";
};

class Progress {
 public:
  explicit Progress(int total) : total_(total), tty_(::isatty(2) != 0), t0_(std::chrono::steady_clock::now()) {}
  void update(int done, const std::string& last) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double rate = el > 0 ? done / el : 0;
    const double eta = rate > 0 ? (total_ - done) / rate : 0;
    std::ostringstream os;
    os << "[" << done << "/" << total_ << "] " << std::fixed << std::setprecision(2) << rate << " trials/s, ETA "
       << std::setprecision(0) << eta << " s  " << last;
    if (tty_) {
      std::cerr << "\r\033[K" << os.str() << std::flush;
      if (done == total_) std::cerr << "\n";
    } else {
      gaitswarm::logger("eval")->info("{}", os.str());
    }
  }

 private:
  int total_;
  bool tty_;
  std::chrono::steady_clock::time_point t0_;
};

std::string fmt(double v, int prec) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

int run_eval(const EvalOptions& o) {
  auto log = gaitswarm::logger("eval");
  const auto dir = walk_engine::find_config_dir();
  const auto table = walk_engine::load_parameter_table(o.table_file.empty() ? dir / "walk/parameters.json" : std::filesystem::path(o.table_file));
  const auto defaults = walk_engine::load_walk_parameters(dir / "walk/default.json", table);
  const walk_engine::WalkParameters walk =
      o.params_file.empty() ? defaults : fitness::load_gait_file(o.params_file, table);
  const fitness::FitnessConfig fc =
      fitness::load_fitness_config(o.fitness_file.empty() ? dir / "fitness/f1.json" : std::filesystem::path(o.fitness_file));

  const fitness::ProtocolParams pp =
      fitness::protocol_params(o.protocol == "turn" ? fitness::Protocol::Turn : fitness::Protocol::Straight, o.trials,
                               o.angles_deg, o.distance, o.time_limit, o.seed);

  std::unique_ptr<experiment::OwnSimulator> sim;
  std::string host = o.host;
  int agent_port = o.port, monitor_port = o.monitor_port;
  if (o.host.empty()) {
    sim = std::make_unique<experiment::OwnSimulator>(o.physics);
    host = "127.0.0.1";
    agent_port = sim->agent_port();
    monitor_port = sim->monitor_port();
    log->info("started gaitswarm sim on agent port {}, monitor port {}", agent_port, monitor_port);
  }
  fitness::RunnerOptions ro = fitness::make_runner_options(fc, walk.robot_type, host, agent_port, monitor_port);
  if (!o.straight_params_file.empty()) {
    // Layered learning's two sets: --params while turning, --straight-params otherwise.
    fitness::GaitSwitch sw;
    sw.straight = fitness::load_gait_file(o.straight_params_file, table);
    if (sw.straight.robot_type != walk.robot_type)
      throw ConfigError("--straight-params: robot type " + std::to_string(sw.straight.robot_type) + ", --params: " +
                        std::to_string(walk.robot_type));
    sw.blend_s = o.switch_blend_s;
    sw.turn_threshold = o.switch_turn_rate;
    // A training result carries the switch it was trained with (describe.switch): its default.
    if (const auto d = fitness::read_gait_switch(o.params_file)) {
      if (!o.rate_given) sw.turn_threshold = d->first;
      if (!o.blend_given) sw.blend_s = d->second;
    }
    log->info("switch to the --params set above {:.3f} rad/s, {:.2f} s blend", sw.turn_threshold, sw.blend_s);
    ro.gait_switch = sw;
  }
  fitness::EpisodeRunner runner(ro);
  if (auto err = runner.connect()) {
    std::cerr << "gaitswarm eval: cannot connect: " << err->message << "\n";
    return 1;
  }

  std::vector<fitness::TrialRecord> trials = fitness::protocol_trials(pp);
  Progress progress(static_cast<int>(trials.size()));
  std::vector<fitness::TrialRecord> records;
  std::ofstream csv;
  if (!o.csv_file.empty()) {
    csv.open(o.csv_file);
    if (!csv) throw ConfigError(o.csv_file + ": cannot write");
    csv << fitness::trial_csv_header() << "\n";
  }
  int done = 0;
  for (fitness::TrialRecord& rec : trials) {
    fitness::run_trial(runner, walk, pp, rec);
    if (csv) csv << fitness::trial_csv_line(rec) << std::endl;
    std::string last;
    if (rec.outcome.ok()) {
      const auto& r = *rec.outcome.result;
      last = "last: " + fmt(r.time, 2) + " s" + (r.fell ? ", fell" : "") + (r.finished ? "" : ", not finished");
    } else {
      last = "last: error: " + rec.outcome.error->message;
      if (fitness::simulator_lost(rec.outcome)) {
        std::cerr << "\ngaitswarm eval: lost the simulator: " << last << "\n";
        return 1;
      }
    }
    records.push_back(std::move(rec));
    progress.update(++done, last);
  }
  const auto summary = fitness::summarise_trials(pp, records);
  std::cout << fitness::protocol_table(pp, summary);
  if (!o.json_file.empty()) {
    std::ofstream js(o.json_file);
    if (!js) throw ConfigError(o.json_file + ": cannot write");
    auto j = fitness::protocol_json(pp, summary);
    // Every figure names its physics: the own simulator's mode, or the server it ran against.
    j["physics"] = o.host.empty() ? o.physics : "external " + o.host + ":" + std::to_string(o.port);
    js << j.dump(2) << "\n";
  }
  return 0;
}

}  // namespace

void add_eval(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<EvalOptions>();
  auto* sub = app.add_subcommand("eval", "test protocols of the paper: straight 15 m (Table 2), turns (Table 3)");
  add_params_option(sub, o->params_file);
  sub->add_option("--straight-params", o->straight_params_file,
                  "second parameter set, used while walking straight; --params is then used while turning, "
                  "switched while walking (layered learning: stage 1 here, stage 2 in --params)");
  auto* rate = sub->add_option("--switch-turn-rate", o->switch_turn_rate,
                  "turn request (rad/s) above which the --params set is used, below half of it the straight set "
                  "(default: the switch --params was trained with, else this)")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  auto* blend = sub->add_option("--switch-blend", o->switch_blend_s,
                                "seconds of blending at a parameter-set switch (default as --switch-turn-rate)")
      ->check(CLI::Range(0.0, 5.0))->capture_default_str();
  sub->add_option("--table", o->table_file, "optimised parameters' table (default configs/walk/parameters.json)");
  sub->add_option("--fitness-config", o->fitness_file, "episode/fitness config (default configs/fitness/f1.json)");
  sub->add_option("--physics", o->physics, "physics of the own simulator (without --host): exact (as rcssserver3d) or fast (screening only, "
                  "flatters gaits: docs/simulator.md)")
      ->check(CLI::IsMember({"exact", "fast"}))
      ->capture_default_str();
  sub->add_option("--protocol", o->protocol, "straight or turn")->check(CLI::IsMember({"straight", "turn"}))->capture_default_str();
  sub->add_option("--trials", o->trials, "trials (per angle)")->check(CLI::Range(1, 100000))->capture_default_str();
  sub->add_option("--angles", o->angles_deg, "turn angles, degrees")->delimiter(',')->check(CLI::Range(-180.0, 180.0));
  sub->add_option("--distance", o->distance, "straight distance / turn target distance, m")->check(CLI::Range(0.5, 25.0))->capture_default_str();
  sub->add_option("--time-limit", o->time_limit, "s per trial")->check(CLI::Range(1.0, 600.0))->capture_default_str();
  sub->add_option("--seed", o->seed, "seed of the trial seeds")->capture_default_str();
  sub->add_option("--host", o->host, "simulator host; without it a gaitswarm sim is started");
  sub->add_option("--port", o->port, "agent port")->check(CLI::Range(1, 65535))->capture_default_str();
  sub->add_option("--monitor-port", o->monitor_port, "monitor/trainer port")->check(CLI::Range(1, 65535))->capture_default_str();
  sub->add_option("--json", o->json_file, "write the summary as JSON");
  sub->add_option("--csv", o->csv_file, "write one line per trial");
  sub->callback([o, rate, blend, &exit_code] {
    o->rate_given = rate->count() > 0;
    o->blend_given = blend->count() > 0;
    exit_code = run_eval(*o);
  });
}

}  // namespace gaitswarm::cli
