// The master's status page on a real `gaitswarm train --status` run: /status.json over HTTP has
// the run's groups, evaluations, best fitness and curve, the HTML page rendered by headless
// Chromium shows the same numbers, bad requests are answered and survived, and the page's
// numbers agree with the finished run's best.json.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>

#include "../support/browser.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/wait.hpp"

namespace {

namespace fs = std::filesystem;
using gaitswarm::test::wait_for;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using gaitswarm::test::slurp;


struct HttpReply {
  int status = 0;  // 0: no HTTP answer (connection refused, closed or timed out)
  std::string head, body;
};

/// Sends `request` bytes as they are to 127.0.0.1:port and reads until the server closes.
HttpReply http_raw(std::uint16_t port, const std::string& request) {
  HttpReply r;
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return r;
  timeval tv{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string in;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::send(fd, request.data(), request.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(request.size())) {
    char buf[4096];
    for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) in.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  const auto split = in.find("\r\n\r\n");
  if (in.rfind("HTTP/1.1 ", 0) != 0 || split == std::string::npos) return r;
  r.status = std::stoi(in.substr(9, 3));
  r.head = in.substr(0, split);
  r.body = in.substr(split + 4);
  return r;
}

HttpReply http_get(std::uint16_t port, const std::string& path) {
  return http_raw(port, "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
}

/// A `gaitswarm train --status 127.0.0.1:0` run of a benchmark function, slow enough (artificial
/// evaluation cost) to be watched while it runs.
class StatusRun : public ::testing::Test {
 protected:
  void SetUp() override {
    const json cfg = {{"algorithm", "pclpso"},
                      {"objective", {{"function", "rastrigin"}, {"dimension", 10}}},
                      {"max_evaluations", kBudget},
                      {"seed", 5},
                      {"swarm", {{"groups", 2}, {"agents_per_group", 3}, {"exchange_period", 2}}},
                      {"distributed", {{"eval_cost_ms", 20.0}, {"retry_s", 20}}}};
    dir_.write("config.json", cfg.dump(2));
    child_.emplace(std::vector<std::string>{GAITSWARM_BINARY, "train", (dir_ / "config.json").string(), "--out",
                                            run().string(), "--status", "127.0.0.1:0"},
                   dir_ / "train.log");
  }
  void TearDown() override {
    if (!child_->exited()) child_->stop(SIGINT, 30s);
    ::kill(-child_->pid(), SIGKILL);  // nothing of the run may outlive the test
  }
  bool wait_exit(std::chrono::milliseconds timeout) { return child_->wait_exit(timeout); }
  fs::path run() const { return dir_ / "run"; }
  std::string log() const { return slurp(dir_ / "train.log"); }
  std::uint16_t status_port() {
    std::uint16_t port = 0;
    wait_for([&] {
      std::ifstream in(run() / "status.port");
      return static_cast<bool>(in >> port) && port > 0;
    }, 30s);
    return port;
  }

  static constexpr int kBudget = 1500;
  gaitswarm::test::TempDir dir_{"status-it"};
  std::optional<gaitswarm::test::Child> child_;
};

std::optional<json> status_json(std::uint16_t port) {
  const HttpReply r = http_get(port, "/status.json");
  if (r.status != 200) return std::nullopt;
  auto j = json::parse(r.body, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

std::string cell(const std::string& dom, const std::string& id) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex("id=\"" + id + "\"[^>]*>([^<]*)<"))) return "<absent>";
  return m[1];
}

TEST_F(StatusRun, JsonAndPageShowTheRunningTraining) {
  const std::uint16_t port = status_port();
  ASSERT_GT(port, 0) << "no status.port\n" << log();

  // Wait until both groups are connected and a few exchanges are done.
  std::optional<json> s;
  ASSERT_TRUE(wait_for([&] {
    s = status_json(port);
    return s && s->at("state") == "running" && s->at("exchanges").get<int>() >= 3 &&
           s->at("groups").size() == 2 && s->at("groups")[0]["connected"] && s->at("groups")[1]["connected"];
  }, 60s)) << (s ? s->dump() : "no status") << "\n" << log();
  EXPECT_EQ(s->at("objective"), "rastrigin");
  EXPECT_EQ(s->at("algorithm"), "pclpso");
  EXPECT_EQ(s->at("max_evaluations"), kBudget);
  EXPECT_EQ(s->at("agents_per_group"), 3);
  const auto evals = s->at("evaluations").get<std::uint64_t>();
  EXPECT_GT(evals, 0u);
  EXPECT_LT(evals, static_cast<std::uint64_t>(kBudget)) << "the run finished before it could be watched";
  EXPECT_EQ(s->at("groups")[0]["evaluations"].get<std::uint64_t>() + s->at("groups")[1]["evaluations"].get<std::uint64_t>(),
            evals);
  EXPECT_GT(s->at("evaluations_per_s").get<double>(), 0.0);
  ASSERT_TRUE(s->at("best_fitness").is_number());
  // The curve is best-so-far: non-increasing cost, evaluations increasing, last point = best.
  const auto& curve = s->at("curve");
  ASSERT_GE(curve.size(), 3u);
  for (std::size_t i = 1; i < curve.size(); ++i) {
    EXPECT_GT(curve[i][0].get<double>(), curve[i - 1][0].get<double>());
    EXPECT_LE(curve[i][1].get<double>(), curve[i - 1][1].get<double>());
  }
  EXPECT_DOUBLE_EQ(curve.back()[1].get<double>(), s->at("best_fitness").get<double>());

  // Bad requests are answered and survived.
  EXPECT_EQ(http_get(port, "/nothing-here").status, 404);
  EXPECT_EQ(http_raw(port, "POST /status.json HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\n\r\n").status, 405);
  EXPECT_EQ(http_raw(port, "this is not HTTP\r\n\r\n").status, 400);
  EXPECT_NE(http_raw(port, "GET / HTTP/1.1\r\nX-Big: " + std::string(20000, 'a') + "\r\n\r\n").status, 200);
  EXPECT_EQ(http_raw(port, "GET /status.json HTTP/1.1\r\nHost: x\r\nContent-Length: 5000\r\n\r\n" + std::string(5000, 'b')).status,
            400);
  const HttpReply page = http_get(port, "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.head.find("text/html"), std::string::npos);

  // The page in a real browser: its script fetched the JSON and filled the table and the curve.
  const std::string chromium = gaitswarm::test::find_chromium();
  ASSERT_FALSE(chromium.empty()) << "chromium not found (PATH or $GAITSWARM_CHROMIUM): scripts/install-deps.sh installs it";
  auto argv = gaitswarm::test::chromium_headless(chromium, dir_ / "chrome");
  argv.insert(argv.end(), {"--virtual-time-budget=3000", "--dump-dom", "http://127.0.0.1:" + std::to_string(port) + "/"});
  const auto before = status_json(port);
  ASSERT_EQ(gaitswarm::test::run(argv, dir_ / "dom.html", dir_ / "chromium.err", 120s), 0) << slurp(dir_ / "chromium.err");
  const auto after = status_json(port);
  ASSERT_TRUE(before && after);
  const std::string dom = slurp(dir_ / "dom.html");
  EXPECT_EQ(cell(dom, "run"), s->at("run_id").get<std::string>()) << dom;
  EXPECT_EQ(cell(dom, "state"), "running");
  EXPECT_EQ(cell(dom, "budget"), std::to_string(kBudget));
  // The browser's poll happened between the two reads here.
  const auto shown = std::stoull("0" + cell(dom, "evals"));
  EXPECT_GE(shown, before->at("evaluations").get<std::uint64_t>()) << cell(dom, "evals");
  EXPECT_LE(shown, after->at("evaluations").get<std::uint64_t>());
  EXPECT_EQ(cell(dom, "error"), "");
  const std::regex row("<tr><td>([01])</td><td class=\"l good\">connected 127\\.0\\.0\\.1:[0-9]+</td><td>3</td>");
  EXPECT_EQ(std::distance(std::sregex_iterator(dom.begin(), dom.end(), row), std::sregex_iterator()), 2) << dom;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("id=\"curve-line\"[^>]*points=\"([^\"]+)\""))) << dom;
  const std::string pts = m[1];
  EXPECT_GE(static_cast<std::size_t>(std::count(pts.begin(), pts.end(), ',')), 3u) << pts;

  // The run still finishes normally, and its result is the page's last best (or better).
  ASSERT_TRUE(wait_exit(120s)) << log();
  EXPECT_EQ(child_->exit_code(), 0) << log();
  const json best = json::parse(slurp(run() / "best.json"));
  EXPECT_EQ(best["stop_reason"], "evaluation budget");
  EXPECT_LE(best["cost"].get<double>(), after->at("best_fitness").get<double>());
}

TEST(StatusFlag, BadAddressIsAConfigError) {
  const gaitswarm::test::TempDir dir("status-bad");
  std::ofstream(dir / "c.json") << json{{"algorithm", "pclpso"},
                                        {"objective", {{"function", "sphere"}, {"dimension", 2}}},
                                        {"max_evaluations", 10},
                                        {"swarm", {{"groups", 1}, {"agents_per_group", 2}, {"exchange_period", 1}}}}
                                       .dump();
  const int st = gaitswarm::test::run({GAITSWARM_BINARY, "train", (dir / "c.json").string(), "--out", (dir / "run").string(),
                                       "--status", "nowhere:80"},
                                      dir / "out", dir / "err", 60s);
  EXPECT_EQ(st, 2) << slurp(dir / "err");
  EXPECT_NE(slurp(dir / "err").find("--status"), std::string::npos) << slurp(dir / "err");
}

}  // namespace
