// Physics transfer: how well one simulator physics predicts another on walks. Every gait (the
// --gait files and --samples vectors drawn uniformly from the parameter table's search box, each
// overlaying --base) walks --trials straight trials in physics A and in physics B from the same
// seeded start poses, with walk_trial.hpp's trial loop (the walk harness's). Prints per gait the
// mean speed in A and B, (B - A) / A, the falls and the fall agreement, then the overall figures
// and the wall time spent in each physics; --csv writes one row per gait, trial and physics.
//
//   gaitswarm_physics_transfer --gait configs/walk/default.json --gait configs/walk/layered_straight.json
//                              --gait configs/walk/pclpso_straight.json --samples 20 --seed 1 --trials 3
//                              --csv transfer.csv
//   gaitswarm_physics_transfer --gait configs/walk/pclpso_turn.json --samples 0 --physics-a fast --physics-b exact
//
// Speed is the displacement along the start line (world +x, the line the walk steers onto)
// divided by the walking time; a trial ends at --distance (m from the walk start), at --time (s)
// or when the robot falls (torso centre below 0.25 m); a gait's mean speed includes its fallen
// trials (their speed up to the fall). Trial t of every gait starts from the t-th pose of the
// harness's start noise with the same --seed (--noise-xy, --noise-yaw), so trial t of a walk
// config here is trial t of `gaitswarm_walk_harness --params` with that config. Sample k is the
// k-th vector of gaitswarm::Rng(--seed): the same seed gives the same vectors everywhere.
//
// One thread, no --jobs: sim::World is not thread-safe across instances. Every ODE world steps
// through ODE's one process-wide default threading implementation (dWorldStep in exact mode and
// in fast mode's falls), and two Worlds stepping on two threads abort in ODE's job list
// ("m_dependencies_count != 0" in ReleaseAJob). Giving each World its own
// dThreadingAllocateSelfThreadedImplementation() would lift that. The run above takes about
// 17 s on one core.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"
#include "walk_trial.hpp"

namespace we = gaitswarm::walk_engine;
namespace sim = gaitswarm::sim;
namespace bench = gaitswarm::bench;

namespace {

struct Options {
  std::vector<std::string> gait_files;
  std::string base_file = "configs/walk/default.json";
  std::string table_file = "configs/walk/parameters.json";
  int samples = 20;
  std::uint64_t seed = 1;
  int trials = 3;
  double distance = 15, max_time = 60, noise_xy = 0.05, noise_yaw = 0.17;
  std::string physics_a = "exact", physics_b = "fast";
  std::string csv;
};

/// A gait under test: a committed file (named by its stem) or a sampled vector (sample_<k>).
struct Gait {
  std::string name;
  we::WalkParameters params;
};

/// One physics' trials: results[g * trials + t] is gait g, trial t.
struct PhysicsRun {
  std::string physics;
  std::vector<bench::TrialResult> results;
  double wall_s = 0;
};

/// Per-gait comparison of physics A and B.
struct GaitSummary {
  double speed_a = 0, speed_b = 0;  ///< mean speed over the trials, m/s
  std::optional<double> relative;   ///< (B - A) / A, none if A's mean speed is 0
  int falls_a = 0, falls_b = 0;
  int agree = 0;  ///< trials on which A and B agree on fall / no fall
};

sim::PhysicsMode physics_mode(const std::string& name) {
  return name == "fast" ? sim::PhysicsMode::Fast : sim::PhysicsMode::Exact;
}

std::vector<Gait> load_gaits(const Options& o, const we::WalkParameters& base,
                             const std::vector<we::ParameterSpec>& table) {
  std::vector<Gait> gaits;
  for (const auto& file : o.gait_files)
    gaits.push_back({std::filesystem::path(file).stem().string(), we::load_walk_parameter_file(file, base, table)});
  return gaits;
}

/// `n` vectors uniform in the table's [lower, upper) box, overlaying `base`.
std::vector<Gait> sample_gaits(int n, std::uint64_t seed, const we::WalkParameters& base,
                               const std::vector<we::ParameterSpec>& table) {
  gaitswarm::Rng rng(seed);
  std::vector<Gait> gaits;
  for (int k = 0; k < n; ++k) {
    std::vector<double> x;
    for (const auto& spec : table) x.push_back(rng.uniform(spec.lower, spec.upper));
    std::ostringstream name;
    name << "sample_" << std::setw(2) << std::setfill('0') << k;
    gaits.push_back({name.str(), we::from_vector(base, x, table)});
  }
  return gaits;
}

/// The harness's start poses for trials 0 .. trials-1 (one noise stream, as its --seed).
std::vector<bench::StartPose> start_poses(const Options& o) {
  std::mt19937 rng(static_cast<std::mt19937::result_type>(o.seed));
  std::vector<bench::StartPose> starts;
  for (int t = 0; t < o.trials; ++t) starts.push_back(bench::noisy_start(rng, o.noise_xy, o.noise_yaw));
  return starts;
}

PhysicsRun run_physics(const std::string& physics, const std::vector<Gait>& gaits,
                       const std::vector<bench::StartPose>& starts, const Options& o) {
  PhysicsRun run{physics, std::vector<bench::TrialResult>(gaits.size() * starts.size()), 0};
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    bench::TrialParams tp;
    tp.physics = physics_mode(physics);
    tp.start = starts[i % starts.size()];
    tp.distance = o.distance;
    tp.max_time = o.max_time;
    run.results[i] = bench::run_trial(gaits[i / starts.size()].params, bench::WalkPlan{}, tp);
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

GaitSummary summarise(const PhysicsRun& a, const PhysicsRun& b, std::size_t gait, int trials) {
  GaitSummary s;
  for (int t = 0; t < trials; ++t) {
    const auto& ra = a.results[gait * static_cast<std::size_t>(trials) + static_cast<std::size_t>(t)];
    const auto& rb = b.results[gait * static_cast<std::size_t>(trials) + static_cast<std::size_t>(t)];
    s.speed_a += ra.forward_speed() / trials;
    s.speed_b += rb.forward_speed() / trials;
    s.falls_a += ra.fell ? 1 : 0;
    s.falls_b += rb.fell ? 1 : 0;
    s.agree += ra.fell == rb.fell ? 1 : 0;
  }
  if (s.speed_a != 0) s.relative = (s.speed_b - s.speed_a) / s.speed_a;
  return s;
}

void write_csv(const std::string& file, const std::vector<Gait>& gaits, const std::vector<PhysicsRun>& runs,
               int trials) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file);
  out << "name,trial,physics,speed,fell,distance,time\n" << std::setprecision(10);
  for (std::size_t g = 0; g < gaits.size(); ++g)
    for (int t = 0; t < trials; ++t)
      for (const auto& run : runs) {
        const auto& r = run.results[g * static_cast<std::size_t>(trials) + static_cast<std::size_t>(t)];
        out << gaits[g].name << ',' << t << ',' << run.physics << ',' << r.forward_speed() << ','
            << (r.fell ? 1 : 0) << ',' << r.forward << ',' << r.time << '\n';
      }
}

/// A fraction as a percentage with one decimal ("+2.5 %"; "n/a" if none).
std::string percent(std::optional<double> fraction, bool sign = true) {
  if (!fraction) return "n/a";
  std::ostringstream os;
  if (sign) os << std::showpos;
  os << std::fixed << std::setprecision(1) << *fraction * 100 << " %";
  return os.str();
}

/// The per-gait table and the overall figures (Markdown, for docs/benchmarks.md).
void print_summary(const std::vector<Gait>& gaits, const PhysicsRun& a, const PhysicsRun& b, int trials) {
  const std::string A = "A=" + a.physics, B = "B=" + b.physics;
  std::cout << "| gait | speed " << A << " (m/s) | speed " << B << " (m/s) | (B-A)/A | falls " << A << " | falls "
            << B << " | fall agreement |\n|---|---|---|---|---|---|---|\n";
  double worst = -1;
  std::string worst_name;
  int agree = 0, within = 0, defined = 0, within_upright = 0, upright = 0;
  for (std::size_t g = 0; g < gaits.size(); ++g) {
    const GaitSummary s = summarise(a, b, g, trials);
    std::cout << std::fixed << std::setprecision(3) << "| " << gaits[g].name << " | " << s.speed_a << " | "
              << s.speed_b << " | " << percent(s.relative) << " | " << s.falls_a << "/" << trials << " | "
              << s.falls_b << "/" << trials << " | " << s.agree << "/" << trials << " |\n";
    agree += s.agree;
    if (!s.relative) continue;
    const double rel = std::abs(*s.relative);
    ++defined;
    within += rel <= 0.03 ? 1 : 0;
    if (s.falls_a > 0) continue;
    ++upright;
    within_upright += rel <= 0.03 ? 1 : 0;
    if (rel > worst) {
      worst = rel;
      worst_name = gaits[g].name;
    }
  }
  const int all_trials = static_cast<int>(gaits.size()) * trials;
  std::cout << std::defaultfloat << std::setprecision(4) << "\nlargest |(B-A)/A| without a fall in A: "
            << (worst < 0 ? std::string("n/a") : percent(worst, false) + " (" + worst_name + ")") << "\n"
            << "fall agreement: " << agree << "/" << all_trials << " trials = "
            << (all_trials > 0 ? 100.0 * agree / all_trials : 0.0) << " %\n"
            << "within 3 %: " << within << " of " << defined << " gaits/vectors with a speed in A; " << within_upright
            << " of " << upright << " without a fall in A\n";
}

void print_wall_times(const PhysicsRun& a, const PhysicsRun& b) {
  std::cout << std::fixed << std::setprecision(1) << "wall time: " << a.physics << " " << a.wall_s << " s, "
            << b.physics << " " << b.wall_s << " s (" << a.results.size() << " trials each; A/B " << std::setprecision(2)
            << (b.wall_s > 0 ? a.wall_s / b.wall_s : 0.0) << ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"walk speed and falls of gaits in one simulator physics against another"};
  Options o;
  app.add_option("--gait", o.gait_files, "gait file (walk config, training result or {name: value}); repeatable")
      ->check(CLI::ExistingFile);
  app.add_option("--base", o.base_file, "walk config the gait files and samples overlay")->capture_default_str();
  app.add_option("--table", o.table_file, "parameter table; its [lower, upper] is the sampling box")
      ->capture_default_str();
  app.add_option("--samples", o.samples, "parameter vectors sampled uniformly from the box")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--seed", o.seed, "seed of the samples and of the start noise")->capture_default_str();
  app.add_option("--trials", o.trials, "straight walks per gait and physics")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--distance", o.distance, "stop a trial after this distance (m)")->capture_default_str();
  app.add_option("--time", o.max_time, "stop a trial after this walking time (s)")->capture_default_str();
  app.add_option("--noise-xy", o.noise_xy, "start position noise (m), like beam noise")->capture_default_str();
  app.add_option("--noise-yaw", o.noise_yaw, "start yaw noise (rad)")->capture_default_str();
  app.add_option("--physics-a", o.physics_a, "reference physics")->check(CLI::IsMember({"exact", "fast"}))->capture_default_str();
  app.add_option("--physics-b", o.physics_b, "physics held against A")->check(CLI::IsMember({"exact", "fast"}))->capture_default_str();
  app.add_option("--csv", o.csv, "one row per gait, trial and physics: name,trial,physics,speed,fell,distance,time");
  CLI11_PARSE(app, argc, argv);

  const auto table = we::load_parameter_table(o.table_file);
  const auto base = we::load_walk_parameters(o.base_file, table);
  auto gaits = load_gaits(o, base, table);
  for (auto& g : sample_gaits(o.samples, o.seed, base, table)) gaits.push_back(std::move(g));
  if (gaits.empty()) {
    std::cerr << "nothing to run: give --gait files or --samples > 0\n";
    return 2;
  }
  const auto starts = start_poses(o);
  const PhysicsRun a = run_physics(o.physics_a, gaits, starts, o);
  const PhysicsRun b = run_physics(o.physics_b, gaits, starts, o);
  if (!o.csv.empty()) write_csv(o.csv, gaits, {a, b}, o.trials);
  print_summary(gaits, a, b, o.trials);
  print_wall_times(a, b);
  return 0;
}
