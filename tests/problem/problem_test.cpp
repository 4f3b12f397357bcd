// The problem description of benchmark objectives, and the seed derivation the daemons share.
#include "gaitswarm/problem/problem.hpp"

#include <gtest/gtest.h>

#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/pso/benchmark_functions.hpp"

namespace gaitswarm::problem {
namespace {

TrainConfig config(const std::string& function, int dimension) {
  return parse_train_config({{"algorithm", "pclpso"},
                             {"objective", {{"function", function}, {"dimension", dimension}}},
                             {"max_evaluations", 100}},
                            "t");
}

TEST(Problem, BenchmarkDescriptionIsTheFunctionsBoxWithNames) {
  const auto d = describe_benchmark(config("rastrigin", 3));
  ASSERT_TRUE(d);
  const pso::BenchmarkFunction f(pso::FunctionKind::rastrigin, 3);
  EXPECT_EQ(d->box.lower, f.box().lower);
  EXPECT_EQ(d->box.upper, f.box().upper);
  EXPECT_EQ(d->init_box.lower, f.init_box().lower);
  EXPECT_EQ(d->names, (std::vector<std::string>{"x0", "x1", "x2"}));
  EXPECT_FALSE(d->start_point);
}

TEST(Problem, GaitIsNotABenchmark) {
  auto c = config("sphere", 2);
  c.run.objective.function = "gait";
  EXPECT_FALSE(describe_benchmark(c));
}

TEST(Problem, DeriveSeedIsFixedAndSeparatesStreams) {
  // The value is part of every recorded run (seeds in best.json): it must never change.
  EXPECT_EQ(derive_seed(1, 0), derive_seed(1, 0, 0));
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0, 1), derive_seed(1, 0, 2));
  EXPECT_NE(derive_seed(1, 2), derive_seed(2, 1));
  EXPECT_EQ(derive_seed(1, 2, 3), 3598456366499806619ULL);  // SplitMix64 mixing, as since the first run
}

}  // namespace
}  // namespace gaitswarm::problem
