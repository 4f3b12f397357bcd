// `gaitswarm probe`: options -> experiment::run_probe (src/experiment/probe.cpp): connect as one
// NAO, print what it senses, disconnect.
#include <memory>

#include "cli/commands.hpp"
#include "gaitswarm/experiment/probe.hpp"

namespace gaitswarm::cli {

void add_probe(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<experiment::ProbeOptions>();
  auto* sub = app.add_subcommand("probe", "connect as one NAO, print what it senses, disconnect");
  sub->add_option("--host", o->host, "server host")->capture_default_str();
  sub->add_option("--port", o->port, "agent port")->check(CLI::Range(1, 65535))->capture_default_str();
  sub->add_option("--monitor-port", o->monitor_port,
                  "monitor/trainer port to connect as well (0 = do not connect)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  sub->add_option("--type", o->type, "robot type 0..4")->check(CLI::Range(0, 4))->capture_default_str();
  sub->add_option("--cycles", o->cycles, "sense frames to receive after connecting")
      ->check(CLI::Range(1, 10'000'000))
      ->capture_default_str();
  sub->add_flag("--sync,!--no-sync", o->sync,
                "--sync (default): the server runs in agent sync mode, answer every frame with "
                "(syn); --no-sync: real-time server");
  sub->add_option("--unum", o->unum, "uniform number to ask for (0 = lowest free)")
      ->check(CLI::Range(0, 11))
      ->capture_default_str();
  sub->add_option("--team", o->team, "team name")->capture_default_str();
  sub->add_option("--beam", o->beam, "beam after init: X Y DEG (team frame, m, degrees)")
      ->expected(3);
  sub->add_option("--timeout-ms", o->timeout_ms, "connect and read deadline, ms")
      ->check(CLI::Range(10, 600'000))
      ->capture_default_str();
  sub->callback([o, &exit_code] { exit_code = experiment::run_probe(*o); });
}

}  // namespace gaitswarm::cli
