#include "gaitswarm/report/run_data.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <sstream>

#include "gaitswarm/report/csv.hpp"
#include "gaitswarm/report/report.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::report {
namespace {

namespace fs = std::filesystem;
using gaitswarm::test::slurp;

using gaitswarm::test::TempDir;

bool has_note(const std::vector<std::string>& notes, const std::string& part) {
  for (const auto& n : notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}


constexpr const char* kHeader = "time,group,agent,particle,iteration,fitness,cost,step_len,step_height\n";

TEST(History, TornAndMalformedRows) {
  std::vector<std::string> names;
  std::size_t skipped = 0;
  bool torn = false;
  const auto ev = parse_history(std::string(kHeader) +
                                    "100.5,0,127.0.0.1:4000,0,0,7.5,7.5,0.1,0.02\n"
                                    "100.2,1,127.0.0.1:4001,3,0,2.5,2.5,0.2,0.03\n"
                                    "100.7,1,127.0.0.1:4001,3,1,abc,2.5,0.2,0.03\n"  // bad number
                                    "100.8,-1,127.0.0.1:4001,3,1,1,1,0.2,0.03\n"     // negative group
                                    "100.9,0,127.0.0.1:4000,0,1,1.25,1.25,0.3\n"     // short row
                                    "101.0,0,127.0.0.1:4000,0,2,0.5,0.5,0.4,0.0",    // torn
                                names, skipped, torn);
  EXPECT_EQ(names, (std::vector<std::string>{"step_len", "step_height"}));
  EXPECT_TRUE(torn);
  EXPECT_EQ(skipped, 3u);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_DOUBLE_EQ(ev[0].time, 100.2);  // sorted by time
  EXPECT_EQ(ev[0].group, 1);
  EXPECT_EQ(ev[0].particle, 3);
  EXPECT_EQ(ev[0].agent, "127.0.0.1:4001");
  EXPECT_EQ(ev[1].params, (std::vector<double>{0.1, 0.02}));
}

TEST(History, BadHeaderIsAnInputError) {
  std::vector<std::string> names;
  std::size_t skipped = 0;
  bool torn = false;
  EXPECT_THROW(parse_history("a,b,c\n1,2,3\n", names, skipped, torn), InputError);
  EXPECT_THROW(parse_history("", names, skipped, torn), InputError);
}

TEST(LoadRun, NotARunDirectory) {
  TempDir d;
  EXPECT_THROW(load_run(d.path() / "missing"), InputError);
  d.write("file.txt", "x");
  EXPECT_THROW(load_run(d.path() / "file.txt"), InputError);
  EXPECT_THROW(load_run(d.path()), InputError);  // no run files
}

TEST(LoadRun, InvalidBestJsonIsAnInputError) {
  TempDir d;
  d.write("best.json", "{\"cost\": 1.0, ");
  EXPECT_THROW(load_run(d.path()), InputError);
}

TEST(LoadRun, UnfinishedRunFromJournals) {
  TempDir d;
  d.write("config.json", R"({"algorithm": "pclpso", "objective": {"function": "rastrigin", "dimension": 2}})");
  d.write("evaluations_g0.jsonl",
          R"({"t": 10.0, "group": 0, "agent": "a", "particle": 0, "iteration": 0, "cost": 5.0, "evaluated": true, "position": [1, 2]})"
          "\n"
          R"({"t": 12.0, "group": 0, "agent": "a", "particle": 0, "iteration": 1, "cost": 9.0, "evaluated": false, "position": [9, 9]})"
          "\n"
          "not json\n"
          R"({"t": 13.0, "group": 0, "agent": "a", "particle": 0, "iteration": 2, "cost": 3.0, "evaluated": true, "position": [1.5, 2]})"
          "\n"
          R"({"t": 14.0, "group": 0, "agent": "a", "particle": 0, "iteration": 3, "cost": 1.0, "evalu)");
  d.write("evaluations_g1.jsonl",
          R"({"t": 11.0, "group": 1, "agent": "b", "particle": 0, "iteration": 0, "cost": 4.0, "evaluated": true, "position": [0, 1]})"
          "\n");
  d.write("exchanges.jsonl", "{\"exchange\": 1, \"gbest_cost\": 4.0}\n{\"exchange\": 2, \"gb");
  const RunData run = load_run(d.path());
  ASSERT_EQ(run.evaluations.size(), 3u);
  EXPECT_DOUBLE_EQ(run.evaluations[1].time, 11.0);
  EXPECT_EQ(run.evaluations[1].group, 1);
  EXPECT_FALSE(run.maximise);
  EXPECT_DOUBLE_EQ(run.evaluations[2].fitness, 3.0);
  EXPECT_EQ(run.best_index(), 2u);
  EXPECT_EQ(run.param_names, (std::vector<std::string>{"x0", "x1"}));
  EXPECT_EQ(run.exchanges, 1u);
  EXPECT_EQ(run.last_gbest_cost, 4.0);
  EXPECT_DOUBLE_EQ(*run.wall_time_s(), 3.0);
  EXPECT_TRUE(has_note(run.notes, "best.json is missing"));
  EXPECT_TRUE(has_note(run.notes, "history.csv is missing"));
  EXPECT_TRUE(has_note(run.notes, "1 torn last line"));
  EXPECT_TRUE(has_note(run.notes, "1 malformed line"));
  EXPECT_TRUE(has_note(run.notes, "exchanges.jsonl: the last line is torn"));
}

TEST(LoadRun, GaitFitnessIsMaximisedAndNamesComeFromBestJson) {
  TempDir d;
  d.write("config.json", R"({"algorithm": "pclpso", "objective": {"function": "gait"}})");
  d.write("best.json", R"({"parameters": {"b_height": 0.02, "a_len": 0.1}, "position": [0.02, 0.1], "cost": -3.0})");
  d.write("evaluations_g0.jsonl",
          R"({"t": 1.0, "group": 0, "agent": "a", "particle": 0, "iteration": 0, "cost": -3.0, "evaluated": true, "position": [0.02, 0.1]})"
          "\n");
  const RunData run = load_run(d.path());
  EXPECT_TRUE(run.maximise);
  ASSERT_EQ(run.evaluations.size(), 1u);
  EXPECT_DOUBLE_EQ(run.evaluations[0].fitness, 3.0);
  EXPECT_EQ(run.param_names, (std::vector<std::string>{"b_height", "a_len"}));
}

TEST(Telemetry, SubsetOfColumnsAndTornLine) {
  TempDir d;
  d.write("walk_telemetry.csv", "t,torso_x,torso_y,extra\n0,0,0,1\n0.02,0.01,0.001,1\n0.04,x,0,1\n0.06,0.03");
  const Telemetry tel = read_telemetry(d.path() / "walk_telemetry.csv");
  EXPECT_EQ(tel.rows, 2u);
  EXPECT_EQ(tel.skipped_rows, 1u);
  EXPECT_TRUE(tel.torn_last_line);
  EXPECT_TRUE(tel.has("torso_y"));
  EXPECT_FALSE(tel.has("zmp_x"));
  EXPECT_DOUBLE_EQ(tel.col("torso_x")[1], 0.01);
  d.write("bad.csv", "time,x\n0,1\n");
  EXPECT_THROW(read_telemetry(d.path() / "bad.csv"), InputError);
}

/// A finished-looking run with history.csv and full telemetry, plotted by the real gnuplot.
TEST(WriteReport, PlotsEverySectionWithGnuplot) {
  TempDir d;
  std::string hist = kHeader;
  for (int i = 0; i < 60; ++i) {
    const double cost = 100.0 / (1 + i % 17) + i * 0.01;
    hist += std::to_string(1000 + i) + "," + std::to_string(i % 3) + ",127.0.0.1:1," + std::to_string(i % 5) + "," +
            std::to_string(i / 5) + "," + std::to_string(cost) + "," + std::to_string(cost) + "," +
            std::to_string(0.1 + i * 0.001) + ",0.02\n";
  }
  d.write("history.csv", hist);
  std::string tel = "t,com_plan_x,com_plan_y,com_x,com_y,zmp_x,zmp_y,swing_x,swing_z,torso_x,torso_y\n";
  for (int i = 0; i < 200; ++i) {
    const double t = i * 0.02, s = std::sin(t * 6);
    tel += std::to_string(t) + "," + std::to_string(0.1 * t) + "," + std::to_string(0.02 * s) + "," +
           std::to_string(0.1 * t + 0.001) + "," + std::to_string(0.021 * s) + "," + std::to_string(0.1 * t + 0.01 * s) +
           "," + std::to_string(0.05 * s) + "," + std::to_string(0.1 * t + 0.02 * s) + "," +
           std::to_string(std::max(0.0, 0.02 * s)) + "," + std::to_string(0.1 * t) + "," + std::to_string(0.01 * s) + "\n";
  }
  d.write("walk_telemetry.csv", tel);
  ReportOptions opt;
  opt.run_dir = d.path();
  const auto res = write_report(opt);
  EXPECT_EQ(res.html, d.path() / "report.html");
  EXPECT_EQ(res.image_dir, d.path() / "report");
  EXPECT_EQ(res.evaluations, 60u);
  EXPECT_EQ(res.images, 2u + 2u + 3u);
  for (const char* f : {"fitness.png", "fitness_groups.png", "param_000.png", "param_001.png", "gait_com_zmp.png",
                        "gait_swing.png", "gait_path.png"}) {
    EXPECT_GT(fs::file_size(res.image_dir / f), 1000u) << f;
  }
  const std::string page = slurp(res.html);
  EXPECT_NE(page.find("src=\"report/gait_path.png\""), std::string::npos);
  EXPECT_EQ(page.find("gait-missing"), std::string::npos);
  EXPECT_TRUE(has_note(res.notes, "config.json is missing"));

  opt.gnuplot = "gnuplot-that-does-not-exist";
  opt.out = d.path() / "other" / "page.html";
  try {
    write_report(opt);
    FAIL() << "expected an error without gnuplot";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot"), std::string::npos) << e.what();
  }
}

TEST(WriteReport, PartialTelemetryLeavesOutWhatIsMissing) {
  TempDir d;
  d.write("history.csv", std::string(kHeader) + "1,0,a,0,0,2,2,0.1,0.2\n2,0,a,0,1,1,1,0.1,0.3\n");
  d.write("walk_telemetry.csv", "t,torso_x,torso_y\n0,0,0\n1,0.1,0.01\n");
  ReportOptions opt;
  opt.run_dir = d.path();
  opt.out = d.path() / "out" / "r.html";
  const auto res = write_report(opt);
  EXPECT_EQ(res.images, 2u + 2u + 1u);
  EXPECT_TRUE(fs::exists(d.path() / "out" / "r" / "gait_path.png"));
  EXPECT_TRUE(has_note(res.notes, "Centre of mass"));
  EXPECT_TRUE(has_note(res.notes, "Swing foot"));
}

}  // namespace
}  // namespace gaitswarm::report
