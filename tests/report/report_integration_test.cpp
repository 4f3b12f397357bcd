// `gaitswarm report` on a real (small) `gaitswarm train` run, the page rendered by headless
// Chromium: every plot loads, and the numbers on the page are the run's. Also an unfinished run
// (no best.json, no history.csv, a torn journal line) and bad input (exit status 2).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "../support/browser.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

using gaitswarm::test::find_chromium;
using gaitswarm::test::run;
using gaitswarm::test::slurp;

std::string attr(const std::string& dom, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex(name + "=\"([^\"]*)\""))) return "<absent>";
  return m[1];
}

std::string cell(const std::string& dom, const std::string& id) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex("id=\"" + id + "\">([^<]*)<"))) return "<absent>";
  return m[1];
}

std::string g6(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

class ReportRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    temp_ = new gaitswarm::test::TempDir("report-it");
    dir_ = new fs::path(temp_->path());
    const json cfg = {{"algorithm", "pclpso"},
                      {"objective", {{"function", "rastrigin"}, {"dimension", 10}}},
                      {"max_evaluations", 400},
                      {"seed", 11},
                      {"swarm", {{"groups", 2}, {"agents_per_group", 4}, {"exchange_period", 5}}},
                      {"distributed", {{"eval_cost_ms", 0.0}, {"retry_s", 20}}}};
    std::ofstream(*dir_ / "config.json") << cfg.dump(2);
    train_status_ = run({GAITSWARM_BINARY, "train", (*dir_ / "config.json").string(), "--out", (*dir_ / "run").string()},
                        *dir_ / "train.out", *dir_ / "train.log", 180s);
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete temp_;
  }
  void SetUp() override {
    ASSERT_EQ(train_status_, 0) << slurp(*dir_ / "train.log");
  }
  static const fs::path& dir() { return *dir_; }

  /// `gaitswarm report ARGS...`: exit status; stderr in `err`.
  static int report(std::vector<std::string> args, std::string* err = nullptr) {
    args.insert(args.begin(), {GAITSWARM_BINARY, "report"});
    const int st = run(args, *dir_ / "report.out", *dir_ / "report.err", 120s);
    if (err) *err = slurp(*dir_ / "report.err");
    return st;
  }

  /// Renders `html` in headless Chromium and returns the DOM after the load event.
  static std::string render(const fs::path& html) {
    const std::string chromium = find_chromium();
    if (chromium.empty()) {
      ADD_FAILURE() << "chromium not found (PATH or $GAITSWARM_CHROMIUM): install the Debian package chromium "
                       "(scripts/install-deps.sh does); this test renders the report page with it";
      return {};
    }
    const fs::path dom = html.parent_path() / "dom.html";
    auto argv = gaitswarm::test::chromium_headless(chromium, *dir_ / "chrome");
    argv.insert(argv.end(), {"--virtual-time-budget=10000", "--dump-dom", "file://" + fs::absolute(html).string()});
    const int st = run(argv, dom, *dir_ / "chromium.err", 120s);
    EXPECT_EQ(st, 0) << slurp(*dir_ / "chromium.err");
    return slurp(dom);
  }

  /// Every <img> of the rendered page loaded and reports the plotted point count.
  static void expect_all_images_loaded(const std::string& dom, std::size_t expected_images) {
    const std::string total = attr(dom, "data-images-total");
    EXPECT_EQ(total, std::to_string(expected_images)) << dom.substr(0, 2000);
    EXPECT_EQ(attr(dom, "data-images-loaded"), total);
    std::size_t imgs = 0;
    const std::regex img("<img [^>]*data-points=\"([0-9]+)\"");
    for (std::sregex_iterator it(dom.begin(), dom.end(), img), end; it != end; ++it) {
      ++imgs;
      EXPECT_GT(std::stoul((*it)[1]), 0u) << (*it)[0];
    }
    EXPECT_EQ(imgs, expected_images);
  }

 private:
  static inline gaitswarm::test::TempDir* temp_ = nullptr;  ///< the suite's run, removed after its last test
  static inline fs::path* dir_ = nullptr;
  static inline int train_status_ = -1;
};

TEST_F(ReportRun, PageOfAFinishedRunRendersWithEveryPlot) {
  const fs::path run_dir = dir() / "run";
  const fs::path html = dir() / "page" / "report.html";
  std::string err;
  ASSERT_EQ(report({run_dir.string(), "--out", html.string()}, &err), 0) << err;
  ASSERT_TRUE(fs::exists(html));

  // The run's own numbers, from history.csv.
  std::ifstream csv(run_dir / "history.csv");
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.rfind("time,group,agent,particle,iteration,fitness,cost,x0,", 0), 0u) << line;
  std::size_t rows = 0;
  double best = 1e300;
  while (std::getline(csv, line)) {
    ++rows;
    std::stringstream f(line);
    std::string v;
    for (int c = 0; c <= 5; ++c) std::getline(f, v, ',');
    best = std::min(best, std::stod(v));
  }
  ASSERT_GE(rows, 400u);

  const std::string dom = render(html);
  ASSERT_FALSE(dom.empty());
  expect_all_images_loaded(dom, 2 + 10);  // fitness, per group, one per parameter
  EXPECT_EQ(cell(dom, "summary-evaluations"), std::to_string(rows));
  EXPECT_EQ(attr(dom, "data-evaluations"), std::to_string(rows));
  EXPECT_EQ(cell(dom, "summary-best-fitness"), g6(best));
  std::smatch fit;
  ASSERT_TRUE(std::regex_search(dom, fit, std::regex("fitness\\.png\"[^>]*data-points=\"([0-9]+)\"")));
  EXPECT_EQ(fit[1], std::to_string(rows));
  const auto top = dom.find("id=\"top-evaluations\"");
  ASSERT_NE(top, std::string::npos);
  const std::string table = dom.substr(top, dom.find("</table>", top) - top);
  std::size_t trs = 0;
  for (auto p = table.find("<tr>"); p != std::string::npos; p = table.find("<tr>", p + 1)) ++trs;
  EXPECT_EQ(trs, 1u + 20u);  // header + top 20
  EXPECT_NE(table.find(g6(best)), std::string::npos);
  EXPECT_NE(dom.find("id=\"gait-missing\""), std::string::npos);
  EXPECT_NE(dom.find("pclpso"), std::string::npos);
}

TEST_F(ReportRun, UnfinishedRunWithTornJournal) {
  const fs::path copy = dir() / "unfinished";
  fs::copy(dir() / "run", copy, fs::copy_options::recursive);
  for (const char* f : {"best.json", "history.csv", "progress.json"}) fs::remove(copy / f);
  // Cut the last journal line in the middle, as a crash during a write would.
  const fs::path j0 = copy / "evaluations_g0.jsonl";
  std::string text = slurp(j0);
  ASSERT_GT(text.size(), 100u);
  text.resize(text.size() - 40);
  std::ofstream(j0, std::ios::binary | std::ios::trunc) << text;
  std::size_t evaluated = 0;
  for (const char* f : {"evaluations_g0.jsonl", "evaluations_g1.jsonl"}) {
    std::ifstream in(copy / f);
    std::string line;
    while (std::getline(in, line))
      if (!in.eof() && json::parse(line).at("evaluated").get<bool>()) ++evaluated;
  }
  std::string err;
  ASSERT_EQ(report({copy.string()}, &err), 0) << err;
  const fs::path html = copy / "report.html";
  const std::string page = slurp(html);
  EXPECT_NE(page.find("best.json is missing"), std::string::npos);
  EXPECT_NE(page.find("history.csv is missing"), std::string::npos);
  EXPECT_NE(page.find("torn last line"), std::string::npos);
  EXPECT_EQ(cell(page, "summary-evaluations"), std::to_string(evaluated));
  const std::string dom = render(html);
  ASSERT_FALSE(dom.empty());
  expect_all_images_loaded(dom, 2 + 10);
}

/// Bad input needs no training run: a missing, an empty and a damaged directory, no argument.
TEST(Report, BadInputExitsWithStatusTwo) {
  const gaitswarm::test::TempDir d("report-bad");
  fs::create_directories(d / "empty");
  fs::create_directories(d / "broken");
  const auto report = [&](std::vector<std::string> args, std::string& err) {
    args.insert(args.begin(), {GAITSWARM_BINARY, "report"});
    const int st = run(args, d / "out.txt", d / "err.txt", 60s);
    err = slurp(d / "err.txt");
    return st;
  };
  std::string err;
  EXPECT_EQ(report({(d / "no-such-dir").string()}, err), 2);
  EXPECT_NE(err.find("is not a directory"), std::string::npos) << err;
  EXPECT_EQ(report({(d / "empty").string()}, err), 2);
  EXPECT_NE(err.find("not a gaitswarm run directory"), std::string::npos) << err;
  std::ofstream(d / "broken" / "best.json") << "{\"cost\": ";
  EXPECT_EQ(report({(d / "broken").string()}, err), 2);
  EXPECT_NE(err.find("best.json"), std::string::npos) << err;
  std::ofstream(d / "broken" / "best.json") << "{}";
  std::ofstream(d / "broken" / "history.csv") << "not,a,history\n1,2,3\n";
  EXPECT_EQ(report({(d / "broken").string()}, err), 2);
  EXPECT_NE(err.find("history.csv"), std::string::npos) << err;
  EXPECT_EQ(report({}, err), 2);
  EXPECT_NE(err.find("RUN_DIR"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "empty" / "report.html"));
}

}  // namespace
