// The progress line of `gaitswarm train`.
#include "gaitswarm/experiment/train_progress.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gaitswarm::experiment {
namespace {

TEST(TrainProgress, MinutesAndSeconds) {
  EXPECT_EQ(format_minutes(725.9), "12m05s");
  EXPECT_EQ(format_minutes(0), "0m00s");
  EXPECT_EQ(format_minutes(-1), "?");
  EXPECT_EQ(format_minutes(NAN), "?");
}

TEST(TrainProgress, RateCountsFromTheFirstReading) {
  TrainProgress p("unused.json");
  const auto t0 = TrainProgress::Clock::now();
  EXPECT_EQ(p.line(100, 1000, "", t0), "evaluations 100/1000  best cost -  0.0 eval/s  ETA ?");
  // 200 more evaluations in 10 s: 20 eval/s, 700 left -> 35 s
  EXPECT_EQ(p.line(300, 1000, "-1.5", t0 + std::chrono::seconds(10)),
            "evaluations 300/1000  best cost -1.5  20.0 eval/s  ETA 0m35s");
}

}  // namespace
}  // namespace gaitswarm::experiment
