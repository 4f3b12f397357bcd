// `gaitswarm agent`: one particle (Algorithm 4). main() only parses arguments.
#include <memory>

#include "cli/commands.hpp"
#include "cli/daemon_common.hpp"
#include "gaitswarm/agent_client/agent.hpp"

namespace gaitswarm::cli {

namespace {
struct AgentArgs {
  std::string swap, token_file;
  agent_client::SimulatorEndpoint sim;
  double retry_s = 30.0;
  double slowdown = 1.0;
};
}  // namespace

void add_agent(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<AgentArgs>();
  auto* sub = app.add_subcommand("agent", "particle agent (Algorithm 4): evaluates its particle, learns from the pool");
  sub->add_option("--swap", a->swap, "swap daemon HOST:PORT")->required();
  sub->add_option("--host", a->sim.host, "simulator host (gait backend)")->capture_default_str();
  sub->add_option("--port", a->sim.port, "simulator agent port")->capture_default_str();
  sub->add_option("--monitor-port", a->sim.monitor_port, "simulator monitor/trainer port")->capture_default_str();
  sub->add_option("--retry", a->retry_s, "seconds to keep reconnecting to the swap")->capture_default_str();
  sub->add_option("--token-file", a->token_file, "shared secret file (else $GAITSWARM_TOKEN)");
  sub->add_option("--slowdown", a->slowdown,
                  "fault injection: make every evaluation take F times its real duration (1 = off)")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  sub->callback([a, &exit_code] {
    agent_client::AgentOptions o;
    std::tie(o.swap_host, o.swap_port) = net::parse_host_port(a->swap, "--swap");
    o.sim = a->sim;
    o.retry_s = a->retry_s;
    o.slowdown = a->slowdown;
    net::asio::io_context io;
    net::asio::signal_set signals(io, SIGINT, SIGTERM);
    bool finished = false;
    agent_client::Agent agent(io, o, load_token(a->token_file));
    agent.start([&](int code) {
      exit_code = code;
      finished = true;
      signals.cancel();
    });
    run_until_finished(io, signals, [&] { agent.stop(); }, finished);
  });
}

}  // namespace gaitswarm::cli
