#pragma once
/// Layered learning (Tao et al. 2021): a config {"layered": [{"name": N, "config": FILE,
/// "base": "previous", "validate": {...}}, ...]} trains its stages in order into DIR/<name>/;
/// a stage with "base": "previous" starts from the previous stage's result (objective.base);
/// "validate" re-walks the stage's best candidates (validate.hpp) and hands on the chosen one.
/// A stage that already finished (best.json with a stop reason) is kept, so --resume DIR
/// continues where a crash left off. Writes DIR/layered.json with every stage's result.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gaitswarm/experiment/train.hpp"
#include "gaitswarm/experiment/validate.hpp"

namespace gaitswarm::experiment {

struct LayeredStage {
  std::string name;                         ///< directory name below the run directory
  nlohmann::json config;                    ///< the stage's run config (objective.base set for "previous")
  std::optional<ValidateOptions> validate;  ///< re-walk the best candidates after training
};

/// The stages of layered config `j` (read from `source`) for run directory `dir`. Every stage's
/// config is loaded and checked before any is trained. Throws ConfigError naming the stage and
/// key: unknown keys (ConfigReader::finish), a bad name, "base" other than "previous" or in the
/// first stage, "base"/"validate" without a gait objective, validate.include_base without
/// switch_from_base and a base.
std::vector<LayeredStage> parse_layered_plan(const nlohmann::json& j, const std::string& source,
                                             const std::filesystem::path& dir);

/// The result a stage hands on: its validated.json when it is validated, else best.json.
std::filesystem::path stage_result(const std::filesystem::path& dir, const LayeredStage& stage);

/// Whether `config` is a layered config (a JSON object with "layered"); false if unreadable.
bool is_layered(const std::filesystem::path& config);

/// Trains (or resumes, options.resume) a layered run. Returns 0 when every stage finished,
/// 130 after Ctrl-C, else the failing stage's exit code. Throws ConfigError for a bad plan.
int run_layered(const TrainOptions& options);

}  // namespace gaitswarm::experiment
