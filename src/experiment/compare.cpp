#include "gaitswarm/experiment/compare.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <iostream>
#include <limits>
#include <optional>

#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/experiment/compare_config.hpp"
#include "gaitswarm/experiment/parallel_evaluator.hpp"
#include "gaitswarm/experiment/protocol_jobs.hpp"
#include "gaitswarm/experiment/train_progress.hpp"
#include "gaitswarm/optim/make_optimizer.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/report/compare_output.hpp"
#include "gaitswarm/report/csv.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"

namespace gaitswarm::experiment {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using report::CompareRun;
using report::CompareTests;

std::string fmt(double v, int prec) { return report::fixed(v, prec); }
pso::Sense sense_of(bool gait) { return gait ? pso::Sense::maximise : pso::Sense::minimise; }
double to_fitness(double cost, bool gait) { return pso::from_cost(sense_of(gait), cost); }

/// The headings of the comparison's files (report::CompareSetup) from its config.
report::CompareSetup setup_of(const CompareConfig& cfg) {
  report::CompareSetup s;
  s.source = cfg.source;
  s.raw = cfg.raw;
  for (const auto a : cfg.algorithms) s.algorithms.push_back(optim::to_string(a));
  s.seeds = cfg.seeds.size();
  s.max_evaluations = cfg.max_evaluations;
  s.population = cfg.population;
  s.function = cfg.objective.value("function", std::string());
  s.fitness = cfg.objective.value("fitness", std::string("F1"));
  s.gait = cfg.is_gait();
  return s;
}

std::atomic<bool> g_compare_stop{false};
extern "C" void on_compare_signal(int) { g_compare_stop = true; }

/// SIGINT/SIGTERM set g_compare_stop while it lives; the old handlers come back after.
class StopOnSignal {
 public:
  StopOnSignal() : int_((g_compare_stop = false, std::signal(SIGINT, on_compare_signal))), term_(std::signal(SIGTERM, on_compare_signal)) {}
  ~StopOnSignal() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  using Handler = void (*)(int);
  Handler int_, term_;
};

/// A live line on a terminal, log lines (every 10 s and at each run's end) otherwise.
class Progress {
 public:
  Progress() : tty_(::isatty(2) != 0), t0_(Clock::now()), last_(Clock::now() - std::chrono::hours(1)) {}
  void show(const std::string& line, bool force) {
    const auto now = Clock::now();
    if (!force && now - last_ < (tty_ ? std::chrono::milliseconds(250) : std::chrono::milliseconds(10000))) return;
    last_ = now;
    if (tty_) {
      std::cerr << "\r\033[K" << line << std::flush;
      open_ = true;
    } else {
      logger("compare")->info("{}", line);
    }
  }
  void end_line() {
    if (tty_ && open_) std::cerr << "\n";
    open_ = false;
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

 private:
  bool tty_;
  bool open_ = false;
  Clock::time_point t0_, last_;
};

/// --replot: the mean curves and the figure again from DIR/curves.csv and DIR/summary.json.
int replot(const CompareConfig& cfg, const fs::path& dir) {
  const bool gait = cfg.is_gait();
  const json summary = json::parse(read_file(dir / "summary.json"));
  std::vector<CompareRun> runs;
  for (const auto& r : summary.at("runs")) {
    CompareRun rec;
    rec.algorithm = optim::to_string(optim::parse_algorithm(r.at("algorithm").get<std::string>()));
    rec.seed = r.at("seed").get<std::uint64_t>();
    rec.complete = r.at("complete").get<bool>();
    runs.push_back(rec);
  }
  // curves.csv by report's reader: a torn last line (a copy cut short) is dropped, rows of
  // another width are skipped; no file, no curves.
  const fs::path file = dir / "curves.csv";
  const report::CsvTable curves = fs::exists(file) ? report::read_csv(file) : report::CsvTable{};
  const auto alg = curves.column("algorithm"), seed = curves.column("seed"), ev = curves.column("evaluations"),
             fit = curves.column("best_so_far_fitness");
  for (const auto& row : curves.rows)
    for (auto& r : runs)
      if (alg && seed && ev && fit && r.algorithm == row[*alg] && r.seed == std::stoull(row[*seed]))
        r.trace.emplace_back(std::stoll(row[*ev]), pso::to_cost(sense_of(gait), std::stod(row[*fit])));
  report::write_compare_plot(dir, setup_of(cfg), runs);
  logger("compare")->info("replotted {} runs into {}", runs.size(), (dir / "compare_fitness.png").string());
  return 0;
}

fs::path output_dir(const CompareOptions& a) {
  if (!a.out.empty()) return a.out;
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  return fs::path("runs") / (std::string(stamp) + "-compare");
}

/// What the optimisation phase leaves for the tests and the tables.
struct Optimisation {
  std::vector<CompareRun> runs;
  int failures = 0;
  bool interrupted = false;
};

/// One optimisation run of `alg` with `seed` on `ev`.
CompareRun run_one(const CompareConfig& cfg, optim::Algorithm alg, std::uint64_t seed, ParallelEvaluator& ev,
                  const std::string& head, std::int64_t done_evals, double total_evals, Progress& progress,
                  const fs::path& dir) {
  const bool gait = cfg.is_gait();
  const optim::RunConfig rc = cfg.run_config(alg, seed);
  auto opt = optim::make_optimizer(rc, ev.backend().box(), ev.backend().init_box());
  ev.begin_run(seed);
  const auto t0 = Clock::now();
  const std::vector<std::string> names = ev.backend().parameter_names();
  double recorded = std::numeric_limits<double>::infinity();
  ev.on_batch = [&](std::int64_t e, double best) {
    if (gait && ev.best().valid() && ev.best().cost < recorded) {
      recorded = ev.best().cost;
      report::write_compare_best_so_far(dir, optim::to_string(alg), seed, e, std::chrono::duration<double>(Clock::now() - t0).count(),
                        ev.best(), names, ev.backend().describe(ev.best().position));
    }
    const double all = static_cast<double>(done_evals + e);
    const double el = progress.elapsed();
    const double rate = el > 0 ? all / el : 0;
    progress.show(head + ": " + std::to_string(e) + "/" + std::to_string(rc.max_evaluations) + " evaluations, best " +
                      (gait ? "fitness " : "cost ") + fmt(to_fitness(best, gait), 4) + " | total " + fmt(all, 0) + "/" +
                      fmt(total_evals, 0) + ", " + fmt(rate, 2) + " eval/s, ETA " +
                      format_minutes(rate > 0 ? (total_evals - all) / rate : NAN),
                  false);
  };
  CompareRun rec;
  rec.algorithm = optim::to_string(alg);
  rec.seed = seed;
  try {
    const optim::OptimizeResult r = optim::optimise(*opt, ev, rc.max_evaluations);
    rec.trace = r.trace;
    rec.best = r.best;
    rec.evaluations = r.evaluations;
    rec.complete = true;
  } catch (const CompareInterrupted&) {
    rec.trace = ev.trace();
    rec.best = ev.best();
    rec.evaluations = ev.evaluations();
  }
  rec.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  rec.failed_evaluations = ev.failed_evaluations();
  if (gait && rec.best.valid() && rec.best.cost < recorded)  // an improvement in the last batch
    report::write_compare_best_so_far(dir, rec.algorithm, seed, rec.evaluations, rec.wall_s, rec.best, names,
                      ev.backend().describe(rec.best.position));
  return rec;
}

/// Every algorithm once per seed on one parallel evaluator; the curves and best walks are
/// rewritten after each run, the figure, tables and summary at the end.
Optimisation optimise_all(const CompareConfig& cfg, const fs::path& dir, Progress& progress) {
  const bool gait = cfg.is_gait();
  const report::CompareSetup setup = setup_of(cfg);
  problem::TrainConfig tc;
  tc.run = cfg.run_config(cfg.algorithms.front(), cfg.seeds.front());
  tc.raw = cfg.run_config_json(cfg.algorithms.front(), cfg.seeds.front());
  tc.simulator.physics = cfg.physics;
  const int total_runs = static_cast<int>(cfg.algorithms.size() * cfg.seeds.size());
  logger("compare")->info("{} algorithm(s) x {} seed(s) = {} runs of {} evaluations on {} worker(s); results in {}",
                          cfg.algorithms.size(), cfg.seeds.size(), total_runs, cfg.max_evaluations, gait ? cfg.workers : 1,
                          dir.string());
  Optimisation o;
  ParallelEvaluator ev(tc, cfg.workers, gait ? pso::to_cost(pso::Sense::maximise, cfg.failed_fitness) : 1e300, g_compare_stop);
  const std::vector<std::string> names = ev.backend().parameter_names();
  std::int64_t done_evals = 0;
  const double total_evals = static_cast<double>(total_runs) * static_cast<double>(cfg.max_evaluations);
  int run_index = 0;
  for (const auto alg : cfg.algorithms) {
    for (const auto seed : cfg.seeds) {
      if (g_compare_stop) break;
      ++run_index;
      const std::string head = "run " + std::to_string(run_index) + "/" + std::to_string(total_runs) + " " +
                               optim::to_string(alg) + " seed " + std::to_string(seed);
      CompareRun rec = run_one(cfg, alg, seed, ev, head, done_evals, total_evals, progress, dir);
      o.interrupted = o.interrupted || !rec.complete;
      done_evals += rec.evaluations;
      progress.show(head + (rec.complete ? " done" : " interrupted") + ": " + std::to_string(rec.evaluations) +
                        " evaluations, best " + (gait ? "fitness " : "cost ") +
                        fmt(rec.best.valid() ? to_fitness(rec.best.cost, gait) : NAN, 4) + " in " +
                        format_minutes(rec.wall_s) +
                        (rec.failed_evaluations ? ", " + std::to_string(rec.failed_evaluations) + " failed evaluations" : ""),
                    true);
      progress.end_line();
      o.runs.push_back(std::move(rec));
      report::write_compare_curves(dir, setup, o.runs);
      report::write_compare_best(
          dir, setup, o.runs, names,
          [&](const std::string& a, std::uint64_t s) { return cfg.run_config_json(optim::parse_algorithm(a), s); },
          [&](const std::vector<double>& x) { return ev.backend().describe(x); });
    }
    if (g_compare_stop) break;
  }
  o.failures = ev.failures();
  report::write_compare_plot(dir, setup, o.runs);
  report::write_compare_tables(dir, setup, o.runs, nullptr, o.interrupted || g_compare_stop);
  report::write_compare_summary(dir, setup, o.runs, nullptr, o.interrupted || g_compare_stop, progress.elapsed(), o.failures);
  return o;  // the evaluation simulators stop here
}

/// The table rows of a protocol's summaries.
std::vector<report::ProtocolRow> rows_of(const std::vector<fitness::ProtocolSummary>& summaries) {
  std::vector<report::ProtocolRow> rows;
  for (const auto& s : summaries)
    rows.push_back({s.trials, s.errors, s.falls, s.finished, s.mean_time_s, s.mean_speed_mps, s.x_f_min, s.x_f_max});
  return rows;
}

/// The straight and turn test protocols on each algorithm's best walk (and the base walk).
CompareTests run_tests(const CompareConfig& cfg, const fs::path& dir, Progress& progress) {
  CompareTests tests;
  const auto table = walk_engine::load_parameter_table(fitness::resolve_config_path(cfg.objective.value("parameter_space", std::string())));
  const auto base = fitness::load_gait_file(cfg.objective.value("base", std::string("configs/walk/default.json")), table);
  const auto& cp = cfg.protocol;
  const auto sp = fitness::protocol_params(fitness::Protocol::Straight, cp.trials, cp.angles_deg, cp.distance, cp.time_limit, cp.seed);
  const auto tp = fitness::protocol_params(fitness::Protocol::Turn, cp.trials, cp.angles_deg, cp.distance, cp.time_limit, cp.seed);
  tests.straight_setup = {sp.distance, sp.trials, sp.seed, {}};
  tests.turn_setup = {tp.turn_distance, tp.trials, tp.seed, tp.angles};
  std::vector<ProtocolJob> jobs;
  auto add = [&](const std::string& label, const walk_engine::WalkParameters& w) {
    tests.labels.push_back(label);
    jobs.push_back({label, w, tp, {}, false});  // the long turn jobs first
    jobs.push_back({label, w, sp, {}, false});
  };
  for (const auto alg : cfg.algorithms) {
    const fs::path f = dir / ("best_" + optim::to_string(alg) + ".json");
    if (fs::exists(f)) add(optim::to_string(alg), fitness::load_gait_file(f.string(), table));
  }
  if (cp.include_default) add("default", base);
  std::stable_sort(jobs.begin(), jobs.end(), [](const ProtocolJob& x, const ProtocolJob& y) {
    return x.params.protocol == fitness::Protocol::Turn && y.params.protocol != fitness::Protocol::Turn;
  });
  logger("compare")->info("test protocols: {} walks x (straight {} m + turn at {} angles), {} trials each",
                          tests.labels.size(), cp.distance, cp.angles_deg.size(), cp.trials);
  const double t0 = progress.elapsed();
  run_protocol_jobs(jobs, fitness::resolve_config_path(cp.fitness).string(), cfg.physics, cfg.workers, g_compare_stop,
                    [&](int d, int total) {
                      const double el = progress.elapsed() - t0;
                      const double rate = el > 0 ? d / el : 0;
                      progress.show("test trials " + std::to_string(d) + "/" + std::to_string(total) + ", " + fmt(rate, 2) +
                                        " trials/s, ETA " + format_minutes(rate > 0 ? (total - d) / rate : NAN),
                                    d == total);
                    });
  progress.end_line();
  for (auto& job : jobs) {
    const auto s = fitness::summarise_trials(job.params, job.records);
    json pj = fitness::protocol_json(job.params, s);
    pj["complete"] = job.complete;
    const bool straight = job.params.protocol == fitness::Protocol::Straight;
    (straight ? tests.straight : tests.turn)[job.label] = rows_of(s);
    (straight ? tests.straight_json : tests.turn_json)[job.label] = pj;
  }
  return tests;
}

}  // namespace

int run_compare(const CompareOptions& a) {
  const CompareConfig cfg = load_compare_config(a.config);
  const bool gait = cfg.is_gait();
  if (a.replot) {
    if (a.out.empty()) throw ConfigError("compare --replot needs --out DIR (a finished comparison)");
    return replot(cfg, a.out);
  }
  const fs::path dir = output_dir(a);
  fs::create_directories(dir);
  atomic_write_file(dir / "config.json", cfg.raw.dump(2) + "\n");
  const StopOnSignal stop_on_signal;
  Progress progress;
  Optimisation o = optimise_all(cfg, dir, progress);
  std::optional<CompareTests> tests;
  if (gait && cfg.protocol.trials > 0 && !g_compare_stop) tests = run_tests(cfg, dir, progress);
  const bool interrupted = o.interrupted || g_compare_stop;
  const report::CompareSetup setup = setup_of(cfg);
  report::write_compare_tables(dir, setup, o.runs, tests ? &*tests : nullptr, interrupted);
  report::write_compare_summary(dir, setup, o.runs, tests ? &*tests : nullptr, interrupted, progress.elapsed(), o.failures);
  logger("compare")->info("{}: {} runs, results in {} (tables.md, curves.csv, compare_fitness.png, summary.json){}",
                          interrupted ? "interrupted" : "finished", o.runs.size(), dir.string(),
                          o.failures ? ", evaluation failures: " + std::to_string(o.failures) : "");
  return interrupted ? 130 : 0;
}

}  // namespace gaitswarm::experiment
