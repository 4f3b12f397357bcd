#pragma once
// The test protocols of `gaitswarm compare` and of a layered stage's validation, in parallel:
// jobs (a walk through one protocol) spread over workers that each own a simulator.
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gaitswarm/fitness/episode.hpp"
#include "gaitswarm/fitness/protocol.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::experiment {

/// One test job: a walk run through one protocol (straight, or turn at the given angles).
struct ProtocolJob {
  std::string label;                  ///< algorithm name or "default"
  walk_engine::WalkParameters walk;
  fitness::ProtocolParams params;
  std::vector<fitness::TrialRecord> records;  ///< filled by run_protocol_jobs
  bool complete = false;
};

/// Runs the jobs on `workers` own simulators (one EpisodeRunner each), `fitness_file` the episode
/// config, every job's trials seeded from its params.seed. `progress(done, total)` is called on the
/// calling thread. A worker whose simulator is lost restarts it; one that cannot start one stops.
/// Stops early when `stop` is set (jobs left incomplete). With `gait_switch`, every episode blends
/// to its straight set on straight stretches (`gaitswarm eval --straight-params`). The simulators
/// are `executable sim` (OwnSimulator; empty: this executable).
void run_protocol_jobs(std::vector<ProtocolJob>& jobs, const std::string& fitness_file, const std::string& physics,
                       int workers, const std::atomic<bool>& stop, const std::function<void(int, int)>& progress,
                       const std::optional<fitness::GaitSwitch>& gait_switch = std::nullopt,
                       const std::filesystem::path& executable = {});

}  // namespace gaitswarm::experiment
