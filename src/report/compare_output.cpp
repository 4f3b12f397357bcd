#include "gaitswarm/report/compare_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/report/plots.hpp"

namespace gaitswarm::report {

namespace fs = std::filesystem;
using nlohmann::json;

std::string fixed(double v, int prec) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

void write_compare_curves(const fs::path& dir, const CompareSetup& setup, const std::vector<CompareRun>& runs) {
  std::ostringstream os;
  os << "algorithm,seed,evaluations,best_so_far_fitness\n";
  os << std::setprecision(17);  // round-trips: the same value as best_<algorithm>.json
  for (const auto& r : runs)
    for (const auto& [e, c] : r.trace)
      if (std::isfinite(c)) os << r.algorithm << "," << r.seed << "," << e << "," << pso::from_cost(setup.sense(), c) << "\n";
  gaitswarm::atomic_write_file(dir / "curves.csv", os.str());
}

namespace {

/// Best-so-far fitness of one run after `e` evaluations (the last batch that ended at or before e).
std::optional<double> value_at(const CompareRun& r, std::int64_t e, pso::Sense sense) {
  std::optional<double> v;
  for (const auto& [ev, c] : r.trace) {
    if (ev > e) break;
    if (std::isfinite(c)) v = pso::from_cost(sense, c);
  }
  return v;
}

}  // namespace

std::vector<std::string> write_compare_plot(const fs::path& dir, const CompareSetup& setup,
                                            const std::vector<CompareRun>& runs) {
  const bool gait = setup.gait;
  const std::int64_t budget = setup.max_evaluations;
  const std::int64_t step = std::max<std::int64_t>(1, budget / 300);
  std::ostringstream dat, csv;
  csv << "algorithm,evaluations,mean_best_so_far_fitness,min,max,runs\n";
  dat << std::setprecision(10);
  csv << std::setprecision(10);
  std::vector<std::string> plotted;
  double lo = INFINITY;
  for (const auto& name : setup.algorithms) {
    std::vector<const CompareRun*> rs;
    for (const auto& r : runs)
      if (r.algorithm == name && !r.trace.empty()) rs.push_back(&r);
    if (rs.empty()) continue;
    dat << "# " << name << "\n";
    for (std::int64_t e = step;; e = std::min(e + step, budget)) {
      double sum = 0, mn = INFINITY, mx = -INFINITY;
      int n = 0;
      for (const auto* r : rs) {
        // A finished run's best stays what it was (CLPSO's schedule may end before the budget);
        // an interrupted run leaves the mean where it stopped.
        if (!r->complete && r->trace.back().first < e) continue;
        if (auto v = value_at(*r, e, setup.sense())) {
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
  gp << "set terminal pngcairo size 1000,620 noenhanced font 'Sans,11'\n"
     << "set linetype 1 lc rgb '#7b1fa2'\nset linetype 2 lc rgb '#009e73'\nset linetype 3 lc rgb '#56b4e9'\n"
     << "set linetype 4 lc rgb '#e69f00'\nset linetype 5 lc rgb '#d55e00'\nset linetype 6 lc rgb '#0072b2'\n"
     << "set linetype 7 lc rgb '#000000'\nset linetype 8 lc rgb '#cc79a7'\n"
     << "set output 'compare_fitness.png'\n"
     << "set title 'Best-so-far " << (gait ? "gait fitness (" + setup.fitness + ")" : setup.function + " cost")
     << ", mean over " << setup.seeds << " seed(s); band = min..max'\n"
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
  try {
    run_gnuplot("gnuplot", dir, "compare_fitness.gp");
  } catch (const std::runtime_error&) {
    logger("compare")->warn("gnuplot failed (see {}); the data is in curves_mean.csv", (dir / "gnuplot.log").string());
  }
  return plotted;
}

namespace {

/// {name: value} of a position; x0..x(D-1) past the names, as problem::default_names.
json named_parameters(const std::vector<double>& position, const std::vector<std::string>& names) {
  json params = json::object();
  for (std::size_t d = 0; d < position.size(); ++d) {
    std::string fallback = std::to_string(d);
    fallback.insert(fallback.begin(), 'x');
    params[d < names.size() ? names[d] : fallback] = position[d];
  }
  return params;
}

}  // namespace

void write_compare_best_so_far(const fs::path& dir, const std::string& algorithm, std::uint64_t seed,
                               std::int64_t evaluations, double elapsed_s, const pso::PbestEntry& best,
                               const std::vector<std::string>& names, const json& describe) {
  char n[32];
  std::snprintf(n, sizeof n, "_e%06lld.json", static_cast<long long>(evaluations));
  const fs::path sub = dir / "best_so_far";
  fs::create_directories(sub);
  json j = {{"algorithm", algorithm},
            {"seed", seed},
            {"evaluations", evaluations},
            {"best_evaluation", best.origin},
            {"elapsed_s", elapsed_s},
            {"fitness", pso::from_cost(pso::Sense::maximise, best.cost)},
            {"parameters", named_parameters(best.position, names)}};
  if (!describe.is_null()) j["describe"] = describe;
  gaitswarm::atomic_write_file(sub / (algorithm + "_seed" + std::to_string(seed) + n), j.dump(2) + "\n");
}

void write_compare_best(const fs::path& dir, const CompareSetup& setup, const std::vector<CompareRun>& runs,
                        const std::vector<std::string>& names,
                        const std::function<json(const std::string&, std::uint64_t)>& run_config,
                        const std::function<json(const std::vector<double>&)>& describe) {
  for (const auto& a : setup.algorithms) {
    const CompareRun* best = nullptr;
    json seeds = json::array();
    for (const auto& r : runs) {
      if (r.algorithm != a) continue;
      seeds.push_back(r.seed);
      if (r.best.valid() && (!best || r.best.cost < best->best.cost)) best = &r;
    }
    if (!best) continue;
    const json params = named_parameters(best->best.position, names);
    char date[32];
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm);
    json j = {{"algorithm", a},
              {"objective", setup.function},
              {"fitness", pso::from_cost(setup.sense(), best->best.cost)},
              {"cost", best->best.cost},
              {"parameters", params},
              {"position", best->best.position},
              {"evaluations", best->evaluations},
              {"best_evaluation", best->best.origin},
              {"seed", best->seed},
              {"seeds", seeds},
              {"complete", best->complete},
              {"date", date},
              {"config", run_config(a, best->seed)}};
    if (json d = describe(best->best.position); !d.is_null()) j["describe"] = std::move(d);
    gaitswarm::atomic_write_file(dir / ("best_" + a + ".json"), j.dump(2) + "\n");
  }
}

namespace {

struct AlgorithmStats {
  int runs = 0;
  double mean = NAN, sd = NAN, min = NAN, max = NAN;
  std::int64_t evaluations = 0;
};

AlgorithmStats stats_of(const std::vector<CompareRun>& runs, const std::string& a, pso::Sense sense) {
  AlgorithmStats s;
  std::vector<double> v;
  for (const auto& r : runs)
    if (r.algorithm == a && r.best.valid()) {
      v.push_back(pso::from_cost(sense, r.best.cost));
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


}  // namespace

void write_compare_tables(const fs::path& dir, const CompareSetup& setup, const std::vector<CompareRun>& runs,
                          const CompareTests* t, bool interrupted) {
  const bool gait = setup.gait;
  std::ostringstream md;
  md << "# gaitswarm compare: " << fs::path(setup.source).filename().string() << "\n\n";
  if (interrupted) md << "**Interrupted**: the tables hold what was done before the stop.\n\n";
  md << "## Optimisation (" << setup.max_evaluations << " evaluations per run, population " << setup.population << ", "
     << setup.seeds << " seed(s))\n\n";
  md << "| algorithm | runs | best " << (gait ? "fitness" : "cost") << " mean ± sd | min | max |"
     << (gait ? " paper's best F1 (Fig. 8A) |" : "") << "\n";
  md << "|---|---|---|---|---|" << (gait ? "---|" : "") << "\n";
  for (const auto& name : setup.algorithms) {
    const auto s = stats_of(runs, name, setup.sense());
    md << "| " << name << " | " << s.runs << " | " << fixed(s.mean, 4) << " ± " << fixed(s.sd, 4) << " | " << fixed(s.min, 4)
       << " | " << fixed(s.max, 4) << " |";
    if (gait) md << " " << (kPaperBest.count(name) ? fixed(kPaperBest.at(name), 2) : "—") << " |";
    md << "\n";
  }
  if (t && !t->labels.empty()) {
    md << "\n## Straight " << fixed(t->straight_setup.distance, 1) << " m (Table 2), " << t->straight_setup.trials
       << " trials each, trial seed " << t->straight_setup.seed
       << "\n\n";
    md << "| walk | trials | errors | falls | finished | mean time (s) | mean speed (m/s) | x_f range (mm) | paper time (s) | "
          "paper speed (m/s) |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& l : t->labels) {
      auto it = t->straight.find(l);
      if (it == t->straight.end() || it->second.empty()) continue;
      const auto& e = it->second.front();
      const std::string xf = e.x_f_min ? fixed(*e.x_f_min * 1000, 1) + " .. " + fixed(*e.x_f_max * 1000, 1) : "-";
      const auto paper = kPaperTable2.find(l);
      md << "| " << l << " | " << e.trials << " | " << e.errors << " | " << e.falls << " | " << e.finished << " | "
         << (e.finished > 0 ? fixed(e.mean_time_s, 2) : "-") << " | " << (e.finished > 0 ? fixed(e.mean_speed_mps, 3) : "-")
         << " | " << xf << " | " << (paper != kPaperTable2.end() ? fixed(paper->second.first, 2) : "—") << " | "
         << (paper != kPaperTable2.end() ? fixed(paper->second.second, 2) : "—") << " |\n";
    }
    md << "\n## Turn to a target " << fixed(t->turn_setup.distance, 1) << " m away (Table 3): mean time to the target (s), "
       << t->turn_setup.trials << " trials per angle; (falls, not finished) when not zero\n\n";
    md << "| angle |";
    for (const auto& l : t->labels) md << " " << l << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < t->labels.size(); ++i) md << "---|";
    md << "\n";
    for (std::size_t ai = 0; ai < t->turn_setup.angles.size(); ++ai) {
      const int deg = static_cast<int>(std::lround(t->turn_setup.angles[ai] * 180 / std::numbers::pi));
      md << "| " << deg << "° |";
      for (const auto& l : t->labels) {
        auto it = t->turn.find(l);
        if (it == t->turn.end() || ai >= it->second.size()) {
          md << " - |";
          continue;
        }
        const auto& e = it->second[ai];
        md << " " << (e.finished > 0 ? fixed(e.mean_time_s, 2) : "-");
        const int nf = e.trials - e.finished;
        if (e.falls > 0 || nf > 0) md << " (" << e.falls << ", " << nf << ")";
        md << " |";
      }
      md << "\n";
    }
    md << "\nThe paper's Table 3 (100 trials per angle):\n\n| angle | pclpso | cmaes | cfo | ga |\n|---|---|---|---|---|\n";
    for (const int deg : {30, 45, 60, 90}) {
      md << "| " << deg << "° |";
      for (const char* a : {"pclpso", "cmaes", "cfo", "ga"}) md << " " << fixed(kPaperTable3.at(a).at(deg), 2) << " |";
      md << "\n";
    }
  }
  gaitswarm::atomic_write_file(dir / "tables.md", md.str());
}

void write_compare_summary(const fs::path& dir, const CompareSetup& setup, const std::vector<CompareRun>& runs,
                           const CompareTests* t, bool interrupted, double elapsed, int failures) {
  json j = {{"config", setup.raw}, {"objective", setup.function}, {"interrupted", interrupted},
            {"elapsed_s", elapsed}, {"failed_evaluation_attempts", failures}, {"max_evaluations", setup.max_evaluations}};
  json rs = json::array();
  for (const auto& r : runs)
    rs.push_back({{"algorithm", r.algorithm},
                  {"seed", r.seed},
                  {"evaluations", r.evaluations},
                  {"best_fitness", r.best.valid() ? json(pso::from_cost(setup.sense(), r.best.cost)) : json(nullptr)},
                  {"best_evaluation", r.best.origin},
                  {"wall_s", r.wall_s},
                  {"failed_evaluations", r.failed_evaluations},
                  {"complete", r.complete}});
  j["runs"] = rs;
  json al = json::object();
  for (const auto& a : setup.algorithms) {
    const auto s = stats_of(runs, a, setup.sense());
    if (s.runs == 0) continue;
    al[a] = {{"runs", s.runs},
                               {"best_fitness_mean", s.mean},
                               {"best_fitness_sd", s.sd},
                               {"best_fitness_min", s.min},
                               {"best_fitness_max", s.max},
                               {"evaluations", s.evaluations},
                               {"best_file", "best_" + a + ".json"}};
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

}  // namespace gaitswarm::report
