// The process supervisor of `gaitswarm train`: start, logs, ports, pids, start-up failures.
#include "gaitswarm/experiment/supervisor.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "gaitswarm/common/run_files.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::experiment {
namespace {

Proc shell(const std::string& name, const std::string& script) {
  Proc p;
  p.name = name;
  p.exe = "/bin/sh";
  p.args = {"-c", script};
  p.daemon = false;  // no --listen / --resume / token arguments
  return p;
}

int reap(const Proc& p) {
  int status = 0;
  ::waitpid(p.pid, &status, 0);
  return status;
}

TEST(Supervisor, StartsAChildWithItsLogAndReadsItsPort) {
  test::TempDir dir("supervisor");
  std::atomic<int> interrupted{0};
  Supervisor sup(dir.path(), {}, interrupted);
  Proc p = shell("worker", "echo started; echo 4321 > " + (dir / "worker.port").string() + "; sleep 30");
  sup.all_.push_back(&p);
  sup.spawn(p, false);
  ASSERT_GT(p.pid, 0);
  EXPECT_EQ(sup.wait_port(dir / "worker.port", p, 10), "127.0.0.1:4321");
  const auto pids = nlohmann::json::parse(read_file(dir / "processes.json"));
  EXPECT_EQ(pids.at("worker").at("pid").get<int>(), p.pid);
  EXPECT_EQ(pids.at("worker").at("restarts").get<int>(), 0);
  ::kill(p.pid, SIGKILL);
  reap(p);
  EXPECT_EQ(read_file(sup.log_of(p)), "started\n");
}

TEST(Supervisor, AChildThatExitsDuringStartUpIsAnError) {
  test::TempDir dir("supervisor");
  std::atomic<int> interrupted{0};
  Supervisor sup(dir.path(), {}, interrupted);
  Proc p = shell("quitter", "exit 3");
  sup.all_.push_back(&p);
  sup.spawn(p, false);
  try {
    sup.wait_port(dir / "never.port", p, 10);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("quitter exited during start-up"), std::string::npos) << e.what();
  }
}

TEST(Supervisor, AnInterruptionEndsTheWaitAndSimPortsAreRead) {
  test::TempDir dir("supervisor");
  std::atomic<int> interrupted{0};
  Supervisor sup(dir.path(), {}, interrupted);
  Proc p = shell("sim", "printf '{\"agent_port\": 5, \"monitor_port\": 6}' > " + (dir / "p.json").string() + "; sleep 30");
  sup.all_.push_back(&p);
  sup.spawn(p, false);
  EXPECT_EQ(sup.wait_sim_ports(dir / "p.json", p, 10), (std::pair<int, int>{5, 6}));
  interrupted = 2;
  EXPECT_THROW(sup.wait_port(dir / "never.port", p, 10), std::runtime_error);
  ::kill(p.pid, SIGKILL);
  reap(p);
}

TEST(Supervisor, DaemonsGetListenResumeAndTokenArguments) {
  test::TempDir dir("supervisor");
  std::atomic<int> interrupted{0};
  Supervisor sup(dir.path(), {"--token-file", "T"}, interrupted);
  Proc p = shell("daemon", "echo \"$@\"");
  p.args.push_back("sh");  // $0 of the script; the supervisor's arguments follow
  p.daemon = true;
  p.listen = "127.0.0.1:7";
  sup.all_.push_back(&p);
  sup.spawn(p, /*resume=*/true);
  EXPECT_EQ(reap(p), 0);
  EXPECT_EQ(read_file(sup.log_of(p)), "--listen 127.0.0.1:7 --resume --token-file T\n");
}

TEST(Supervisor, FreePortIsAUserPort) {
  const int port = free_tcp_port();
  EXPECT_GT(port, 1023);
  EXPECT_LT(port, 65536);
}

}  // namespace
}  // namespace gaitswarm::experiment
