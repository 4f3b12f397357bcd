// CMA-ES in box coordinates and its restart from the best point (optim/cmaes.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gaitswarm/optim/algorithms.hpp"

namespace gaitswarm::optim {
namespace {

double sample_sd(const std::vector<Point>& pts, std::size_t d) {
  double m = 0, s = 0;
  for (const Point& p : pts) m += p[d];
  m /= static_cast<double>(pts.size());
  for (const Point& p : pts) s += (p[d] - m) * (p[d] - m);
  return std::sqrt(s / static_cast<double>(pts.size() - 1));
}

TEST(Cmaes, StepSizeIsTheSameFractionOfEveryRange) {
  // Ranges 1 and 100: the first samples spread sigma_fraction of each range, not one absolute
  // step (which would be 5.05 in both, clamped in the narrow variable).
  const pso::SearchBox box{{0.0, 0.0}, {1.0, 100.0}};
  const pso::SearchBox start{{0.5, 50.0}, {0.5 + 1e-9, 50.0 + 1e-9}};
  CmaesParams p;
  p.lambda = 400;
  p.sigma_fraction = 0.05;
  auto opt = make_cmaes(p, box, start, 7);
  const std::vector<Point> pts = opt->ask();
  EXPECT_NEAR(sample_sd(pts, 0), 0.05, 0.005);
  EXPECT_NEAR(sample_sd(pts, 1), 5.0, 0.5);
}

TEST(Cmaes, RestartsAtItsBestPointWhenTheBestStalls) {
  // A flat cost never gives a new best after the first generation, so with restart_generations 1
  // the second generation stalls and the third is sampled around the first generation's best
  // point (its first point, the sort being stable) with the initial step size. Without restarts
  // it is sampled around the weighted means of the better halves, away from that point.
  const pso::SearchBox box = pso::SearchBox::uniform(2, 0.0, 10.0);
  const pso::SearchBox start = pso::SearchBox::uniform(2, 5.0, 5.0 + 1e-9);
  for (const int restart : {1, 0}) {
    CmaesParams p;
    p.lambda = 400;
    p.sigma_fraction = 0.1;
    p.restart_generations = restart;
    auto opt = make_cmaes(p, box, start, 11);
    const std::vector<Point> first = opt->ask();
    opt->tell(std::vector<double>(first.size(), 1.0));
    opt->tell(std::vector<double>(opt->ask().size(), 1.0));  // the stalled generation
    const std::vector<Point> second = opt->ask();
    double mx = 0, my = 0;
    for (const Point& q : second) mx += q[0] / static_cast<double>(second.size()), my += q[1] / static_cast<double>(second.size());
    const double to_best = std::hypot(mx - first[0][0], my - first[0][1]);
    if (restart == 1) {
      EXPECT_LT(to_best, 0.2) << "around the best point";
      EXPECT_NEAR(sample_sd(second, 0), 1.0, 0.15) << "with the initial step size";
    } else {
      EXPECT_GT(std::hypot(first[0][0] - 5.0, first[0][1] - 5.0), 0.5) << "the test needs a best point off the mean";
      EXPECT_GT(to_best, 0.4) << "no restart: around the weighted mean";
    }
  }
}

TEST(Cmaes, EachRestartScalesItsStepSize) {
  // Flat cost, a restart every generation after the first: the k-th restart samples with
  // sigma0 * factor^k, here 0.1 * 0.5^k of the range 10.
  const pso::SearchBox box = pso::SearchBox::uniform(2, 0.0, 10.0);
  const pso::SearchBox start = pso::SearchBox::uniform(2, 5.0, 5.0 + 1e-9);
  CmaesParams p;
  p.lambda = 400;
  p.sigma_fraction = 0.1;
  p.restart_generations = 1;
  p.restart_sigma_factor = 0.5;
  auto opt = make_cmaes(p, box, start, 5);
  opt->tell(std::vector<double>(opt->ask().size(), 1.0));  // sets the best
  opt->tell(std::vector<double>(opt->ask().size(), 1.0));  // stalls: restart 1
  double expected = 1.0;
  for (int k = 1; k <= 3; ++k) {
    expected *= 0.5;
    const std::vector<Point> pts = opt->ask();
    EXPECT_NEAR(sample_sd(pts, 0), expected, 0.15 * expected) << "after restart " << k;
    EXPECT_NEAR(sample_sd(pts, 1), expected, 0.15 * expected) << "after restart " << k;
    opt->tell(std::vector<double>(pts.size(), 1.0));  // stalls: restart k + 1
  }
}

TEST(Cmaes, RestartKeepsSolvingASphere) {
  // Restarts must not stop convergence: on a sphere the best improves every few generations.
  const pso::SearchBox box = pso::SearchBox::uniform(5, -5.0, 5.0);
  CmaesParams p;
  p.restart_generations = 10;
  p.sigma_fraction = 0.2;
  auto opt = make_cmaes(p, box, box, 3);
  double best = 1e300;
  for (int g = 0; g < 400; ++g) {
    const std::vector<Point> pts = opt->ask();
    std::vector<double> c;
    for (const Point& x : pts) {
      double s = 0;
      for (const double v : x) s += (v - 1.0) * (v - 1.0);
      c.push_back(s);
      best = std::min(best, s);
    }
    opt->tell(c);
  }
  EXPECT_LT(best, 1e-8);
}

}  // namespace
}  // namespace gaitswarm::optim
