// `gaitswarm train`: options -> experiment::run_train / run_layered (src/experiment/train.cpp,
// layered.cpp), which start the whole training topology on this host and supervise it.
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/daemon_common.hpp"
#include "gaitswarm/experiment/layered.hpp"
#include "gaitswarm/experiment/train.hpp"

namespace gaitswarm::cli {

void add_train(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<experiment::TrainOptions>();
  auto* sub = app.add_subcommand("train", "run the whole training topology on this host (master, swaps, agents)");
  sub->add_option("config", a->config, "run config (configs/bench/*.json schema), or a layered config (configs/layered.json)");
  sub->add_option("--out", a->out, "run directory (default runs/<date>-<config name>)");
  sub->add_option("--resume", a->resume, "continue the run in this directory after a crash or Ctrl-C");
  sub->add_option("--token-file", a->token_file, "shared secret (default: $GAITSWARM_TOKEN, else a new RUN/token)");
  sub->add_option("--max-restarts", a->max_restarts, "restarts allowed per process")->capture_default_str();
  sub->add_option("--status", a->status,
                  "master serves a status page on IP:PORT (HTML at /, JSON at /status.json); e.g. 127.0.0.1:8080, "
                  "0.0.0.0:8080 for other machines");
  sub->callback([a, &exit_code] {
    if (!a->status.empty()) listen_endpoint(a->status, "--status");  // a config error before anything starts
    const bool layered = a->resume.empty() ? experiment::is_layered(a->config)
                                           : std::filesystem::exists(std::filesystem::path(a->resume) / "layered_config.json");
    exit_code = layered ? experiment::run_layered(*a) : experiment::run_train(*a);
  });
}

}  // namespace gaitswarm::cli
