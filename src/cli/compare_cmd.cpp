// `gaitswarm compare CONFIG [--out DIR]`: the optimiser comparison of Tao et al. (2021), Figure 8
// and Tables 2-3. Every listed algorithm runs once per seed through the same ask-tell seam
// (optim::optimise) on the same parallel evaluator (one own simulator per worker); the
// best-so-far traces, the best walk per algorithm and the straight/turn test protocols on those
// walks are written to DIR. Ctrl-C stops at the next evaluation; what is done is written.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/compare_config.hpp"
#include "cli/compare_workers.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_compare_stop{false};
extern "C" void on_compare_signal(int) { g_compare_stop = true; }

struct CompareArgs {
  std::string config, out;
  bool replot = false;
};

/// One optimisation run's record.
struct RunRecord {
  optim::Algorithm algorithm{};
  std::uint64_t seed = 0;
  std::vector<std::pair<std::int64_t, double>> trace;  ///< (evaluations, best cost)
  optim::PbestEntry best;
  std::int64_t evaluations = 0;
  double wall_s = 0;
  bool complete = false;
  int failed_evaluations = 0;  ///< scored as failed_fitness (no result)
};

std::string fmt(double v, int prec) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

std::string fmt_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}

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

pso::Sense sense_of(bool gait) { return gait ? pso::Sense::maximise : pso::Sense::minimise; }
double to_fitness(double cost, bool gait) { return pso::from_cost(sense_of(gait), cost); }

// ---- outputs -----------------------------------------------------------------------------

void write_curves(const fs::path& dir, const std::vector<RunRecord>& runs, bool gait) {
  std::ostringstream os;
  os << "algorithm,seed,evaluations,best_so_far_fitness\n";
  os << std::setprecision(17);  // round-trips: the same value as best_<algorithm>.json
  for (const auto& r : runs)
    for (const auto& [e, c] : r.trace)
      if (std::isfinite(c)) os << optim::to_string(r.algorithm) << "," << r.seed << "," << e << "," << to_fitness(c, gait) << "\n";
  gaitswarm::atomic_write_file(dir / "curves.csv", os.str());
}

/// Best-so-far fitness of one run after `e` evaluations (the last batch that ended at or before e).
std::optional<double> value_at(const RunRecord& r, std::int64_t e, bool gait) {
  std::optional<double> v;
  for (const auto& [ev, c] : r.trace) {
    if (ev > e) break;
    if (std::isfinite(c)) v = to_fitness(c, gait);
  }
  return v;
}

/// Mean / min / max over seeds on a common grid, one gnuplot data block per algorithm; runs the
/// plot. Returns the algorithms plotted.
std::vector<std::string> write_plot(const fs::path& dir, const CompareConfig& cfg, const std::vector<RunRecord>& runs,
                                    bool gait) {
  const std::int64_t budget = cfg.max_evaluations;
  const std::int64_t step = std::max<std::int64_t>(1, budget / 300);
  std::ostringstream dat, csv;
  csv << "algorithm,evaluations,mean_best_so_far_fitness,min,max,runs\n";
  dat << std::setprecision(10);
  csv << std::setprecision(10);
  std::vector<std::string> plotted;
  double lo = INFINITY;
  for (const auto a : cfg.algorithms) {
    std::vector<const RunRecord*> rs;
    for (const auto& r : runs)
      if (r.algorithm == a && !r.trace.empty()) rs.push_back(&r);
    if (rs.empty()) continue;
    const std::string name = optim::to_string(a);
    dat << "# " << name << "\n";
    for (std::int64_t e = step;; e = std::min(e + step, budget)) {
      double sum = 0, mn = INFINITY, mx = -INFINITY;
      int n = 0;
      for (const auto* r : rs) {
        // A finished run's best stays what it was (CLPSO's schedule may end before the budget);
        // an interrupted run leaves the mean where it stopped.
        if (!r->complete && r->trace.back().first < e) continue;
        if (auto v = value_at(*r, e, gait)) {
          sum += *v;
          mn = std::min(mn, *v);
          mx = std::max(mx, *v);
          ++n;
        }
      }
      if (n > 0) {
        dat << e << " " << sum / n << " " << mn << " " << mx << "\n";
        csv << name << "," << e << "," << sum / n << "," << mn << "," << mx << "," << n << "\n";
        lo = std::min(lo, mn);
      }
      if (e >= budget) break;
    }
    dat << "\n\n";
    plotted.push_back(name);
  }
  gaitswarm::atomic_write_file(dir / "curves_mean.csv", csv.str());
  gaitswarm::atomic_write_file(dir / "curves_mean.dat", dat.str());
  if (plotted.empty()) return plotted;

  std::string names;
  for (const auto& n : plotted) names += (names.empty() ? "" : " ") + n;
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1000,620 font 'Sans,11'\n"
     << "set linetype 1 lc rgb '#7b1fa2'\nset linetype 2 lc rgb '#009e73'\nset linetype 3 lc rgb '#56b4e9'\n"
     << "set linetype 4 lc rgb '#e69f00'\nset linetype 5 lc rgb '#d55e00'\nset linetype 6 lc rgb '#0072b2'\n"
     << "set linetype 7 lc rgb '#000000'\nset linetype 8 lc rgb '#cc79a7'\n"
     << "set output 'compare_fitness.png'\n"
     << "set title 'Best-so-far " << (gait ? "gait fitness (" + cfg.objective.value("fitness", std::string("F1")) + ")" : cfg.objective.value("function", std::string()) + " cost")
     << ", mean over " << cfg.seeds.size() << " seed(s); band = min..max'\n"
     << "set xlabel 'evaluations'\nset ylabel '" << (gait ? "best-so-far fitness (higher is better)" : "best-so-far cost (lower is better)") << "'\n"
     << "set key " << (gait ? "bottom right" : "top right") << "\nset grid\n"
     << "set xrange [0:" << budget << "]\n"
     << (!gait && lo > 0 ? "set logscale y\n" : "")
     << "names = '" << names << "'\n"
     << "plot for [i=0:" << plotted.size() - 1 << "] 'curves_mean.dat' index i using 1:3:4 with filledcurves "
     << "fill transparent solid 0.12 noborder linecolor i+1 notitle, \\\n"
     << "     for [i=0:" << plotted.size() - 1 << "] 'curves_mean.dat' index i using 1:2 with lines linewidth 2 "
     << "linecolor i+1 title word(names, i+1)\n";
  gaitswarm::atomic_write_file(dir / "compare_fitness.gp", gp.str());
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot compare_fitness.gp > gnuplot.log 2>&1";
  if (std::system(cmd.c_str()) != 0)
    logger("compare")->warn("gnuplot failed (see {}); the data is in curves_mean.csv", (dir / "gnuplot.log").string());
  return plotted;
}

/// best_<algorithm>.json: the best run over the seeds, in the shape of train's best.json.
void write_best(const fs::path& dir, const CompareConfig& cfg, const std::vector<RunRecord>& runs,
                const std::vector<std::string>& names, const agent_client::FitnessBackend& backend, bool gait) {
  for (const auto a : cfg.algorithms) {
    const RunRecord* best = nullptr;
    json seeds = json::array();
    for (const auto& r : runs) {
      if (r.algorithm != a) continue;
      seeds.push_back(r.seed);
      if (r.best.valid() && (!best || r.best.cost < best->best.cost)) best = &r;
    }
    if (!best) continue;
    json params = json::object();
    for (std::size_t d = 0; d < best->best.position.size(); ++d)
      params[d < names.size() ? names[d] : "x" + std::to_string(d)] = best->best.position[d];
    char date[32];
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm);
    json j = {{"algorithm", optim::to_string(a)},
              {"objective", cfg.objective.value("function", std::string())},
              {"fitness", to_fitness(best->best.cost, gait)},
              {"cost", best->best.cost},
              {"parameters", params},
              {"position", best->best.position},
              {"evaluations", best->evaluations},
              {"best_evaluation", best->best.origin},
              {"seed", best->seed},
              {"seeds", seeds},
              {"complete", best->complete},
              {"date", date},
              {"config", cfg.run_config_json(a, best->seed)}};
    if (json d = backend.describe(best->best.position); !d.is_null()) j["describe"] = std::move(d);
    gaitswarm::atomic_write_file(dir / ("best_" + optim::to_string(a) + ".json"), j.dump(2) + "\n");
  }
}

struct AlgorithmStats {
  int runs = 0;
  double mean = NAN, sd = NAN, min = NAN, max = NAN;
  std::int64_t evaluations = 0;
};

AlgorithmStats stats_of(const std::vector<RunRecord>& runs, optim::Algorithm a, bool gait) {
  AlgorithmStats s;
  std::vector<double> v;
  for (const auto& r : runs)
    if (r.algorithm == a && r.best.valid()) {
      v.push_back(to_fitness(r.best.cost, gait));
      s.evaluations += r.evaluations;
    }
  s.runs = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0;
  s.min = INFINITY;
  s.max = -INFINITY;
  for (double x : v) {
    sum += x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean = sum / static_cast<double>(v.size());
  double sq = 0;
  for (double x : v) sq += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

// Tao et al. (2021): Table 2 (time s, speed m/s), Table 3 (time s per angle), Figure 8A best F1.
const std::map<std::string, std::pair<double, double>> kPaperTable2 = {
    {"pclpso", {16.83, 0.89}}, {"cmaes", {21.02, 0.71}}, {"cfo", {21.05, 0.71}}, {"ga", {25.03, 0.60}}};
const std::map<std::string, std::map<int, double>> kPaperTable3 = {
    {"pclpso", {{30, 21.07}, {45, 21.45}, {60, 21.75}, {90, 22.40}}},
    {"cmaes", {{30, 21.32}, {45, 22.01}, {60, 22.45}, {90, 22.73}}},
    {"cfo", {{30, 21.37}, {45, 22.38}, {60, 22.67}, {90, 22.85}}},
    {"ga", {{30, 22.47}, {45, 22.58}, {60, 23.07}, {90, 23.39}}}};
const std::map<std::string, double> kPaperBest = {{"pclpso", 5.86}, {"cmaes", 4.73}, {"ga", 3.92}, {"cfo", 4.2}};

struct TestResults {
  std::vector<std::string> labels;  ///< in table order
  std::map<std::string, std::vector<fitness::ProtocolSummary>> straight, turn;
  std::map<std::string, json> straight_json, turn_json;
  fitness::ProtocolParams straight_params, turn_params;
};

void write_tables(const fs::path& dir, const CompareConfig& cfg, const std::vector<RunRecord>& runs, const TestResults* t,
                  bool gait, bool interrupted) {
  std::ostringstream md;
  md << "# gaitswarm compare: " << fs::path(cfg.source).filename().string() << "\n\n";
  if (interrupted) md << "**Interrupted**: the tables hold what was done before the stop.\n\n";
  md << "## Optimisation (" << cfg.max_evaluations << " evaluations per run, population " << cfg.population << ", "
     << cfg.seeds.size() << " seed(s))\n\n";
  md << "| algorithm | runs | best " << (gait ? "fitness" : "cost") << " mean ± sd | min | max |"
     << (gait ? " paper's best F1 (Fig. 8A) |" : "") << "\n";
  md << "|---|---|---|---|---|" << (gait ? "---|" : "") << "\n";
  for (const auto a : cfg.algorithms) {
    const auto s = stats_of(runs, a, gait);
    const std::string name = optim::to_string(a);
    md << "| " << name << " | " << s.runs << " | " << fmt(s.mean, 4) << " ± " << fmt(s.sd, 4) << " | " << fmt(s.min, 4)
       << " | " << fmt(s.max, 4) << " |";
    if (gait) md << " " << (kPaperBest.count(name) ? fmt(kPaperBest.at(name), 2) : "—") << " |";
    md << "\n";
  }
  if (t && !t->labels.empty()) {
    const auto& sp = t->straight_params;
    md << "\n## Straight " << fmt(sp.distance, 1) << " m (Table 2), " << sp.trials << " trials each, trial seed " << sp.seed
       << "\n\n";
    md << "| walk | trials | errors | falls | finished | mean time (s) | mean speed (m/s) | x_f range (mm) | paper time (s) | "
          "paper speed (m/s) |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& l : t->labels) {
      auto it = t->straight.find(l);
      if (it == t->straight.end() || it->second.empty()) continue;
      const auto& e = it->second.front();
      const std::string xf = e.x_f_min ? fmt(*e.x_f_min * 1000, 1) + " .. " + fmt(*e.x_f_max * 1000, 1) : "-";
      const auto paper = kPaperTable2.find(l);
      md << "| " << l << " | " << e.trials << " | " << e.errors << " | " << e.falls << " | " << e.finished << " | "
         << (e.finished > 0 ? fmt(e.mean_time_s, 2) : "-") << " | " << (e.finished > 0 ? fmt(e.mean_speed_mps, 3) : "-")
         << " | " << xf << " | " << (paper != kPaperTable2.end() ? fmt(paper->second.first, 2) : "—") << " | "
         << (paper != kPaperTable2.end() ? fmt(paper->second.second, 2) : "—") << " |\n";
    }
    const auto& tp = t->turn_params;
    md << "\n## Turn to a target " << fmt(tp.turn_distance, 1) << " m away (Table 3): mean time to the target (s), "
       << tp.trials << " trials per angle; (falls, not finished) when not zero\n\n";
    md << "| angle |";
    for (const auto& l : t->labels) md << " " << l << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < t->labels.size(); ++i) md << "---|";
    md << "\n";
    for (std::size_t ai = 0; ai < tp.angles.size(); ++ai) {
      const int deg = static_cast<int>(std::lround(tp.angles[ai] * 180 / std::numbers::pi));
      md << "| " << deg << "° |";
      for (const auto& l : t->labels) {
        auto it = t->turn.find(l);
        if (it == t->turn.end() || ai >= it->second.size()) {
          md << " - |";
          continue;
        }
        const auto& e = it->second[ai];
        md << " " << (e.finished > 0 ? fmt(e.mean_time_s, 2) : "-");
        const int nf = e.trials - e.finished;
        if (e.falls > 0 || nf > 0) md << " (" << e.falls << ", " << nf << ")";
        md << " |";
      }
      md << "\n";
    }
    md << "\nThe paper's Table 3 (100 trials per angle):\n\n| angle | pclpso | cmaes | cfo | ga |\n|---|---|---|---|---|\n";
    for (const int deg : {30, 45, 60, 90}) {
      md << "| " << deg << "° |";
      for (const char* a : {"pclpso", "cmaes", "cfo", "ga"}) md << " " << fmt(kPaperTable3.at(a).at(deg), 2) << " |";
      md << "\n";
    }
  }
  gaitswarm::atomic_write_file(dir / "tables.md", md.str());
}

void write_summary(const fs::path& dir, const CompareConfig& cfg, const std::vector<RunRecord>& runs, const TestResults* t,
                   bool gait, bool interrupted, double elapsed, int failures) {
  json j = {{"config", cfg.raw}, {"objective", cfg.objective.value("function", std::string())}, {"interrupted", interrupted},
            {"elapsed_s", elapsed}, {"failed_evaluation_attempts", failures}, {"max_evaluations", cfg.max_evaluations}};
  json rs = json::array();
  for (const auto& r : runs)
    rs.push_back({{"algorithm", optim::to_string(r.algorithm)},
                  {"seed", r.seed},
                  {"evaluations", r.evaluations},
                  {"best_fitness", r.best.valid() ? json(to_fitness(r.best.cost, gait)) : json(nullptr)},
                  {"best_evaluation", r.best.origin},
                  {"wall_s", r.wall_s},
                  {"failed_evaluations", r.failed_evaluations},
                  {"complete", r.complete}});
  j["runs"] = rs;
  json al = json::object();
  for (const auto a : cfg.algorithms) {
    const auto s = stats_of(runs, a, gait);
    if (s.runs == 0) continue;
    al[optim::to_string(a)] = {{"runs", s.runs},
                               {"best_fitness_mean", s.mean},
                               {"best_fitness_sd", s.sd},
                               {"best_fitness_min", s.min},
                               {"best_fitness_max", s.max},
                               {"evaluations", s.evaluations},
                               {"best_file", "best_" + optim::to_string(a) + ".json"}};
  }
  j["algorithms"] = al;
  if (t) {
    json p = json::object();
    for (const auto& l : t->labels) {
      json e = json::object();
      if (auto it = t->straight_json.find(l); it != t->straight_json.end()) e["straight"] = it->second;
      if (auto it = t->turn_json.find(l); it != t->turn_json.end()) e["turn"] = it->second;
      p[l] = e;
    }
    j["protocols"] = p;
  }
  gaitswarm::atomic_write_file(dir / "summary.json", j.dump(2) + "\n");
}

// ---- the experiment -------------------------------------------------------------------------

/// --replot: the mean curves and the figure again from DIR/curves.csv and DIR/summary.json.
int replot(const CompareConfig& cfg, const fs::path& dir) {
  const bool gait = cfg.is_gait();
  const json summary = json::parse(gaitswarm::read_file(dir / "summary.json"));
  std::vector<RunRecord> runs;
  for (const auto& r : summary.at("runs")) {
    RunRecord rec;
    rec.algorithm = optim::parse_algorithm(r.at("algorithm").get<std::string>());
    rec.seed = r.at("seed").get<std::uint64_t>();
    rec.complete = r.at("complete").get<bool>();
    runs.push_back(rec);
  }
  std::ifstream in(dir / "curves.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string alg, seed, ev, fit;
    std::getline(ss, alg, ',');
    std::getline(ss, seed, ',');
    std::getline(ss, ev, ',');
    std::getline(ss, fit, ',');
    for (auto& r : runs)
      if (optim::to_string(r.algorithm) == alg && r.seed == std::stoull(seed)) {
        const double f = std::stod(fit);
        r.trace.emplace_back(std::stoll(ev), pso::to_cost(sense_of(gait), f));
      }
  }
  write_plot(dir, cfg, runs, gait);
  logger("compare")->info("replotted {} runs into {}", runs.size(), (dir / "compare_fitness.png").string());
  return 0;
}

int run_compare(const CompareArgs& a) {
  auto log = logger("compare");
  const CompareConfig cfg = load_compare_config(a.config);
  const bool gait = cfg.is_gait();
  if (a.replot) {
    if (a.out.empty()) throw ConfigError("compare --replot needs --out DIR (a finished comparison)");
    return replot(cfg, a.out);
  }
  fs::path dir;
  if (a.out.empty()) {
    char stamp[32];
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
    dir = fs::path("runs") / (std::string(stamp) + "-compare");
  } else {
    dir = a.out;
  }
  fs::create_directories(dir);
  gaitswarm::atomic_write_file(dir / "config.json", cfg.raw.dump(2) + "\n");

  g_compare_stop = false;
  auto old_int = std::signal(SIGINT, on_compare_signal);
  auto old_term = std::signal(SIGTERM, on_compare_signal);
  struct Restore {
    decltype(old_int) i, t;
    ~Restore() {
      std::signal(SIGINT, i);
      std::signal(SIGTERM, t);
    }
  } restore{old_int, old_term};

  problem::TrainConfig tc;
  tc.run = cfg.run_config(cfg.algorithms.front(), cfg.seeds.front());
  tc.raw = cfg.run_config_json(cfg.algorithms.front(), cfg.seeds.front());
  tc.simulator.physics = cfg.physics;
  const int total_runs = static_cast<int>(cfg.algorithms.size() * cfg.seeds.size());
  log->info("{} algorithm(s) x {} seed(s) = {} runs of {} evaluations on {} worker(s); results in {}", cfg.algorithms.size(),
            cfg.seeds.size(), total_runs, cfg.max_evaluations, gait ? cfg.workers : 1, dir.string());

  Progress progress;
  std::vector<RunRecord> runs;
  std::vector<std::string> names;
  int failures = 0;
  bool interrupted = false;
  {
    ParallelEvaluator ev(tc, cfg.workers, gait ? pso::to_cost(pso::Sense::maximise, cfg.failed_fitness) : 1e300, g_compare_stop);
    const auto& backend = ev.backend();
    names = backend.parameter_names();
    const pso::SearchBox box = backend.box(), init = backend.init_box();
    std::int64_t done_evals = 0;
    const double total_evals = static_cast<double>(total_runs) * static_cast<double>(cfg.max_evaluations);
    int run_index = 0;
    for (const auto alg : cfg.algorithms) {
      for (const auto seed : cfg.seeds) {
        if (g_compare_stop) break;
        ++run_index;
        const optim::RunConfig rc = cfg.run_config(alg, seed);
        auto opt = optim::make_optimizer(rc, box, init);
        ev.begin_run(seed);
        const auto t0 = Clock::now();
        const std::string head = "run " + std::to_string(run_index) + "/" + std::to_string(total_runs) + " " +
                                 optim::to_string(alg) + " seed " + std::to_string(seed);
        ev.on_batch = [&](std::int64_t e, double best) {
          const double all = static_cast<double>(done_evals + e);
          const double el = progress.elapsed();
          const double rate = el > 0 ? all / el : 0;
          progress.show(head + ": " + std::to_string(e) + "/" + std::to_string(rc.max_evaluations) + " evaluations, best " +
                            (gait ? "fitness " : "cost ") + fmt(to_fitness(best, gait), 4) + " | total " +
                            fmt(all, 0) + "/" + fmt(total_evals, 0) + ", " + fmt(rate, 2) + " eval/s, ETA " +
                            fmt_duration(rate > 0 ? (total_evals - all) / rate : NAN),
                        false);
        };
        RunRecord rec;
        rec.algorithm = alg;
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
          interrupted = true;
        }
        rec.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
        rec.failed_evaluations = ev.failed_evaluations();
        done_evals += rec.evaluations;
        progress.show(head + (rec.complete ? " done" : " interrupted") + ": " + std::to_string(rec.evaluations) +
                          " evaluations, best " + (gait ? "fitness " : "cost ") +
                          fmt(rec.best.valid() ? to_fitness(rec.best.cost, gait) : NAN, 4) + " in " + fmt_duration(rec.wall_s) +
                          (rec.failed_evaluations ? ", " + std::to_string(rec.failed_evaluations) + " failed evaluations" : ""),
                      true);
        progress.end_line();
        runs.push_back(std::move(rec));
        write_curves(dir, runs, gait);
        write_best(dir, cfg, runs, names, backend, gait);
      }
      if (g_compare_stop) break;
    }
    failures = ev.failures();
    write_plot(dir, cfg, runs, gait);
    write_tables(dir, cfg, runs, nullptr, gait, interrupted || g_compare_stop);
    write_summary(dir, cfg, runs, nullptr, gait, interrupted || g_compare_stop, progress.elapsed(), failures);
  }  // the evaluation simulators stop here

  std::optional<TestResults> tests;
  if (gait && cfg.protocol.trials > 0 && !g_compare_stop) {
    tests.emplace();
    const auto table = walk_engine::load_parameter_table(fitness::resolve_config_path(cfg.objective.value("parameter_space", std::string())));
    const auto base = fitness::load_gait_file(cfg.objective.value("base", std::string("configs/walk/default.json")), table);
    fitness::ProtocolParams sp, tp;
    sp.protocol = fitness::Protocol::Straight;
    tp.protocol = fitness::Protocol::Turn;
    for (auto* p : {&sp, &tp}) {
      p->trials = cfg.protocol.trials;
      p->distance = p->turn_distance = cfg.protocol.distance;
      p->time_limit = cfg.protocol.time_limit;
      p->seed = cfg.protocol.seed;
      p->angles.clear();
      for (const double d : cfg.protocol.angles_deg) p->angles.push_back(d * std::numbers::pi / 180.0);
    }
    tests->straight_params = sp;
    tests->turn_params = tp;
    std::vector<ProtocolJob> jobs;
    auto add = [&](const std::string& label, const walk_engine::WalkParameters& w) {
      tests->labels.push_back(label);
      jobs.push_back({label, w, tp, {}, false});  // the long turn jobs first
      jobs.push_back({label, w, sp, {}, false});
    };
    for (const auto alg : cfg.algorithms) {
      const fs::path f = dir / ("best_" + optim::to_string(alg) + ".json");
      if (fs::exists(f)) add(optim::to_string(alg), fitness::load_gait_file(f.string(), table));
    }
    if (cfg.protocol.include_default) add("default", base);
    std::stable_sort(jobs.begin(), jobs.end(), [](const ProtocolJob& x, const ProtocolJob& y) {
      return x.params.protocol == fitness::Protocol::Turn && y.params.protocol != fitness::Protocol::Turn;
    });
    log->info("test protocols: {} walks x (straight {} m + turn at {} angles), {} trials each", tests->labels.size(),
              cfg.protocol.distance, cfg.protocol.angles_deg.size(), cfg.protocol.trials);
    const double t0 = progress.elapsed();
    run_protocol_jobs(jobs, fitness::resolve_config_path(cfg.protocol.fitness).string(), cfg.physics, cfg.workers, g_compare_stop,
                      [&](int d, int total) {
                        const double el = progress.elapsed() - t0;
                        const double rate = el > 0 ? d / el : 0;
                        progress.show("test trials " + std::to_string(d) + "/" + std::to_string(total) + ", " +
                                          fmt(rate, 2) + " trials/s, ETA " +
                                          fmt_duration(rate > 0 ? (total - d) / rate : NAN),
                                      d == total);
                      });
    progress.end_line();
    for (auto& job : jobs) {
      const auto s = fitness::summarise_trials(job.params, job.records);
      json pj = fitness::protocol_json(job.params, s);
      pj["complete"] = job.complete;
      if (job.params.protocol == fitness::Protocol::Straight) {
        tests->straight[job.label] = s;
        tests->straight_json[job.label] = pj;
      } else {
        tests->turn[job.label] = s;
        tests->turn_json[job.label] = pj;
      }
    }
  }
  interrupted = interrupted || g_compare_stop;
  write_tables(dir, cfg, runs, tests ? &*tests : nullptr, gait, interrupted);
  write_summary(dir, cfg, runs, tests ? &*tests : nullptr, gait, interrupted, progress.elapsed(), failures);
  log->info("{}: {} runs, results in {} (tables.md, curves.csv, compare_fitness.png, summary.json){}",
            interrupted ? "interrupted" : "finished", runs.size(), dir.string(), failures ? ", evaluation failures: " + std::to_string(failures) : "");
  return interrupted ? 130 : 0;
}

}  // namespace

void add_compare(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<CompareArgs>();
  auto* sub = app.add_subcommand(
      "compare", "compare optimisers on one objective (Figure 8, Tables 2-3 of the paper): curves, best walks, test protocols");
  sub->add_option("config", a->config, "compare config (configs/compare.json)")->required();
  sub->add_option("--out", a->out, "output directory (default runs/<date>-compare)");
  sub->add_flag("--replot", a->replot, "only redraw DIR's mean curves and figure from its curves.csv and summary.json");
  sub->footer("Exit status: 0 done, 1 error, 2 configuration error, 130 interrupted (results so far written).");
  sub->callback([a, &exit_code] { exit_code = run_compare(*a); });
}

}  // namespace gaitswarm::cli
