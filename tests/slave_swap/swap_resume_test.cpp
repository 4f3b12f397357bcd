// The swap daemon across a stop and --resume, and a slot whose first evaluation is given up:
// real master, swap and agents in process over loopback (tests/common/cluster.hpp).
#include <gtest/gtest.h>

#include <stdexcept>

#include "common/cluster.hpp"
#include "gaitswarm/master/history.hpp"

namespace gaitswarm::test {
namespace {

using nlohmann::json;

std::uint64_t evaluated_lines(const std::vector<json>& journal, std::uint64_t below_iteration = UINT64_MAX) {
  std::uint64_t n = 0;
  for (const auto& l : journal)
    if (l.at("evaluated").get<bool>() && l.at("iteration").get<std::uint64_t>() < below_iteration) ++n;
  return n;
}

/// One group of two agents, exchange every iteration; the deadline is off, so a slot is never
/// handed to the other agent and every report comes from the slot's own agent.
json two_agent_config(int budget) {
  json cfg = sphere_config(1, 2, 1, budget, 4);
  cfg["distributed"]["straggler_deadline_s"] = 86400;
  return cfg;
}

TEST(SwapResume, StopInTheMiddleOfAnIterationCountsEveryEvaluationOnce) {
  Cluster c(two_agent_config(40));
  c.start_master();
  c.start_swap(0);
  c.start_agent(0);  // one agent of two: iteration 0 stays open after its report
  ASSERT_TRUE(wait_until([&] { return c.swap_evaluations(0) == 1; }, 20s));

  c.stop_master("interrupted");  // Ctrl-C of the master in the middle of iteration 0
  ASSERT_TRUE(c.wait_swap_finished(0, 10s));
  ASSERT_TRUE(c.wait_finished(10s));
  ASSERT_EQ(evaluated_lines(c.journal(0)), 1U);

  c.start_master(/*resume=*/true);
  c.start_swap(0, /*resume=*/true);
  // The report is in the checkpoint and in the journal: it is counted once, not replayed.
  EXPECT_EQ(c.swap_evaluations(0), 1U);
  EXPECT_EQ(c.swap_iteration(0), 0U);

  c.start_agent(0);
  c.start_agent(0);
  ASSERT_TRUE(c.wait_finished(60s));
  ASSERT_TRUE(c.wait_swap_finished(0, 10s));
  c.expect_undisturbed_run();
  const auto journal = c.journal(0);
  // Every journaled evaluation counted exactly once by the swap, and the master's count is the
  // evaluations of the iterations before its last exchange (one exchange per iteration).
  EXPECT_EQ(c.swap_evaluations(0), evaluated_lines(journal));
  EXPECT_EQ(c.evaluations(), evaluated_lines(journal, c.exchanges()));
}

/// The config's function, whose first `failures` evaluations throw (a simulator that is away).
class FailingBackend final : public agent_client::FitnessBackend {
 public:
  FailingBackend(std::unique_ptr<agent_client::FitnessBackend> inner, int failures)
      : inner_(std::move(inner)), failures_(failures) {}
  const pso::SearchBox& box() const override { return inner_->box(); }
  const pso::SearchBox& init_box() const override { return inner_->init_box(); }
  std::vector<std::string> parameter_names() const override { return inner_->parameter_names(); }
  agent_client::Evaluation evaluate(std::span<const double> x, std::uint64_t seed) override {
    if (failures_ > 0) {
      --failures_;
      throw std::runtime_error("injected evaluation failure");
    }
    return inner_->evaluate(x, seed);
  }

 private:
  std::unique_ptr<agent_client::FitnessBackend> inner_;
  int failures_;
};

TEST(SwapUnevaluatedReport, FirstEvaluationGivenUpIsJournaledNotEvaluatedAndTheSlotGoesOn) {
  Cluster c(two_agent_config(30));
  c.start_master();
  c.start_swap(0);
  c.start_agent(0);
  // Fails all 5 attempts of its first evaluation (iteration 0), then works.
  c.start_agent(0, [](const problem::TrainConfig& config) {
    return std::make_unique<FailingBackend>(agent_client::make_backend(config), 5);
  });
  ASSERT_TRUE(c.wait_finished(90s)) << "the slot whose first evaluation was given up never reported";
  ASSERT_TRUE(c.wait_swap_finished(0, 10s));
  c.expect_undisturbed_run();

  const auto journal = c.journal(0);
  std::vector<json> skipped;  // at iteration 0 (later, the boundary rule may skip a point too)
  for (const auto& l : journal)
    if (l.at("iteration") == 0 && !l.at("evaluated").get<bool>()) skipped.push_back(l);
  ASSERT_EQ(skipped.size(), 1U);
  const int particle = skipped[0].at("particle").get<int>();
  EXPECT_EQ(skipped[0].at("iteration"), 0);
  EXPECT_TRUE(skipped[0].at("cost").is_null()) << "no cost yet";
  EXPECT_TRUE(skipped[0].at("state").at("pbest_cost").is_null());
  // The particle went on: evaluated in later iterations, each counted like every other.
  std::uint64_t evaluated_later = 0;
  for (const auto& l : journal)
    if (l.at("particle") == particle && l.at("iteration") != 0 && l.at("evaluated").get<bool>()) ++evaluated_later;
  EXPECT_GE(evaluated_later, 5U);
  EXPECT_EQ(c.swap_evaluations(0), evaluated_lines(journal));
  // history.csv: a row per evaluated journal line; the skipped evaluation has none.
  EXPECT_EQ(master::write_history_csv(c.master_dir(), {}, pso::Sense::minimise), evaluated_lines(journal));
}

}  // namespace
}  // namespace gaitswarm::test
