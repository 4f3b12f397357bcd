// `gaitswarm sim`: the embedded rcssserver3d-compatible simulator (agent port + monitor port).
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "gaitswarm/sim/server.hpp"
#include "gaitswarm/sim/simulation.hpp"

namespace gaitswarm::cli {
namespace {

struct SimOptions {
  sim::ServerParams server;
  sim::SimulationParams sim;
  std::string physics = "exact";
  bool shared_field = false;
};

}  // namespace

void add_sim(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<SimOptions>();
  auto* sub = app.add_subcommand(
      "sim", "embedded rcssserver3d 0.7.x-compatible simulator (sync mode, far faster)");
  sub->add_option("--agent-port", opts->server.agent_port, "agent port (0 = any free port)")
      ->capture_default_str();
  sub->add_option("--server-port", opts->server.monitor_port,
                  "monitor/trainer port (0 = any free port)")
      ->capture_default_str();
  sub->add_option("--host", opts->server.host,
                  "bind address; 0.0.0.0 serves agents on other hosts of a cluster")
      ->capture_default_str();
  sub->add_option("--port-file", opts->server.port_file,
                  "write {\"agent_port\":..,\"monitor_port\":..} to this file once bound");
  sub->add_option("--physics", opts->physics,
                  "exact = dWorldStep as rcssserver3d (bit-for-bit traces; walks as on the real server); fast = "
                  "joint-space stepper, ~5x cheaper, within tolerance on the recorded traces but flatters walks "
                  "(trained gaits +15-21 % faster, falls hidden): screening only (docs/simulator.md)")
      ->check(CLI::IsMember({"exact", "fast"}))
      ->capture_default_str();
  sub->add_flag("--no-exact-falls{false}", opts->sim.fast_exact_falls,
                "fast mode: step falls with the joint-space stepper too (by default a robot tilted "
                "beyond 30 deg is stepped by dWorldStep until it stands or is moved: the impact as exact)");
  sub->add_flag("--real-time", opts->server.real_time,
                "pace cycles to 50 Hz wall clock (still waits for (syn))")
      ->capture_default_str();
  sub->add_flag("--training", opts->sim.training,
                "training config of the fixtures: no beam noise, mypos/myorien/ballpos in See")
      ->capture_default_str();
  auto* isolated = sub->add_flag("--isolated", opts->sim.isolated,
                                 "one field per agent: robots never meet, each sees only itself "
                                 "(default)");
  sub->add_flag("--shared-field", opts->shared_field, "all agents on one field")
      ->excludes(isolated);
  sub->add_option("--seed", opts->sim.seed, "seed of the vision and beam noise")
      ->capture_default_str();
  sub->add_flag("--no-vision-noise{false}", opts->sim.vision_noise,
                "switch off the vision noise (calibration, distance, angles)");
  sub->add_flag("--full-view", opts->sim.full_view, "360 x 360 degree view cone")
      ->capture_default_str();
  sub->add_option("--max-agents", opts->sim.max_agents, "connections accepted at most")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option("--max-frame", opts->server.max_frame, "largest accepted frame, bytes")
      ->check(CLI::Range(std::size_t{64}, std::size_t{1} << 26))
      ->capture_default_str();
  sub->callback([opts, &exit_code] {
    opts->sim.physics = opts->physics == "exact" ? sim::PhysicsMode::Exact : sim::PhysicsMode::Fast;
    if (opts->shared_field) opts->sim.isolated = false;
    sim::Simulation simulation(opts->sim);
    sim::Server server(simulation, opts->server);
    std::cout << "gaitswarm sim: agent port " << server.agent_port() << ", monitor port "
              << server.monitor_port() << std::endl;
    server.run();
    exit_code = 0;
  });
}

}  // namespace gaitswarm::cli
