// `gaitswarm master`: the PCLPSO master daemon (Algorithm 2). main() only parses arguments.
#include <memory>

#include "cli/commands.hpp"
#include "cli/daemon_common.hpp"
#include "gaitswarm/agent_client/fitness_backend.hpp"
#include "gaitswarm/master/master.hpp"

namespace gaitswarm::cli {

namespace {
struct MasterArgs {
  std::string config, listen = "127.0.0.1:7700", out = ".", port_file, token_file, status;
  bool resume = false;
};
}  // namespace

void add_master(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<MasterArgs>();
  auto* sub = app.add_subcommand("master", "PCLPSO master daemon (Algorithm 2): elite pool, gbest, results");
  sub->add_option("--config", a->config, "run config (configs/bench/*.json schema)")->required();
  sub->add_option("--listen", a->listen, "IP:PORT for the swap daemons (port 0 = any)")->capture_default_str();
  sub->add_option("--out", a->out, "run directory: checkpoint, exchange log, best.json")->capture_default_str();
  sub->add_flag("--resume", a->resume, "continue from OUT/master.json if it exists");
  sub->add_option("--port-file", a->port_file, "write the bound port to this file");
  sub->add_option("--token-file", a->token_file, "shared secret file (else $GAITSWARM_TOKEN)");
  sub->add_option("--status", a->status,
                  "serve the status page (HTML at /, JSON at /status.json) on IP:PORT, e.g. 127.0.0.1:8080 "
                  "(port 0 = any, written to OUT/status.port)");
  sub->callback([a, &exit_code] {
    master::MasterOptions o;
    o.config = problem::load_train_config(a->config);
    o.listen = listen_endpoint(a->listen, "--listen");
    o.out_dir = a->out;
    o.resume = a->resume;
    o.port_file = a->port_file;
    o.problem = agent_client::describe_problem;
    if (!a->status.empty()) o.status_listen = listen_endpoint(a->status, "--status");
    // Names and describe from the objective's description (its parameter table), no backend;
    // not readable on this host: best.json falls back to x0..x(D-1).
    if (const auto d = agent_client::describe_problem(o.config)) {
      o.parameter_names = d->names;
      o.describe = [d](const std::vector<double>& x) { return d->describe(x); };
    }
    net::asio::io_context io;
    net::asio::signal_set signals(io, SIGINT, SIGTERM);
    bool finished = false;
    master::Master m(io, o, load_token(a->token_file));
    m.start([&](int code) {
      exit_code = code;
      finished = true;
      signals.cancel();
    });
    run_until_finished(io, signals, [&] { m.request_stop("interrupted"); }, finished);
  });
}

}  // namespace gaitswarm::cli
