#include <gtest/gtest.h>

#include "gaitswarm/optim/pagmo_pso.hpp"
#include "gaitswarm/optim/make_optimizer.hpp"
#include "gaitswarm/optim/run_config.hpp"
#include "gaitswarm/pso/benchmark_functions.hpp"

namespace gaitswarm::optim {
namespace {

using pso::BenchmarkFunction;
using pso::FunctionKind;

struct Case {
  Algorithm algorithm;
  double sphere_error;     // stated error reached on 10-D sphere with 30,000 evaluations
  double rastrigin_error;  // ... and on 10-D Rastrigin
};

OptimizeResult run(Algorithm a, const BenchmarkFunction& f, std::uint64_t seed,
                   std::int64_t evals = 30000) {
  RunConfig c;
  c.algorithm = a;
  c.seed = seed;
  c.max_evaluations = evals;
  auto opt = make_optimizer(c, f.box(), f.init_box());
  FunctionEvaluator ev([&f](std::span<const double> x) { return f(x); });
  return optimise(*opt, ev, evals);
}

class Baselines : public ::testing::TestWithParam<Case> {};

TEST_P(Baselines, SameSeedSameResult) {
  const BenchmarkFunction f(FunctionKind::rastrigin, 10);
  const OptimizeResult a = run(GetParam().algorithm, f, 5, 3000);
  const OptimizeResult b = run(GetParam().algorithm, f, 5, 3000);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_EQ(a.best, b.best);
  EXPECT_LE(a.evaluations, 3000);
  EXPECT_GT(a.evaluations, 0);
}

TEST_P(Baselines, ReachesStatedErrorOnSphere) {
  const BenchmarkFunction f(FunctionKind::sphere, 10);
  const OptimizeResult r = run(GetParam().algorithm, f, 1);
  EXPECT_LT(r.best.cost, GetParam().sphere_error) << to_string(GetParam().algorithm);
  EXPECT_LE(r.evaluations, 30000);
  EXPECT_DOUBLE_EQ(f(r.best.position), r.best.cost);
  EXPECT_TRUE(f.box().contains(r.best.position));
}

TEST_P(Baselines, ReachesStatedErrorOnRastrigin) {
  const BenchmarkFunction f(FunctionKind::rastrigin, 10);
  const OptimizeResult r = run(GetParam().algorithm, f, 2);
  EXPECT_LT(r.best.cost, GetParam().rastrigin_error) << to_string(GetParam().algorithm);
}

// Errors stated from the 10-D figures in docs/results.md with margin.
INSTANTIATE_TEST_SUITE_P(All, Baselines,
                         ::testing::Values(Case{Algorithm::clpso, 1e-15, 3.0},
                                           Case{Algorithm::pclpso, 1e-5, 8.0},
                                           Case{Algorithm::pso, 1e-20, 40.0},
                                           Case{Algorithm::cmaes, 1e-20, 40.0},
                                           Case{Algorithm::ga, 500.0, 40.0},
                                           Case{Algorithm::cfo, 1e-6, 1.0}),
                         [](const auto& param_info) { return to_string(param_info.param.algorithm); });

TEST(Optimise, CutsTheLastBatchAtTheBudget) {
  const BenchmarkFunction f(FunctionKind::sphere, 4);
  const OptimizeResult r = run(Algorithm::ga, f, 1, 95);  // batches of 40 then 39
  EXPECT_EQ(r.evaluations, 95);
  ASSERT_FALSE(r.trace.empty());
  EXPECT_EQ(r.trace.back().first, 95);
}

TEST(Optimise, CmaesSolvesRotatedRosenbrock) {
  // CMA-ES adapts its covariance, so a rotated valley is no harder than an axis-aligned one.
  const BenchmarkFunction f(FunctionKind::rosenbrock, 5, true, 3);
  const OptimizeResult r = run(Algorithm::cmaes, f, 3, 20000);
  EXPECT_LT(r.best.cost, 1e-6);
}

TEST(PagmoPso, RunsWithinBudgetAndImproves) {
  const BenchmarkFunction f(FunctionKind::sphere, 10);
  const auto cost = [&f](std::span<const double> x) { return f(x); };
  const OptimizeResult r = run_pagmo_pso(cost, f.box(), 3000, 4);
  EXPECT_EQ(r.evaluations, 3000);
  EXPECT_LT(r.best.cost, 1.0);
  EXPECT_EQ(run_pagmo_pso(cost, f.box(), 3000, 4).best, r.best);
  EXPECT_THROW(run_pagmo_pso(cost, f.box(), 5, 4), std::invalid_argument);
}

TEST(Factories, RejectBadParameters) {
  const auto box = pso::SearchBox::uniform(3, -1, 1);
  GaParams g;
  g.elites = 40;
  EXPECT_THROW(make_ga(g, box, box, 1), std::invalid_argument);
  CfoParams c;
  c.gamma_step = 0.0;
  EXPECT_THROW(make_cfo(c, box, box, 1000), std::invalid_argument);
  // an initialisation box outside the search box, or of another dimension
  const auto wide = pso::SearchBox::uniform(3, -2, 1), flat = pso::SearchBox::uniform(2, -1, 1);
  EXPECT_THROW(make_ga(GaParams{}, box, wide, 1), std::invalid_argument);
  EXPECT_THROW(make_cfo(CfoParams{}, box, flat, 1000), std::invalid_argument);
  PsoParams p;
  p.swarm_size = 0;
  EXPECT_THROW(make_pso(p, box, box, 1), std::invalid_argument);
  EXPECT_THROW(make_cmaes(CmaesParams{}, pso::SearchBox{{1.0}, {0.0}}, box, 1), std::invalid_argument);
}

TEST(Factories, GaAndCfoStartInTheInitialisationBox) {
  const auto box = pso::SearchBox::uniform(4, -10, 10);
  const pso::SearchBox init{{1, 2, -3, 0}, {2, 4, -1, 0.5}};
  auto inside = [&](const Point& x) {
    for (std::size_t d = 0; d < x.size(); ++d)
      if (x[d] < init.lower[d] - 1e-4 || x[d] > init.upper[d] + 1e-4) return false;  // GA: coding levels
    return true;
  };
  const auto ga = make_ga(GaParams{}, box, init, 7);
  const auto first = ga->ask();
  ASSERT_EQ(first.size(), 40u);
  double spread = 0;
  for (const Point& x : first) {
    EXPECT_TRUE(inside(x));
    spread = std::max(spread, std::abs(x[1] - first[0][1]));
  }
  EXPECT_GT(spread, 0.5);  // spread over the init box, not one point
  CfoParams cp;
  cp.probes_per_dimension = 3;
  const auto cfo = make_cfo(cp, box, init, 1000);
  const auto probes = cfo->ask();
  ASSERT_EQ(probes.size(), 12u);
  for (const Point& x : probes) EXPECT_TRUE(inside(x));
  // gamma 0: each axis's probes run along the init box's edge from its lower corner
  EXPECT_DOUBLE_EQ(probes[0][0], 1.0);
  EXPECT_DOUBLE_EQ(probes[2][0], 2.0);
  EXPECT_DOUBLE_EQ(probes[2][1], 2.0);
  // with the whole box as init box, CFO's lines span the whole box (Formato's distribution)
  const auto whole = make_cfo(cp, box, box, 1000)->ask();
  EXPECT_DOUBLE_EQ(whole[2][0], 10.0);
  EXPECT_DOUBLE_EQ(whole[0][0], -10.0);
}

// Every factory refuses an initialisation box of the wrong dimension or outside the search box
// (one shared check, optim/init_box.hpp), instead of reading past the box's arrays.
TEST(Factories, EveryOptimiserRefusesABadInitialisationBox) {
  const auto box = pso::SearchBox::uniform(3, -1, 1);
  const auto short_box = pso::SearchBox::uniform(2, -1, 1);
  const pso::SearchBox outside{{-2, -1, -1}, {0, 1, 1}};
  for (const pso::SearchBox& bad : {short_box, outside}) {
    EXPECT_THROW(make_pso(PsoParams{}, box, bad, 1), std::invalid_argument);
    EXPECT_THROW(make_cmaes(CmaesParams{}, box, bad, 1), std::invalid_argument);
    EXPECT_THROW(make_ga(GaParams{}, box, bad, 1), std::invalid_argument);
    EXPECT_THROW(make_cfo(CfoParams{}, box, bad, 100), std::invalid_argument);
  }
  EXPECT_NO_THROW(make_pso(PsoParams{}, box, box, 1));
  EXPECT_NO_THROW(make_cmaes(CmaesParams{}, box, box, 1));
}

}  // namespace
}  // namespace gaitswarm::optim
