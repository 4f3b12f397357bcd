#pragma once
/// The evaluation history of a run directory: the swap daemons' journals
/// (evaluations_g<G>.jsonl) merged into one CSV sorted by time.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "gaitswarm/pso/types.hpp"

namespace gaitswarm::master {

/// Writes `run_dir/history.csv` with columns
///   time,group,agent,particle,iteration,fitness,cost,<one column per parameter>
/// (time in Unix seconds; fitness in the user's sense, pso::from_cost). Only evaluated
/// reports are rows. Returns the number of rows. Throws std::runtime_error on I/O errors.
std::size_t write_history_csv(const std::filesystem::path& run_dir, const std::vector<std::string>& names,
                              pso::Sense sense);

}  // namespace gaitswarm::master
