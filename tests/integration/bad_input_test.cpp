// Bad input against the real `gaitswarm` processes a user runs: hostile peers on the ports of
// `gaitswarm master`, `swap` and `sim` while a legitimate run or client is served, and a table
// of config files with errors for every subcommand that reads one (exit code 2, one message
// naming the file and the key, no output written).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/hostile_peer.hpp"
#include "support/files.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using gaitswarm::test::slurp;
using nlohmann::json;
using gaitswarm::test::HostilePeer;
using gaitswarm::test::wait_until;
using namespace std::chrono_literals;


/// A real `gaitswarm` child process (test::Child) with stdout and stderr in `log`; stopped by the
/// destructor (SIGTERM, then SIGKILL after 5 s).
class Proc {
 public:
  Proc(std::vector<std::string> args, fs::path log) : log_(std::move(log)) {
    args.insert(args.begin(), GAITSWARM_BINARY);
    child_.emplace(args, log_);
  }
  ~Proc() {
    if (!child_->exited()) child_->stop(SIGTERM, 5s);
  }
  Proc(const Proc&) = delete;
  Proc& operator=(const Proc&) = delete;

  bool wait_exit(std::chrono::milliseconds timeout) { return child_->wait_exit(timeout); }
  bool running() { return !child_->exited(); }
  int exit_code() const { return child_->exit_code(); }
  std::string log() const { return slurp(log_); }
  bool log_has(const std::string& phrase, std::chrono::milliseconds timeout = 3000ms) const {
    return wait_until([&] { return log().find(phrase) != std::string::npos; }, timeout);
  }

 private:
  fs::path log_;
  std::optional<gaitswarm::test::Child> child_;
};

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.write("token", std::string(kToken) + "\n");
    ::chmod((dir_ / "token").c_str(), 0600);
  }
  /// Waits for a port file the process writes; 0 on timeout.
  static int port_from(const fs::path& file, const std::string& key = "") {
    int port = 0;
    wait_until([&] {
      const std::string text = slurp(file);
      if (key.empty()) {
        port = std::atoi(text.c_str());
      } else {
        const auto j = json::parse(text, nullptr, false);
        if (!j.is_discarded() && j.contains(key)) port = j.at(key).get<int>();
      }
      return port > 0;
    }, 20s);
    return static_cast<int>(port);
  }
  /// Runs the binary to completion in the source tree (configs/ found), output in `log`.
  int run_cli(const std::string& args, const fs::path& log) {
    const std::string cmd = "cd '" GAITSWARM_SOURCE_DIR "' && '" GAITSWARM_BINARY "' " + args + " > '" +
                            log.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static constexpr const char* kToken = "integration-bad-input-token-0123456789";
  gaitswarm::test::TempDir dir_{"bad-input"};
};

std::string hello_frame(const std::string& role, int group, const std::string& run = "", int version = 1) {
  auto e = gaitswarm::net::make_envelope(
      run, gaitswarm::net::Hello{role, group, gaitswarm::net::to_hex(gaitswarm::net::random_bytes(gaitswarm::net::kNonceSize))});
  e.version = version;
  return gaitswarm::net::encode_frame(gaitswarm::net::encode_envelope(e));
}

/// The transport and handshake attacks every daemon port must survive. `role`/`group` are
/// what a legitimate client of that port would say.
void attack_daemon_port(int port, const std::string& role, int group, const Proc& p) {
  {
    SCOPED_TRACE("2 GB header");
    HostilePeer h(static_cast<std::uint16_t>(port));
    h.send(std::string("\x80\x00\x00\x00", 4));
    EXPECT_TRUE(h.closed_by_peer());
    EXPECT_TRUE(p.log_has("2147483648-byte frame")) << p.log();
  }
  {
    SCOPED_TRACE("garbage");
    HostilePeer h(static_cast<std::uint16_t>(port));
    h.send(std::string("\x00\x00\x00\x04\x01\x02\x03\x04", 8));
    EXPECT_TRUE(h.closed_by_peer());
    EXPECT_TRUE(p.log_has("payload is not valid JSON")) << p.log();
  }
  {
    SCOPED_TRACE("truncated");
    HostilePeer h(static_cast<std::uint16_t>(port));
    h.send(hello_frame(role, group).substr(0, 25));
    h.close();
    EXPECT_TRUE(p.log_has("peer closed the connection")) << p.log();
  }
  {
    SCOPED_TRACE("wrong version");
    HostilePeer h(static_cast<std::uint16_t>(port));
    h.send(hello_frame(role, group, "", 9));
    EXPECT_TRUE(h.closed_by_peer());
    EXPECT_TRUE(p.log_has("protocol version 9, this build speaks 1")) << p.log();
  }
  {
    SCOPED_TRACE("wrong run id");
    HostilePeer h(static_cast<std::uint16_t>(port));
    h.send(hello_frame(role, group, "run-not-this-one"));
    EXPECT_TRUE(h.closed_by_peer());
    EXPECT_TRUE(p.log_has("client wants run \"run-not-this-one\"")) << p.log();
  }
  {
    SCOPED_TRACE("wrong token");
    HostilePeer h(static_cast<std::uint16_t>(port));
    EXPECT_FALSE(h.handshake(gaitswarm::net::Token("some-other-secret-value"), role, group));
    EXPECT_TRUE(h.closed_by_peer());
    EXPECT_TRUE(p.log_has("does not hold the shared token")) << p.log();
  }
}

// A real master + swap + 2 agents run a small sphere problem; hostile peers hit the master's
// and the swap's ports meanwhile. The run must finish normally with the full budget.
TEST_F(BadInput, MasterAndSwapProcessesDropHostilePeersAndTheRunFinishes) {
  const json cfg = {{"algorithm", "pclpso"},
                    {"objective", {{"function", "sphere"}, {"dimension", 4}}},
                    {"max_evaluations", 400},
                    {"seed", 3},
                    {"swarm", {{"groups", 1}, {"agents_per_group", 2}, {"exchange_period", 2}}},
                    {"distributed", {{"eval_cost_ms", 20}, {"retry_s", 10}}}};
  const fs::path cf = write("run.json", cfg.dump());
  const std::string tok = (dir_ / "token").string();
  Proc master({"master", "--config", cf.string(), "--listen", "127.0.0.1:0", "--out", (dir_ / "run").string(),
               "--port-file", (dir_ / "master.port").string(), "--token-file", tok},
              dir_ / "master.log");
  const int mport = port_from(dir_ / "master.port");
  ASSERT_GT(mport, 0) << master.log();
  Proc swap({"swap", "--master", "127.0.0.1:" + std::to_string(mport), "--group", "0", "--state-dir",
             (dir_ / "run").string(), "--port-file", (dir_ / "swap.port").string(), "--token-file", tok},
            dir_ / "swap.log");
  const int sport = port_from(dir_ / "swap.port");
  ASSERT_GT(sport, 0) << swap.log();
  Proc a0({"agent", "--swap", "127.0.0.1:" + std::to_string(sport), "--token-file", tok}, dir_ / "agent0.log");
  Proc a1({"agent", "--swap", "127.0.0.1:" + std::to_string(sport), "--token-file", tok}, dir_ / "agent1.log");
  ASSERT_TRUE(wait_until([&] { return fs::exists(dir_ / "run" / "evaluations_g0.jsonl"); }, 20s)) << swap.log();

  attack_daemon_port(mport, "swap", 0, master);
  attack_daemon_port(sport, "agent", -1, swap);
  EXPECT_TRUE(master.running()) << master.log();
  EXPECT_TRUE(swap.running()) << swap.log();
  ASSERT_FALSE(fs::exists(dir_ / "run" / "best.json") &&
               json::parse(slurp(dir_ / "run" / "best.json")).value("stop_reason", json()).is_string())
      << "the run ended before the attacks were over; raise the budget";

  ASSERT_TRUE(master.wait_exit(90s)) << master.log();
  EXPECT_EQ(master.exit_code(), 0) << master.log();
  ASSERT_TRUE(swap.wait_exit(20s)) << swap.log();
  EXPECT_EQ(swap.exit_code(), 0) << swap.log();
  const auto best = json::parse(slurp(dir_ / "run" / "best.json"));
  EXPECT_EQ(best.at("stop_reason"), "evaluation budget");
  EXPECT_GE(best.at("evaluations").get<int>(), 400);
  EXPECT_LT(best.at("evaluations").get<int>(), 404);
  EXPECT_TRUE(best.at("cost").is_number());
  // The legitimate agents never lost their session: each got a slot once, never again.
  const std::string sl = swap.log();
  std::size_t slots = 0;
  for (auto pos = sl.find(" has slot "); pos != std::string::npos; pos = sl.find(" has slot ", pos + 1)) ++slots;
  EXPECT_EQ(slots, 2U) << sl;
}

// `gaitswarm sim`: bad frames on the agent and the monitor port drop (agent port, oversized
// monitor frames) or are refused (monitor commands), and a real client is served afterwards.
TEST_F(BadInput, SimDropsBadAgentFramesRefusesBadTrainerCommandsAndServesAProbe) {
  Proc sim({"sim", "--agent-port", "0", "--server-port", "0", "--port-file", (dir_ / "sim.ports").string()},
           dir_ / "sim.log");
  const int aport = port_from(dir_ / "sim.ports", "agent_port");
  const int mport = port_from(dir_ / "sim.ports", "monitor_port");
  ASSERT_GT(aport, 0) << sim.log();
  ASSERT_GT(mport, 0) << sim.log();
  auto frame = [](const std::string& s) {
    const auto n = static_cast<std::uint32_t>(s.size());
    std::string h = {static_cast<char>(n >> 24), static_cast<char>(n >> 16), static_cast<char>(n >> 8), static_cast<char>(n)};
    return h + s;
  };
  // A monitor that stays connected all along: it must keep getting frames.
  HostilePeer watcher(static_cast<std::uint16_t>(mport));
  {
    HostilePeer h(static_cast<std::uint16_t>(aport));
    h.send(std::string("\x80\x00\x00\x00", 4));
    EXPECT_TRUE(h.closed_by_peer());
    EXPECT_TRUE(sim.log_has("frame of 2147483648 bytes exceeds")) << sim.log();
  }
  {
    HostilePeer h(static_cast<std::uint16_t>(aport));
    h.send(frame("(scene rsg/agent/nao/nao.rsg 0)(init (unum 1)"));
    EXPECT_TRUE(h.closed_by_peer());
    EXPECT_TRUE(sim.log_has("malformed frame")) << sim.log();
  }
  {
    HostilePeer h(static_cast<std::uint16_t>(aport));
    h.send(frame("(scene rsg/agent/nao/nao.rsg 0)").substr(0, 12));
    h.close();
    EXPECT_TRUE(sim.log_has("connection closed in the middle of a frame")) << sim.log();
  }
  // A real agent (probe, sync mode) runs cycles meanwhile: trainer commands are handled per cycle.
  Proc probe({"probe", "--port", std::to_string(aport), "--cycles", "1500", "--timeout-ms", "20000"}, dir_ / "probe.log");
  {
    HostilePeer h(static_cast<std::uint16_t>(mport));
    h.send(frame("(ball (pos 1 2"));
    h.send(frame("(launchmissiles 1)"));
    h.send(frame("(ball (pos nan 0 0))"));
    EXPECT_TRUE(sim.log_has("trainer: malformed frame ignored", 20s)) << sim.log();
    EXPECT_TRUE(sim.log_has("trainer: unknown command 'launchmissiles' ignored", 20s)) << sim.log();
    EXPECT_FALSE(h.closed_by_peer(200ms)) << "a refused trainer command must not drop the monitor";
    h.send(std::string("\x80\x00\x00\x00", 4));
    EXPECT_TRUE(h.closed_by_peer());
    EXPECT_TRUE(wait_until([&] {
      const std::string l = sim.log();
      const auto first = l.find("frame of 2147483648 bytes exceeds");
      return first != std::string::npos && l.find("frame of 2147483648 bytes exceeds", first + 1) != std::string::npos;
    }, 3s)) << "the oversized monitor frame is logged too\n" << sim.log();
  }
  EXPECT_TRUE(sim.running()) << sim.log();
  ASSERT_TRUE(probe.wait_exit(60s)) << probe.log();
  EXPECT_EQ(probe.exit_code(), 0) << probe.log() << sim.log();
  EXPECT_FALSE(watcher.closed_by_peer(300ms)) << sim.log();
  EXPECT_TRUE(sim.running()) << sim.log();
}

// Config files with errors: exit 2, a message naming the file and the key, no output written.
TEST_F(BadInput, ConfigErrorsExitWith2AndNameTheFileAndKey) {
  const json good = {{"algorithm", "pclpso"},
                     {"objective", {{"function", "sphere"}, {"dimension", 4}}},
                     {"max_evaluations", 40},
                     {"swarm", {{"groups", 1}, {"agents_per_group", 2}, {"exchange_period", 2}}}};
  auto with = [&](const std::function<void(json&)>& f) {
    json j = good;
    f(j);
    return j.dump();
  };
  const fs::path bad_fitness = write("bad_fitness.json", R"({"function": "F1", "fall": {"max_tilt_deg": 500}})");
  const fs::path bad_walk = write("bad_walk.json", R"({"optimised": {"step_lenght": 0.05}})");
  const fs::path bad_table = write("bad_table.json", R"({"parameters": [{"name": "step_length"}]})");
  struct Case {
    // name: also the config file's name; text: its content ("" = no such file, "-" = no file:
    // a command-line error); command: FILE = the file, OUT = an output path that must not
    // appear; phrase: the message names the key or the problem; named: the file the message
    // must name ("" = this case's file).
    Case(std::string n, std::string t, std::string c, std::string p, std::string f = "")
        : name(std::move(n)), text(std::move(t)), command(std::move(c)), phrase(std::move(p)), named(std::move(f)) {}
    std::string name, text, command, phrase, named;
  };
  const std::vector<Case> cases = {
      {"train_malformed.json", R"({"algorithm": "pclpso",)", "train FILE --out OUT", "invalid JSON"},
      {"train_type.json", with([](json& j) { j["max_evaluations"] = "many"; }), "train FILE --out OUT",
       "key \"max_evaluations\""},
      {"train_unknown.json", with([](json& j) { j["max_evalutions"] = 10; }), "train FILE --out OUT", "max_evalutions"},
      {"train_range.json", with([](json& j) { j["swarm"]["agents_per_group"] = 0; }), "train FILE --out OUT",
       "swarm.agents_per_group"},
      {"train_nested_unknown.json", with([](json& j) { j["distributed"] = {{"retry", 3}}; }), "train FILE --out OUT",
       "distributed.retry"},
      {"train_missing.json", "", "train FILE --out OUT", "cannot open file"},
      {"train_gait_fitness.json",
       with([&](json& j) {
         j["objective"] = {{"function", "gait"}, {"parameter_space", "configs/walk/parameters.json"},
                           {"base", "configs/walk/default.json"}, {"fitness", bad_fitness.string()}};
       }),
       "train FILE --out OUT", "fall.max_tilt_deg", "bad_fitness.json"},
      {"train_layered.json", R"({"layered": [{"name": "s1", "config": ")" + (dir_ / "train_malformed.json").string() + R"("}]})",
       "train FILE --out OUT", "invalid JSON", "train_malformed.json"},
      {"master_range.json", with([](json& j) { j["distributed"] = {{"wall_time_s", -1}}; }),
       "master --config FILE --out OUT --token-file " + (dir_ / "token").string(), "distributed.wall_time_s"},
      {"master_malformed.json", "{]", "master --config FILE --out OUT --token-file " + (dir_ / "token").string(),
       "invalid JSON"},
      {"master_algorithm.json", with([](json& j) { j["algorithm"] = "cmaes"; }),
       "master --config FILE --out OUT --token-file " + (dir_ / "token").string(), "key \"algorithm\""},
      {"compare_unknown.json", R"({"objective": {"function": "sphere"}, "workerz": 2})", "compare FILE --out OUT",
       "workerz"},
      {"compare_malformed.json", R"({"objective": )", "compare FILE --out OUT", "not valid JSON"},
      {"walk_params.json", slurp(bad_walk), "walk --params FILE --json OUT", "step_lenght"},
      {"walk_table.json", slurp(bad_table), "walk --table FILE --json OUT", "FILE"},
      {"eval_params_missing.json", "", "eval --params FILE --json OUT", "cannot open file"},
      {"eval_fitness.json", slurp(bad_fitness), "eval --fitness-config FILE --json OUT", "fall.max_tilt_deg"},
      {"eval_fitness_type.json", R"({"function": 1})", "eval --fitness-config FILE --json OUT", "key \"function\""},
      {"sim_option", "-", "sim --physics wobbly --agent-port 0 --server-port 0", "--physics"},
      {"swap_address", "-", "swap --master nowhere --group 0 --token-file " + (dir_ / "token").string(), "--master"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path file = dir_ / c.name;
    if (!c.text.empty() && c.text != "-") write(c.name, c.text);
    const fs::path out = dir_ / ("out_" + c.name);
    const std::vector<std::pair<std::string, std::string>> subs = {{"FILE", file.string()}, {"OUT", out.string()}};
    auto subst = [&](std::string s) {
      for (const auto& [from, to] : subs)
        for (auto pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size())) s.replace(pos, from.size(), to);
      return s;
    };
    const fs::path log = dir_ / (c.name + ".log");
    EXPECT_EQ(run_cli(subst(c.command), log), 2) << slurp(log);
    const std::string text = slurp(log);
    EXPECT_NE(text.find(subst(c.phrase)), std::string::npos) << text;
    if (c.text != "-") {
      EXPECT_NE(text.find(c.named.empty() ? c.name : c.named), std::string::npos) << "the message must name the file\n"
                                                                                 << text;
    }
    EXPECT_FALSE(fs::exists(out)) << "a config error must write nothing";
    EXPECT_EQ(text.find("Segmentation"), std::string::npos);
  }
}

}  // namespace
