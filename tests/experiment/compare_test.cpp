// `gaitswarm compare` in process on a benchmark function (sphere: a run takes milliseconds):
// the curves, best files, tables and summary agree with each other and with the objective, and
// --replot redraws the mean curves from curves.csv alone, also when its last line is torn.
#include "gaitswarm/experiment/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/report/csv.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class Compare : public ::testing::Test {
 protected:
  /// Runs `config` into dir/out; returns run_compare's exit code.
  int run(const json& config, bool replot = false) {
    dir_.write("compare.json", config.dump(2));
    CompareOptions o;
    o.config = (dir_ / "compare.json").string();
    o.out = out().string();
    o.replot = replot;
    return run_compare(o);
  }
  fs::path out() const { return dir_ / "out"; }
  json read_json(const std::string& name) const { return json::parse(read_file(out() / name)); }

  /// Two algorithms x two seeds of 200 evaluations on the 3-dimensional sphere.
  static json sphere() {
    return {{"algorithms", {"cmaes", "pso"}},
            {"seeds", {1, 2}},
            {"max_evaluations", 200},
            {"population", 10},
            {"workers", 1},
            {"objective", {{"function", "sphere"}, {"dimension", 3}}}};
  }

  test::TempDir dir_{"compare"};
};

TEST_F(Compare, SphereRunsAgreeAcrossCurvesBestFilesAndSummary) {
  ASSERT_EQ(run(sphere()), 0);
  // curves.csv: every run, best-so-far never worse, ending at most at the budget.
  const report::CsvTable curves = report::read_csv(out() / "curves.csv");
  ASSERT_EQ(curves.header, (std::vector<std::string>{"algorithm", "seed", "evaluations", "best_so_far_fitness"}));
  EXPECT_FALSE(curves.torn_last_line);
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, double>>> by_run;
  for (const auto& row : curves.rows)
    by_run[{row[0], row[1]}].emplace_back(*report::parse_number(row[2]), *report::parse_number(row[3]));
  ASSERT_EQ(by_run.size(), 4U);
  for (const auto& [run, points] : by_run) {
    ASSERT_FALSE(points.empty()) << run.first;
    for (std::size_t i = 1; i < points.size(); ++i) {
      EXPECT_GT(points[i].first, points[i - 1].first) << run.first << " seed " << run.second;
      EXPECT_LE(points[i].second, points[i - 1].second) << run.first << " seed " << run.second;
    }
    EXPECT_LE(points.back().first, 200) << run.first;
  }

  const json summary = read_json("summary.json");
  EXPECT_FALSE(summary.at("interrupted").get<bool>());
  EXPECT_EQ(summary.at("objective"), "sphere");
  ASSERT_EQ(summary.at("runs").size(), 4U);
  std::map<std::string, double> best_of;  // lowest cost per algorithm over its seeds
  for (const auto& r : summary.at("runs")) {
    EXPECT_TRUE(r.at("complete").get<bool>());
    EXPECT_LE(r.at("evaluations").get<int>(), 200);
    const std::string a = r.at("algorithm");
    const double f = r.at("best_fitness").get<double>();
    // The run's last curve point is its best.
    EXPECT_DOUBLE_EQ(by_run.at({a, std::to_string(r.at("seed").get<int>())}).back().second, f) << a;
    best_of[a] = best_of.count(a) ? std::min(best_of[a], f) : f;
  }
  for (const std::string a : {"cmaes", "pso"}) {
    const json& s = summary.at("algorithms").at(a);
    EXPECT_EQ(s.at("runs"), 2);
    EXPECT_LE(s.at("best_fitness_min").get<double>(), s.at("best_fitness_mean").get<double>()) << a;
    EXPECT_LE(s.at("best_fitness_mean").get<double>(), s.at("best_fitness_max").get<double>()) << a;
    EXPECT_DOUBLE_EQ(s.at("best_fitness_min").get<double>(), best_of.at(a)) << a;

    // best_<a>.json: the best seed's point, named x0..x2, whose sphere value is its fitness.
    const json best = read_json("best_" + a + ".json");
    EXPECT_EQ(best.at("algorithm"), a);
    EXPECT_DOUBLE_EQ(best.at("fitness").get<double>(), best_of.at(a)) << a;
    ASSERT_EQ(best.at("parameters").size(), 3U);
    double sum_sq = 0;
    for (const std::string n : {"x0", "x1", "x2"}) sum_sq += std::pow(best.at("parameters").at(n).get<double>(), 2);
    EXPECT_NEAR(sum_sq, best.at("fitness").get<double>(), 1e-9 * std::max(1.0, sum_sq)) << a;
    EXPECT_EQ(best.at("config").at("algorithm"), a);
    EXPECT_FALSE(best.contains("describe"));  // a benchmark function has no units
  }
  EXPECT_FALSE(summary.contains("protocols"));  // the test protocols are for gaits

  const std::string tables = read_file(out() / "tables.md");
  EXPECT_NE(tables.find("# gaitswarm compare: compare.json"), std::string::npos) << tables;
  EXPECT_NE(tables.find("| cmaes | 2 | "), std::string::npos) << tables;
  EXPECT_NE(tables.find("| pso | 2 | "), std::string::npos) << tables;
  EXPECT_EQ(tables.find("Table 2"), std::string::npos) << tables;
  EXPECT_TRUE(fs::exists(out() / "compare_fitness.gp"));
  EXPECT_EQ(read_json("config.json"), sphere());
}

TEST_F(Compare, ReplotRedrawsTheMeanCurvesFromCurvesCsv) {
  ASSERT_EQ(run(sphere()), 0);
  const std::string mean = read_file(out() / "curves_mean.csv");
  EXPECT_EQ(mean.rfind("algorithm,evaluations,mean_best_so_far_fitness,min,max,runs\n", 0), 0U) << mean;
  EXPECT_NE(mean.find("\ncmaes,200,"), std::string::npos) << mean;
  fs::remove(out() / "curves_mean.csv");
  fs::remove(out() / "curves_mean.dat");
  ASSERT_EQ(run(sphere(), /*replot=*/true), 0);
  EXPECT_EQ(read_file(out() / "curves_mean.csv"), mean);
}

TEST_F(Compare, ReplotSurvivesATornLastLine) {
  ASSERT_EQ(run(sphere()), 0);
  const std::string mean = read_file(out() / "curves_mean.csv");
  // A comparison killed while rewriting curves.csv by hand, or a copy cut short.
  atomic_write_file(out() / "curves.csv", read_file(out() / "curves.csv") + "pso,2,19");
  ASSERT_EQ(run(sphere(), /*replot=*/true), 0);
  EXPECT_EQ(read_file(out() / "curves_mean.csv"), mean);
}

TEST_F(Compare, ReplotNeedsAnOutputDirectory) {
  dir_.write("compare.json", sphere().dump());
  CompareOptions o;
  o.config = (dir_ / "compare.json").string();
  o.replot = true;
  EXPECT_THROW(run_compare(o), ConfigError);
}

TEST_F(Compare, AnUnknownKeyIsAConfigErrorBeforeAnythingIsWritten) {
  json cfg = sphere();
  cfg["seedz"] = {1};
  try {
    run(cfg);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("seedz"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out()));
}

}  // namespace
}  // namespace gaitswarm::experiment
