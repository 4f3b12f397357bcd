#include "gaitswarm/experiment/protocol_jobs.hpp"

#include <chrono>
#include <memory>
#include <thread>

#include "gaitswarm/common/log.hpp"
#include "gaitswarm/experiment/own_simulator.hpp"
#include "gaitswarm/fitness/config.hpp"

namespace gaitswarm::experiment {

namespace {

fitness::RunnerOptions runner_options(const fitness::FitnessConfig& fc, int robot_type, const OwnSimulator& sim,
                                      const std::optional<fitness::GaitSwitch>& gait_switch) {
  fitness::RunnerOptions ro =
      fitness::make_runner_options(fc, robot_type, "127.0.0.1", sim.agent_port(), sim.monitor_port());
  if (gait_switch) ro.gait_switch = gait_switch;
  return ro;
}

}  // namespace

void run_protocol_jobs(std::vector<ProtocolJob>& jobs, const std::string& fitness_file, const std::string& physics,
                       int workers, const std::atomic<bool>& stop, const std::function<void(int, int)>& progress,
                       const std::optional<fitness::GaitSwitch>& gait_switch, const std::filesystem::path& executable) {
  if (jobs.empty()) return;
  auto log = logger("compare");
  const fitness::FitnessConfig fc = fitness::load_fitness_config(fitness_file);
  int total = 0;
  for (const auto& j : jobs)
    total += j.params.trials * static_cast<int>(fitness::protocol_angles(j.params).size());
  std::atomic<int> done{0};
  std::atomic<std::size_t> next{0};
  std::atomic<int> running{0};

  auto work = [&](int index) {
    std::unique_ptr<OwnSimulator> sim;
    std::unique_ptr<fitness::EpisodeRunner> runner;
    auto restart = [&]() -> bool {
      runner.reset();
      sim.reset();
      try {
        sim = std::make_unique<OwnSimulator>(physics, executable);
        runner = std::make_unique<fitness::EpisodeRunner>(runner_options(fc, jobs.front().walk.robot_type, *sim, gait_switch));
        if (auto err = runner->connect()) {
          log->error("test worker {}: cannot connect: {}", index, err->message);
          return false;
        }
        return true;
      } catch (const std::exception& e) {
        log->error("test worker {}: cannot start a simulator: {}", index, e.what());
        return false;
      }
    };
    if (!restart()) return;
    while (!stop) {
      const std::size_t ji = next++;
      if (ji >= jobs.size()) return;
      ProtocolJob& job = jobs[ji];
      const auto& pp = job.params;
      for (fitness::TrialRecord& rec : fitness::protocol_trials(pp)) {  // the same trial seeds as `gaitswarm eval --seed`
        if (stop) break;
        fitness::run_trial(*runner, job.walk, pp, rec);
        const bool lost = fitness::simulator_lost(rec.outcome);
        if (!rec.outcome.ok()) log->warn("test {} trial {}: {}", job.label, rec.index, rec.outcome.error->message);
        job.records.push_back(std::move(rec));
        ++done;
        if (lost && !stop && !restart()) return;
      }
      job.complete = !stop;
    }
  };
  const int n = std::max(1, std::min<int>(workers, static_cast<int>(jobs.size())));
  {
    std::vector<std::jthread> threads;
    running = n;
    for (int i = 0; i < n; ++i)
      threads.emplace_back([&work, &running, i] {
        work(i);
        --running;
      });
    int last = -1;
    while (running > 0) {
      if (const int d = done.load(); d != last) {
        last = d;
        progress(d, total);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));  // progress display period
    }
  }
  progress(done.load(), total);
}

}  // namespace gaitswarm::experiment
