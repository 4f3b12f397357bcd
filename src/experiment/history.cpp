// `gaitswarm history` (history.hpp): the run's config, every group's journal, one CSV.
#include "gaitswarm/experiment/history.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaitswarm/agent_client/fitness_backend.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/master/history.hpp"
#include "gaitswarm/problem/train_config.hpp"

namespace gaitswarm::experiment {

namespace {

namespace fs = std::filesystem;

/// The run's config: --config, else the copy the master wrote into best.json, else
/// RUN_DIR/config.json (a `gaitswarm train` run directory). Throws ConfigError.
problem::TrainConfig run_config(const HistoryOptions& a) {
  if (!a.config.empty()) return problem::load_train_config(a.config);
  const fs::path dir(a.run_dir);
  if (fs::exists(dir / "best.json")) {
    const auto best = nlohmann::json::parse(gaitswarm::read_file(dir / "best.json"), nullptr, false);
    if (best.is_object() && best.contains("config"))
      return problem::parse_train_config(best.at("config"), (dir / "best.json").string() + ": config");
  }
  if (fs::exists(dir / "config.json")) return problem::load_train_config(dir / "config.json");
  throw ConfigError(a.run_dir + ": no best.json with a config and no config.json; give --config");
}

}  // namespace

int run_history(const HistoryOptions& a) {
  const fs::path dir(a.run_dir);
  if (!fs::is_directory(dir)) throw ConfigError(a.run_dir + ": not a directory");
  const auto config = run_config(a);
  // A group without its journal would silently lose its evaluations: refuse.
  for (int g = 0; g < config.groups(); ++g) {
    const fs::path journal = dir / ("evaluations_g" + std::to_string(g) + ".jsonl");
    if (!fs::exists(journal))
      throw ConfigError(journal.string() + ": missing (the run has " + std::to_string(config.groups()) +
                        " groups; copy each group's journal from its swap's --state-dir)");
  }
  // Not readable on this host (the gait's parameter table): columns x0..x(D-1).
  const auto d = agent_client::describe_problem(config);
  const std::vector<std::string> names = d ? d->names : std::vector<std::string>{};
  const auto rows = master::write_history_csv(dir, names, config.run.objective.sense());
  logger("history")->info("{}: {} evaluations from {} group journals", (dir / "history.csv").string(), rows,
                          config.groups());
  return 0;
}

}  // namespace gaitswarm::experiment
