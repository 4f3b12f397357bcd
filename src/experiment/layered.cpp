#include "gaitswarm/experiment/layered.hpp"

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/fitness/gait_files.hpp"
#include "gaitswarm/problem/train_config.hpp"

namespace gaitswarm::experiment {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

bool is_gait(const json& cfg) { return cfg.contains("objective") && cfg.at("objective").value("function", "") == "gait"; }

LayeredStage parse_stage(const json& st, const std::string& where, const fs::path& dir,
                         const std::vector<LayeredStage>& before) {
  if (!st.is_object()) throw ConfigError(where + " needs \"name\" and \"config\" (strings)");
  ConfigReader r(st, where);
  LayeredStage stage;
  std::string config, base;
  r.require("name", stage.name);
  r.require("config", config);
  r.read("base", base);
  const json validate = r.has("validate") ? r.raw("validate") : json();
  r.finish();
  if (stage.name.empty() || stage.name.find('/') != std::string::npos || stage.name.find("..") != std::string::npos)
    throw ConfigError(where + ": bad stage name \"" + stage.name + "\"");
  stage.config = ConfigReader::from_file(fitness::resolve_config_path(config)).json();
  if (st.contains("base")) {
    if (base != "previous" || before.empty()) throw ConfigError(where + ": \"base\" can only be \"previous\", from the second stage on");
    if (!is_gait(stage.config)) throw ConfigError(where + ": \"base\": \"previous\" needs a gait objective");
    stage.config["objective"]["base"] = fs::absolute(stage_result(dir, before.back())).string();
  }
  const auto parsed = problem::parse_train_config(stage.config, where);  // validate every stage before training any
  if (!validate.is_null()) {
    if (!is_gait(stage.config)) throw ConfigError(where + ": \"validate\" needs a gait objective");
    stage.validate = parse_validate_options(validate, where);
    const auto& obj = stage.config.at("objective");
    if (obj.value("switch_from_base", false) && obj.contains("base")) {
      stage.validate->straight_params = fs::path(obj.at("base").get<std::string>());
      stage.validate->switch_turn_rate = parsed.run.objective.switch_turn_rate;
      stage.validate->switch_blend_s = parsed.run.objective.switch_blend_s;
    } else if (stage.validate->include_base) {
      throw ConfigError(where + ": validate.include_base needs \"switch_from_base\" and a \"base\"");
    }
  }
  return stage;
}

json read_json_or_null(const fs::path& file) {
  try {
    return json::parse(read_file(file));
  } catch (const std::exception&) {
    return nullptr;
  }
}

/// Trains one stage unless it finished already; returns 0 or the exit code that ends the run.
int train_stage(const LayeredStage& stage, const TrainOptions& a, const fs::path& dir, json& best) {
  auto log = logger("train");
  const fs::path sdir = dir / stage.name;
  best = read_json_or_null(sdir / "best.json");
  const bool finished = best.is_object() && best.contains("stop_reason") && !best.at("stop_reason").is_null();
  if (finished) {
    log->info("layered learning: stage {} finished already (fitness {})", stage.name, best.at("fitness").dump());
    return 0;
  }
  log->info("layered learning: stage {} ({})", stage.name, sdir.string());
  TrainOptions sa = a;
  sa.resume.clear();
  if (fs::exists(sdir / "master.json")) {
    sa.resume = sdir.string();
  } else {
    fs::create_directories(dir);
    const fs::path cf = dir / (stage.name + ".json");
    atomic_write_file(cf, stage.config.dump(2) + "\n");
    sa.config = cf.string();
    sa.out = sdir.string();
  }
  const int rc = run_train(sa);
  if (train_interrupted()) {
    log->info("interrupted in stage {}; `gaitswarm train --resume {}` continues", stage.name, dir.string());
    return 130;
  }
  if (rc != 0) {
    log->error("stage {} did not finish (exit {}); `gaitswarm train --resume {}` continues", stage.name, rc, dir.string());
    return rc;
  }
  best = json::parse(read_file(sdir / "best.json"));
  return 0;
}

/// The validation of a trained stage (run unless done), summarised for layered.json.
json validation_entry(const LayeredStage& stage, const fs::path& sdir) {
  const fs::path vfile = sdir / "validated.json";
  if (!fs::exists(vfile)) {
    validate_stage(sdir, *stage.validate);
  } else {
    logger("train")->info("layered learning: stage {} validated already ({})", stage.name, vfile.string());
  }
  const auto v = json::parse(read_file(vfile));
  const auto& val = v.at("validation");
  const auto& row = val.at("candidates").at(val.value("chosen_index", val.at("chosen_rank").get<int>()));
  return {{"protocol", val.at("protocol")}, {"chosen_rank", val.at("chosen_rank")},
          {"chosen_base", val.value("chosen_base", false)}, {"trials", row.at("trials")},
          {"falls", row.at("falls")}, {"mean_speed_mps", row.at("mean_speed_mps")}};
}

}  // namespace

fs::path stage_result(const fs::path& dir, const LayeredStage& stage) {
  return dir / stage.name / (stage.validate ? "validated.json" : "best.json");
}

std::vector<LayeredStage> parse_layered_plan(const json& j, const std::string& source, const fs::path& dir) {
  if (!j.is_object()) throw ConfigError(source + ": not a JSON object");
  ConfigReader top(j, source);
  const json stages = top.has("layered") ? top.raw("layered") : json();
  top.finish();
  if (!stages.is_array() || stages.empty()) throw ConfigError(source + ": key \"layered\" must be a non-empty array of stages");
  std::vector<LayeredStage> plan;
  for (std::size_t i = 0; i < stages.size(); ++i)
    plan.push_back(parse_stage(stages[i], source + ": layered[" + std::to_string(i) + "]", dir, plan));
  return plan;
}

bool is_layered(const fs::path& config) {
  try {
    const auto j = json::parse(read_file(config));
    return j.is_object() && j.contains("layered");
  } catch (const std::exception&) {
    return false;  // the normal path reports the error
  }
}

int run_layered(const TrainOptions& a) {
  const bool resume = !a.resume.empty();
  const fs::path dir = resume ? fs::path(a.resume) : (a.out.empty() ? fs::path("runs") / fs::path(a.config).stem() : fs::path(a.out));
  const fs::path src = resume ? dir / "layered_config.json" : fs::path(a.config);
  const auto j = json::parse(read_file(src), nullptr, false);
  if (j.is_discarded()) throw ConfigError(src.string() + ": not a JSON object");
  const auto plan = parse_layered_plan(j, src.string(), dir);
  fs::create_directories(dir);
  if (!resume) atomic_write_file(dir / "layered_config.json", j.dump(2) + "\n");
  json summary = {{"stages", json::array()}};
  for (const auto& stage : plan) {
    json best;
    if (const int rc = train_stage(stage, a, dir, best); rc != 0) return rc;
    const fs::path sdir = dir / stage.name;
    json entry = {{"name", stage.name}, {"best", (sdir / "best.json").string()}, {"fitness", best.at("fitness")},
                  {"evaluations", best.at("evaluations")}};
    if (stage.validate) {
      entry["validated"] = (sdir / "validated.json").string();
      entry["validation"] = validation_entry(stage, sdir);
    }
    summary["stages"].push_back(entry);
  }
  atomic_write_file(dir / "layered.json", summary.dump(2) + "\n");
  logger("train")->info("layered learning finished: {}", (dir / "layered.json").string());
  return 0;
}

}  // namespace gaitswarm::experiment
