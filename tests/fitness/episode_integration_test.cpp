// Integration: the episode runner against a real `gaitswarm sim` process (label integration).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "gaitswarm/fitness/backend.hpp"
#include "gaitswarm/fitness/episode.hpp"

extern char** environ;

namespace gaitswarm::fitness {
namespace {

class SimServer {
 public:
  explicit SimServer(const std::string& physics = "exact") {
    dir_ = std::filesystem::temp_directory_path() /
           ("gaitswarm-fitness-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++));
    std::filesystem::create_directories(dir_);
    const std::string port_file = (dir_ / "ports.json").string();
    std::vector<std::string> args{GAITSWARM_BINARY, "sim",        "--agent-port", "0", "--server-port",
                                  "0",              "--port-file", port_file,     "--training",
                                  "--physics",      physics};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string log = (dir_ / "sim.log").string();
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawn(&pid_, GAITSWARM_BINARY, &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (pid_ > 0 && std::chrono::steady_clock::now() < deadline) {
      std::ifstream in(port_file);
      if (in) {
        try {
          const auto j = nlohmann::json::parse(in);
          agent_port_ = j.at("agent_port").get<int>();
          monitor_port_ = j.at("monitor_port").get<int>();
          return;
        } catch (const std::exception&) {
        }
      }
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling the child's port file
    }
  }
  ~SimServer() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  bool ok() const { return agent_port_ > 0; }
  RunnerOptions options() const {
    RunnerOptions o;
    o.agent.port = static_cast<std::uint16_t>(agent_port_);
    o.trainer.port = static_cast<std::uint16_t>(monitor_port_);
    o.agent.sync_mode = true;
    o.fitness.episode.settle_time = 0.5;
    return o;
  }

 private:
  static inline int counter_ = 0;
  pid_t pid_ = -1;
  int agent_port_ = 0, monitor_port_ = 0;
  std::filesystem::path dir_;
};

TEST(EpisodeIntegration, ShortF1EpisodeAgainstTheSimulator) {
  SimServer sim;
  ASSERT_TRUE(sim.ok()) << "gaitswarm sim did not start";
  RunnerOptions o = sim.options();
  EpisodeRunner runner(o);
  ASSERT_FALSE(runner.connect().has_value());
  EpisodeGoal goal;
  goal.kind = EpisodeGoal::Kind::Duration;
  goal.time_limit = 2.0;
  const Eigen::Vector3d start(-5.0, 1.0, 0.3);
  const EpisodeOutcome first = runner.run(walk_engine::WalkParameters{}, goal, start, 7);
  ASSERT_TRUE(first.ok()) << first.error->message;
  const EpisodeResult& r = *first.result;
  EXPECT_GE(r.reset_attempts, 1);
  EXPECT_NEAR(r.start.x, -5.0, 0.1);
  EXPECT_NEAR(r.start.y, 1.0, 0.1);
  EXPECT_NEAR(r.start.yaw, 0.3, 0.1);
  EXPECT_TRUE(r.fell || r.cycles == 100);
  EXPECT_FALSE(r.x_f.empty() && !r.fell);  // walking 2 s makes several double supports
  EXPECT_DOUBLE_EQ(r.fitness, f1(r.terms));
  // a second episode on the same connection resets the robot again
  const EpisodeOutcome second = runner.run(walk_engine::WalkParameters{}, goal, start, 8);
  ASSERT_TRUE(second.ok()) << second.error->message;
  EXPECT_NEAR(second.result->start.x, -5.0, 0.1);
}

// Layered learning's two sets in one walk: the straight set while heading for the target, the
// turning set while turning toward it (a target 90 degrees to the left); the episode counts the
// switches, and without a switch configured there are none.
TEST(EpisodeIntegration, GaitSwitchUsesTheTurningSetWhileTurning) {
  SimServer sim;
  ASSERT_TRUE(sim.ok()) << "gaitswarm sim did not start";
  RunnerOptions o = sim.options();
  // The committed layered sets: the straight set, and a turning set that turns more per step.
  const std::filesystem::path walk_dir = std::filesystem::path(GAITSWARM_SOURCE_DIR) / "configs/walk";
  const auto table = walk_engine::load_parameter_table(walk_dir / "parameters.json");
  const auto defaults = walk_engine::load_walk_parameters(walk_dir / "default.json", table);
  const walk_engine::WalkParameters straight =
      walk_engine::load_walk_parameter_file(walk_dir / "layered_straight.json", defaults, table);
  walk_engine::WalkParameters turn = straight;
  turn.turn_per_step = 0.35;
  o.gait_switch = GaitSwitch{straight, 0.15, 0.4};
  EpisodeGoal goal;
  goal.kind = EpisodeGoal::Kind::Targets;
  goal.targets = {Eigen::Vector2d(0.0, 3.0)};
  goal.time_limit = 20.0;
  {
    EpisodeRunner runner(o);
    ASSERT_FALSE(runner.connect().has_value());
    const EpisodeOutcome out = runner.run(turn, goal, Eigen::Vector3d(-5.0, 0.0, 0.0), 3);
    ASSERT_TRUE(out.ok()) << out.error->message;
    EXPECT_FALSE(out.result->fell);
    EXPECT_GE(out.result->gait_switches, 2) << "turning set in, straight set back";
    EXPECT_EQ(out.result->arrival_times.size(), 1u);
  }  // disconnects: the simulator serves the next runner

  RunnerOptions plain = sim.options();
  EpisodeRunner runner2(plain);
  ASSERT_FALSE(runner2.connect().has_value());
  const EpisodeOutcome out2 = runner2.run(turn, goal, Eigen::Vector3d(-5.0, 0.0, 0.0), 3);
  ASSERT_TRUE(out2.ok()) << out2.error->message;
  EXPECT_EQ(out2.result->gait_switches, 0);
}

TEST(EpisodeIntegration, ResetThatCannotSucceedIsAnErrorNotAFitness) {
  SimServer sim;
  ASSERT_TRUE(sim.ok()) << "gaitswarm sim did not start";
  RunnerOptions o = sim.options();
  // mypos has 2 decimals: a start 3 mm off the grid can never be within 1 mm
  o.fitness.episode.jitter_xy = 0;
  o.fitness.episode.reset_tolerance_xy = 0.001;
  o.fitness.episode.start = {-5.003, 0.0, 0.0};
  NaoFitnessBackend off_grid(o, walk_engine::WalkParameters{}, {});
  try {
    off_grid.evaluate(walk_engine::WalkParameters{}, 1);
    FAIL() << "no EvaluationError";
  } catch (const EvaluationError& e) {
    EXPECT_EQ(e.kind(), EpisodeErrorKind::ResetFailed);
    EXPECT_NE(std::string(e.what()).find("2 times"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitswarm::fitness
