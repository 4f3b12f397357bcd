// `gaitswarm eval` (eval.hpp): the test protocol trial by trial on one simulator, a progress
// line, the table, and the summary JSON / per-trial CSV.
#include "gaitswarm/experiment/eval.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/experiment/own_simulator.hpp"
#include "gaitswarm/fitness/config.hpp"
#include "gaitswarm/fitness/episode.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/fitness/protocol.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::experiment {

namespace {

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

/// Layered learning's two sets: --params while turning, --straight-params otherwise. A training
/// result carries the switch it was trained with (describe.switch): its default.
fitness::GaitSwitch gait_switch(const EvalOptions& o, const std::vector<walk_engine::ParameterSpec>& table,
                                const walk_engine::WalkParameters& walk) {
  fitness::GaitSwitch sw;
  sw.straight = fitness::load_gait_file(o.straight_params_file, table);
  if (sw.straight.robot_type != walk.robot_type)
    throw ConfigError("--straight-params: robot type " + std::to_string(sw.straight.robot_type) + ", --params: " +
                      std::to_string(walk.robot_type));
  sw.blend_s = o.switch_blend_s;
  sw.turn_threshold = o.switch_turn_rate;
  if (const auto d = fitness::read_gait_switch(o.params_file)) {
    if (!o.rate_given) sw.turn_threshold = d->first;
    if (!o.blend_given) sw.blend_s = d->second;
  }
  logger("eval")->info("switch to the --params set above {:.3f} rad/s, {:.2f} s blend", sw.turn_threshold, sw.blend_s);
  return sw;
}

/// The summary JSON; every figure names its physics: the own simulator's mode, or the server it
/// ran against.
void write_json(const EvalOptions& o, const fitness::ProtocolParams& pp, const std::vector<fitness::ProtocolSummary>& summary) {
  std::ofstream js(o.json_file);
  if (!js) throw ConfigError(o.json_file + ": cannot write");
  auto j = fitness::protocol_json(pp, summary);
  j["physics"] = o.host.empty() ? o.physics : "external " + o.host + ":" + std::to_string(o.port);
  js << j.dump(2) << "\n";
}

}  // namespace

int run_eval(const EvalOptions& o) {
  auto log = logger("eval");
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

  std::unique_ptr<OwnSimulator> sim;
  std::string host = o.host;
  int agent_port = o.port, monitor_port = o.monitor_port;
  if (o.host.empty()) {
    sim = std::make_unique<OwnSimulator>(o.physics);
    host = "127.0.0.1";
    agent_port = sim->agent_port();
    monitor_port = sim->monitor_port();
    log->info("started gaitswarm sim on agent port {}, monitor port {}", agent_port, monitor_port);
  }
  fitness::RunnerOptions ro = fitness::make_runner_options(fc, walk.robot_type, host, agent_port, monitor_port);
  if (!o.straight_params_file.empty()) ro.gait_switch = gait_switch(o, table, walk);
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
  if (!o.json_file.empty()) write_json(o, pp, summary);
  return 0;
}

}  // namespace gaitswarm::experiment
