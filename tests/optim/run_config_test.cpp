#include "gaitswarm/optim/make_optimizer.hpp"
#include "gaitswarm/optim/run_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"

namespace gaitswarm::optim {
namespace {

RunConfig parse(const std::string& text) {
  auto r = ConfigReader::from_string(text);
  return read_run_config(r);
}

TEST(RunConfig, ReadsEveryPart) {
  const RunConfig c = parse(R"({
    "algorithm": "pclpso",
    "objective": {"function": "rastrigin", "dimension": 10, "rotated": true, "rotation_seed": 3},
    "max_evaluations": 30000, "seed": 7,
    "swarm": {"groups": 4, "agents_per_group": 7, "exchange_period": 5, "pool_update": "immediate"},
    "clpso": {"refresh_gap": 5}, "ga": {"population": 20}
  })");
  EXPECT_EQ(c.algorithm, Algorithm::pclpso);
  EXPECT_EQ(c.objective.function, "rastrigin");
  EXPECT_TRUE(c.objective.rotated);
  EXPECT_EQ(c.objective.rotation_seed, 3u);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.topology, (pso::Topology{4, 7, 5}));
  EXPECT_EQ(c.pool_update, pso::PoolUpdate::immediate);
  EXPECT_EQ(c.clpso.refresh_gap, 5);
  EXPECT_EQ(c.ga.population, 20);
}

TEST(RunConfig, RejectsTyposAndBadValues) {
  EXPECT_THROW(parse(R"({"algorithm": "pclpso", "objective": {"function": "sphere"}, "sed": 1})"),
               ConfigError);
  EXPECT_THROW(parse(R"({"algorithm": "clpsoo", "objective": {"function": "sphere"}})"), ConfigError);
  EXPECT_THROW(parse(R"({"algorithm": "ga", "objective": {"function": "sphere"},
                         "swarm": {"groups": 0}})"), ConfigError);
  EXPECT_THROW(parse(R"({"algorithm": "ga", "objective": {"function": "gait"}})"), ConfigError);
  EXPECT_THROW(parse(R"({"algorithm": "ga", "objective": {"function": "sphere"},
                         "cfo": {"alpah": 0.3}})"), ConfigError);
  EXPECT_THROW(parse(R"({"algorithm": "ga"})"), ConfigError);  // objective.function required
}

TEST(RunConfig, ClpsoIsOneGroup) {
  const RunConfig c = parse(R"({"algorithm": "clpso", "objective": {"function": "sphere"},
                                "swarm": {"groups": 4}})");
  EXPECT_EQ(c.topology.groups, 1);
  const auto box = pso::SearchBox::uniform(10, -1, 1);
  EXPECT_EQ(swarm_config(c, box, box).topology.groups, 1);
}

TEST(RunConfig, ShippedBenchConfigsLoad) {
  const std::filesystem::path dir = std::filesystem::path(GAITSWARM_SOURCE_DIR) / "configs" / "bench";
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(load_run_config(entry.path())) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 3);
}

}  // namespace
}  // namespace gaitswarm::optim
