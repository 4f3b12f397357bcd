// `gaitswarm compare` end to end with real processes: a tiny gait comparison (own simulators, the
// NAO episode backend, the test protocols), a benchmark-function comparison, config errors, Ctrl-C.
#include <algorithm>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/wait.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CurvePoint {
  std::string algorithm;
  int seed;
  long evaluations;
  double fitness;
};

class CompareRun : public ::testing::Test {
 protected:
  /// Runs `gaitswarm ARGS...` from the source tree (configs/ found there); its exit code.
  int run(const std::vector<std::string>& args, const std::string& log_name) {
    return gaitswarm::test::run_gaitswarm(args, dir_ / log_name, std::chrono::minutes(5), GAITSWARM_SOURCE_DIR);
  }
  fs::path write_config(const json& cfg, const std::string& name = "compare.json") {
    std::ofstream(dir_ / name) << cfg.dump(2);
    return dir_ / name;
  }
  json read(const fs::path& p) {
    std::ifstream in(p);
    EXPECT_TRUE(in.good()) << p;
    return json::parse(in, nullptr, false);
  }
  std::string text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::vector<CurvePoint> curves(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "algorithm,seed,evaluations,best_so_far_fitness");
    std::vector<CurvePoint> out;
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string a, s, e, f;
      std::getline(ss, a, ',');
      std::getline(ss, s, ',');
      std::getline(ss, e, ',');
      std::getline(ss, f, ',');
      out.push_back({a, std::stoi(s), std::stol(e), std::stod(f)});
    }
    return out;
  }
  gaitswarm::test::TempDir dir_{"compare-it"};
};

json gait_objective() {
  return {{"function", "gait"},
          {"parameter_space", "configs/walk/parameters.json"},
          {"base", "configs/walk/default.json"},
          {"fitness", "configs/fitness/f1.json"},
          {"init_spread", 0.05}};
}

TEST_F(CompareRun, TinyGaitComparisonWritesCurvesBestWalksAndTables) {
  const json cfg = {{"algorithms", {"pclpso", "cmaes"}},
                    {"seeds", {1}},
                    {"max_evaluations", 20},
                    {"population", 10},
                    {"objective", gait_objective()},
                    {"workers", 2},
                    {"protocol", {{"trials", 2}, {"distance", 3.0}, {"angles_deg", {30, 90}}, {"include_default", false}}}};
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run({"compare", write_config(cfg).string(), "--out", out.string()}, "compare.log"), 0)
      << text(dir_ / "compare.log");

  // curves: per algorithm the best-so-far fitness never decreases and the last point is the budget
  std::map<std::string, std::vector<CurvePoint>> by_alg;
  for (const auto& p : curves(out / "curves.csv")) by_alg[p.algorithm].push_back(p);
  ASSERT_EQ(by_alg.size(), 2u);
  for (const auto& [alg, pts] : by_alg) {
    ASSERT_FALSE(pts.empty()) << alg;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      EXPECT_GT(pts[i].evaluations, pts[i - 1].evaluations) << alg;
      EXPECT_GE(pts[i].fitness, pts[i - 1].fitness) << alg;
    }
    // CMA-ES evaluates every point it asks for; (P)CLPSO skips particles outside the box (the
    // boundary rule) and ends with its inertia schedule, so it may count fewer.
    if (alg == "cmaes") {
      EXPECT_EQ(pts.back().evaluations, 20) << alg;
    }
    EXPECT_LE(pts.back().evaluations, 20) << alg;
    EXPECT_GE(pts.back().evaluations, 10) << alg;

    const json best = read(out / ("best_" + alg + ".json"));
    ASSERT_FALSE(best.is_discarded()) << alg;
    EXPECT_EQ(best.at("algorithm"), alg);
    EXPECT_EQ(best.at("evaluations").get<long>(), pts.back().evaluations) << alg;
    EXPECT_EQ(best.at("parameters").size(), 13u);
    EXPECT_NEAR(best.at("fitness").get<double>(), pts.back().fitness, 1e-9) << alg;
    EXPECT_TRUE(std::isfinite(best.at("fitness").get<double>())) << alg;
    // PCLPSO's particles start within 5 % of the default walk, which covers metres in 10 s;
    // CMA-ES samples with sigma = 0.3 of each range and may not have found a walk yet.
    if (alg == "pclpso") {
      EXPECT_GT(best.at("fitness").get<double>(), 0.5);
    }
    // A gait file after every improvement: increasing evaluations and fitness, the last one the
    // run's best walk.
    std::vector<fs::path> so_far;
    for (const auto& e : fs::directory_iterator(out / "best_so_far"))
      if (e.path().filename().string().rfind(alg + "_seed1_e", 0) == 0) so_far.push_back(e.path());
    std::sort(so_far.begin(), so_far.end());
    ASSERT_FALSE(so_far.empty()) << alg;
    double last_fitness = -1e300;
    long last_evaluations = 0;
    for (const auto& f : so_far) {
      const json j = read(f);
      ASSERT_FALSE(j.is_discarded()) << f;
      EXPECT_GT(j.at("evaluations").get<long>(), last_evaluations) << f;
      EXPECT_GT(j.at("fitness").get<double>(), last_fitness) << f;
      EXPECT_EQ(j.at("parameters").size(), 13u) << f;
      last_evaluations = j.at("evaluations").get<long>();
      last_fitness = j.at("fitness").get<double>();
    }
    EXPECT_NEAR(last_fitness, best.at("fitness").get<double>(), 1e-9) << alg;
    EXPECT_EQ(read(so_far.back()).at("parameters"), best.at("parameters")) << alg;
  }
  const json summary = read(out / "summary.json");
  ASSERT_FALSE(summary.is_discarded());
  EXPECT_FALSE(summary.at("interrupted").get<bool>());
  ASSERT_EQ(summary.at("runs").size(), 2u);
  for (const auto& r : summary.at("runs")) {
    // the evaluations counted by the run equal the points the curve and best file account for
    EXPECT_EQ(r.at("evaluations").get<long>(), by_alg.at(r.at("algorithm").get<std::string>()).back().evaluations);
    EXPECT_TRUE(r.at("complete").get<bool>());
    // PCLPSO's walks near the defaults always reset. CMA-ES samples far from them (sigma 0.3 of
    // each range), and which sampled gait runs on which of the two workers' simulators depends on
    // timing: now and then one leaves its robot rocking so that both reset attempts of an
    // evaluation fail (seen once in five clean CI runs; the CMA-ES result differs from run to run,
    // and a first reset attempt failed in 2 of 8 runs with the simulator of 9402beb too), and the
    // run scores it at the failure cost.
    if (r.at("algorithm") == "pclpso") {
      EXPECT_EQ(r.at("failed_evaluations").get<int>(), 0) << "walks near the defaults reset fine";
    } else {
      EXPECT_LE(r.at("failed_evaluations").get<int>(), 2) << "wild CMA-ES samples may fail a reset, rarely";
    }
  }
  const json& straight = summary.at("protocols").at("pclpso").at("straight");
  EXPECT_EQ(straight.at("trials").get<int>(), 2) << straight.dump(2);
  EXPECT_TRUE(summary.at("protocols").at("cmaes").contains("turn"));
  const std::string tables = text(out / "tables.md");
  EXPECT_NE(tables.find("Table 2"), std::string::npos) << tables;
  EXPECT_NE(tables.find("Table 3"), std::string::npos) << tables;
  EXPECT_NE(tables.find("| pclpso |"), std::string::npos) << tables;
  EXPECT_NE(tables.find("| 90° |"), std::string::npos) << tables;
  EXPECT_GT(fs::file_size(out / "compare_fitness.png"), 1000u) << text(out / "gnuplot.log");

  // the best walk is what `gaitswarm walk --params` reads
  const fs::path walked = dir_ / "walk.json";
  EXPECT_EQ(run({"walk", "--params", (out / "best_pclpso.json").string(), "--distance", "1", "--json", walked.string()},
                "walk.log"),
            0)
      << text(dir_ / "walk.log");
  const json w = read(walked);
  ASSERT_FALSE(w.is_discarded()) << text(dir_ / "walk.log");
  EXPECT_GE(w.at("distance_m").get<double>(), 1.0);
}

TEST_F(CompareRun, SphereBestIsNearZero) {
  const json cfg = {{"algorithms", {"pclpso", "clpso", "pso", "cmaes"}},
                    {"seeds", {1, 2}},
                    {"max_evaluations", 6000},
                    {"objective", {{"function", "sphere"}, {"dimension", 5}}}};
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run({"compare", write_config(cfg).string(), "--out", out.string()}, "compare.log"), 0)
      << text(dir_ / "compare.log");
  std::map<std::string, std::vector<CurvePoint>> by_run;
  for (const auto& p : curves(out / "curves.csv")) by_run[p.algorithm + std::to_string(p.seed)].push_back(p);
  ASSERT_EQ(by_run.size(), 8u);
  for (const auto& [run_name, pts] : by_run) {
    for (std::size_t i = 1; i < pts.size(); ++i) EXPECT_LE(pts[i].fitness, pts[i - 1].fitness) << run_name;
    if (run_name.rfind("cmaes", 0) == 0) {
      EXPECT_EQ(pts.back().evaluations, 6000) << run_name;
    }
    EXPECT_LE(pts.back().evaluations, 6000) << run_name;
    EXPECT_GT(pts.back().evaluations, 5000) << run_name;
    EXPECT_GE(pts.back().fitness, 0.0);
    EXPECT_LT(pts.back().fitness, 1e-2) << run_name;  // from ~1e4 at the start ([-100, 100]^5)
  }
  const json best = read(out / "best_cmaes.json");
  ASSERT_FALSE(best.is_discarded());
  for (const auto& [name, v] : best.at("parameters").items()) EXPECT_NEAR(v.get<double>(), 0.0, 1e-3) << name;
  const json summary = read(out / "summary.json");
  EXPECT_LT(summary.at("algorithms").at("cmaes").at("best_fitness_max").get<double>(), 1e-6);
  EXPECT_FALSE(summary.contains("protocols"));
}

TEST_F(CompareRun, ConfigErrorsNameTheKeyAndExitWith2) {
  json cfg = {{"algorithms", {"cmaes"}}, {"objective", {{"function", "sphere"}}}, {"workerz", 2}};
  EXPECT_EQ(run({"compare", write_config(cfg).string(), "--out", (dir_ / "o1").string()}, "e1.log"), 2);
  EXPECT_NE(text(dir_ / "e1.log").find("workerz"), std::string::npos) << text(dir_ / "e1.log");

  cfg = {{"algorithms", {"cmaes", "simplex"}}, {"objective", {{"function", "sphere"}}}};
  EXPECT_EQ(run({"compare", write_config(cfg).string()}, "e2.log"), 2);
  EXPECT_NE(text(dir_ / "e2.log").find("algorithms"), std::string::npos) << text(dir_ / "e2.log");
  EXPECT_NE(text(dir_ / "e2.log").find("simplex"), std::string::npos) << text(dir_ / "e2.log");

  json obj = gait_objective();
  obj["fitnes"] = "configs/fitness/f1.json";
  cfg = {{"objective", obj}};
  EXPECT_EQ(run({"compare", write_config(cfg).string()}, "e3.log"), 2);
  EXPECT_NE(text(dir_ / "e3.log").find("objective.fitnes"), std::string::npos) << text(dir_ / "e3.log");

  cfg = {{"objective", {{"function", "sphere"}}}, {"protocol", {{"trials", -1}}}};
  EXPECT_EQ(run({"compare", write_config(cfg).string()}, "e4.log"), 2);
  EXPECT_NE(text(dir_ / "e4.log").find("protocol.trials"), std::string::npos) << text(dir_ / "e4.log");
  EXPECT_FALSE(fs::exists(dir_ / "o1"));
}

TEST_F(CompareRun, InterruptWritesWhatIsDone) {
  const json cfg = {{"algorithms", {"cmaes", "ga"}},
                    {"seeds", {1, 2}},
                    {"max_evaluations", 10},
                    {"objective", gait_objective()},
                    {"workers", 1},
                    {"protocol", {{"trials", 0}}}};
  // Budget 10 per run, four runs. When the first run's curves appear the child is frozen
  // (SIGSTOP) before it can get far into the second, so the SIGINT it finds on SIGCONT always
  // interrupts work that is left (three runs of gait episodes): no race with the runs finishing.
  const fs::path cfg_file = write_config(cfg), out = dir_ / "out";
  gaitswarm::test::Child child({GAITSWARM_BINARY, "compare", cfg_file.string(), "--out", out.string()},
                               dir_ / "compare.log", GAITSWARM_SOURCE_DIR);
  const bool first_run_done = gaitswarm::test::wait_for([&] { return fs::exists(out / "curves.csv"); }, std::chrono::seconds(120),
                                                        std::chrono::milliseconds(1));
  child.signal(SIGSTOP);
  child.signal(SIGINT);
  child.signal(SIGCONT);
  ASSERT_TRUE(child.wait_exit(std::chrono::seconds(240))) << text(dir_ / "compare.log");
  const int status = child.status();
  ASSERT_TRUE(first_run_done) << text(dir_ / "compare.log");
  ASSERT_TRUE(WIFEXITED(status)) << text(dir_ / "compare.log");
  const json summary = read(out / "summary.json");
  ASSERT_FALSE(summary.is_discarded()) << text(dir_ / "compare.log");
  ASSERT_EQ(WEXITSTATUS(status), 130) << text(dir_ / "compare.log");
  EXPECT_TRUE(summary.at("interrupted").get<bool>());
  EXPECT_GE(summary.at("runs").size(), 1u);
  EXPECT_TRUE(summary.at("runs").at(0).at("complete").get<bool>());
  EXPECT_TRUE(fs::exists(out / "best_cmaes.json"));
  EXPECT_TRUE(fs::exists(out / "tables.md"));
}

}  // namespace
