// `gaitswarm swap`: the swap daemon of one group (Algorithm 3). main() only parses arguments.
#include <memory>

#include "cli/commands.hpp"
#include "cli/daemon_common.hpp"
#include "gaitswarm/agent_client/fitness_backend.hpp"
#include "gaitswarm/slave_swap/swap.hpp"

namespace gaitswarm::cli {

namespace {
struct SwapArgs {
  std::string master, listen = "127.0.0.1:0", state_dir = ".", port_file, token_file;
  int group = 0;
  bool resume = false;
  double retry_s = 30.0;
};
}  // namespace

void add_swap(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<SwapArgs>();
  auto* sub = app.add_subcommand("swap", "swap daemon of one group (Algorithm 3): local pool, lbest/gbest exchange");
  sub->add_option("--master", a->master, "master HOST:PORT")->required();
  sub->add_option("--group", a->group, "group index G (0-based)")->required()->check(CLI::Range(0, 100000));
  sub->add_option("--listen", a->listen, "IP:PORT for the agents (port 0 = any)")->capture_default_str();
  sub->add_option("--state-dir", a->state_dir, "checkpoint and evaluation journal directory")->capture_default_str();
  sub->add_flag("--resume", a->resume, "continue from the checkpoint in --state-dir if it exists");
  sub->add_option("--port-file", a->port_file, "write the bound agent port to this file");
  sub->add_option("--retry", a->retry_s, "seconds to keep reconnecting to the master")->capture_default_str();
  sub->add_option("--token-file", a->token_file, "shared secret file (else $GAITSWARM_TOKEN)");
  sub->callback([a, &exit_code] {
    slave_swap::SwapOptions o;
    std::tie(o.master_host, o.master_port) = net::parse_host_port(a->master, "--master");
    o.group = a->group;
    o.listen = listen_endpoint(a->listen, "--listen");
    o.state_dir = a->state_dir;
    o.resume = a->resume;
    o.port_file = a->port_file;
    o.retry_s = a->retry_s;
    o.problem = agent_client::describe_problem;
    net::asio::io_context io;
    net::asio::signal_set signals(io, SIGINT, SIGTERM);
    bool finished = false;
    slave_swap::SwapDaemon d(io, o, load_token(a->token_file));
    d.start([&](int code) {
      exit_code = code;
      finished = true;
      signals.cancel();
    });
    run_until_finished(io, signals, [&] { d.stop(); }, finished);
  });
}

}  // namespace gaitswarm::cli
