// Benchmark-function comparison of Liang et al. (2006)'s setting: 10-D, 30,000 evaluations,
// swarm size 10, 30 seeds. Prints a Markdown table of mean and standard deviation of the final
// error f(best) - f(x*) per function and algorithm (docs/results.md).
//
//   gaitswarm_pso_compare [--seeds N] [--evals N] [--dim N] [--algorithms a,b,..]
//                         [--functions f,g,..] [--rotated] [--period P]
// Algorithms: clpso (Liang's sequential pool update), clpso_sync (per-iteration update),
// pclpso4 (4 groups x 10 particles, same total budget), pclpso4_each (4 x 10, 30,000 per group),
// pclpso<G>x<K> (G groups x K particles, same total budget), pso (ours), pagmo_pso (pagmo2 pso, defaults), pagmo_pso_gbest, cmaes, ga, cfo.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gaitswarm/optim/pagmo_pso.hpp"
#include "gaitswarm/optim/make_optimizer.hpp"
#include "gaitswarm/optim/run_config.hpp"
#include "gaitswarm/pso/benchmark_functions.hpp"
#include "gaitswarm/pso/swarm.hpp"

namespace {

using namespace gaitswarm;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

int g_period = 10;

double run_one(const std::string& alg, const pso::BenchmarkFunction& f, std::int64_t evals,
               std::uint64_t seed) {
  const auto cost = [&f](std::span<const double> x) { return f(x); };
  pso::SwarmConfig sc;
  sc.box = f.box();
  sc.init_box = f.init_box();
  sc.max_evaluations = evals;
  sc.topology = {1, 10, 10};
  if (alg == "clpso" || alg == "clpso_sync") {
    sc.pool_update = alg == "clpso" ? pso::PoolUpdate::immediate : pso::PoolUpdate::per_iteration;
    return pso::run_swarm(cost, sc, seed).best.cost - f.optimum_value();
  }
  if (alg == "pclpso4" || alg == "pclpso4_each") {
    sc.topology = {4, 10, g_period};
    if (alg == "pclpso4_each") sc.max_evaluations = 4 * evals;
    return pso::run_swarm(cost, sc, seed).best.cost - f.optimum_value();
  }
  // PCLPSO with G groups of K particles sharing the total budget, "pclpso<G>x<K>" (pclpso4x3:
  // 4 groups of 3, 12 particles in all, about the swarm size of the others).
  if (alg.rfind("pclpso", 0) == 0 && alg.find('x') != std::string::npos) {
    const auto x = alg.find('x');
    sc.topology = {std::stoi(alg.substr(6, x - 6)), std::stoi(alg.substr(x + 1)), g_period};
    return pso::run_swarm(cost, sc, seed).best.cost - f.optimum_value();
  }
  if (alg == "pagmo_pso" || alg == "pagmo_pso_gbest") {
    optim::PagmoPsoOptions o;
    if (alg == "pagmo_pso_gbest") o.neighb_type = 1;
    return optim::run_pagmo_pso(cost, f.box(), evals, seed, o).best.cost - f.optimum_value();
  }
  optim::RunConfig rc;
  rc.algorithm = optim::parse_algorithm(alg);
  rc.max_evaluations = evals;
  rc.seed = seed;
  auto opt = optim::make_optimizer(rc, f.box(), f.init_box());
  optim::FunctionEvaluator ev(cost);
  return optim::optimise(*opt, ev, evals).best.cost - f.optimum_value();
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 30;
  std::int64_t evals = 30000;
  std::size_t dim = 10;
  bool rotated = false;
  std::vector<std::string> algs = {"clpso", "pclpso4", "pagmo_pso"};
  std::vector<std::string> funcs = {"sphere", "rosenbrock", "ackley", "griewank", "rastrigin", "schwefel"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--seeds") seeds = std::stoi(next());
    else if (a == "--evals") evals = std::stoll(next());
    else if (a == "--dim") dim = std::stoul(next());
    else if (a == "--algorithms") algs = split(next());
    else if (a == "--functions") funcs = split(next());
    else if (a == "--rotated") rotated = true;
    else if (a == "--period") g_period = std::stoi(next());
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  std::printf("| function |");
  for (const auto& a : algs) std::printf(" %s |", a.c_str());
  std::printf("\n|---|");
  for (std::size_t k = 0; k < algs.size(); ++k) std::printf("---|");
  std::printf("\n");
  for (const auto& fname : funcs) {
    const pso::BenchmarkFunction f(pso::parse_function_kind(fname), dim, rotated, 2006);
    std::printf("| %s |", fname.c_str());
    for (const auto& alg : algs) {
      double sum = 0.0;
      double sum2 = 0.0;
      for (int s = 0; s < seeds; ++s) {
        const double e = run_one(alg, f, evals, static_cast<std::uint64_t>(s + 1));
        sum += e;
        sum2 += e * e;
      }
      const double mean = sum / seeds;
      const double sd = seeds > 1 ? std::sqrt(std::max(0.0, (sum2 - seeds * mean * mean) / (seeds - 1))) : 0.0;
      std::printf(" %.3g ± %.2g |", mean, sd);
      std::fflush(stdout);
    }
    std::printf("\n");
  }
  return 0;
}
