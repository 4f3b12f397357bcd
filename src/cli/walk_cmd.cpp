// `gaitswarm walk`: options -> experiment::run_walk (src/experiment/walk.cpp), one NAO walking a
// parameter file against a simulator over TCP.
#include <memory>

#include "cli/commands.hpp"
#include "gaitswarm/experiment/walk.hpp"

namespace gaitswarm::cli {

void add_walk(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<experiment::WalkOptions>();
  auto* sub = app.add_subcommand("walk", "walk one NAO with a parameter file against a simulator over TCP");
  add_params_option(sub, o->params);
  sub->add_option("--table", o->table, "parameter table (default configs/walk/parameters.json)");
  sub->add_option("--forward", o->forward, "forward speed request, m/s (clamped to step_length per step)")->capture_default_str();
  sub->add_option("--side", o->side, "sideways speed request, m/s, + = left")->capture_default_str();
  sub->add_option("--turn", o->turn, "turn rate request, rad/s, + = left")->capture_default_str();
  sub->add_option("--distance", o->distance, "stop after this distance, m (then the robot must come to a stand and hold it 1 s)")->capture_default_str();
  sub->add_option("--time", o->time, "stop after this walking time, s")->capture_default_str();
  sub->add_option("--host", o->host, "simulator host (default: start an own `gaitswarm sim --training`)");
  sub->add_option("--port", o->port, "agent port")->capture_default_str();
  sub->add_option("--monitor-port", o->monitor_port, "monitor/trainer port")->capture_default_str();
  sub->add_option("--type", o->type, "robot type 0..4 (default: the parameter file's)")->check(CLI::Range(-1, 4));
  sub->add_option("--start-x", o->start_x, "beam x, m (team frame)")->capture_default_str();
  sub->add_option("--start-y", o->start_y, "beam y, m")->capture_default_str();
  sub->add_option("--start-yaw", o->start_yaw_deg, "beam heading, deg (0 = toward the opponent goal)")->capture_default_str();
  sub->add_option("--json", o->json, "write {distance_m, time_s, speed_mps (to the stop request), fell, stopped_standing, final_distance_m (after the stop), settle_s (standing before the walk)} here");
  sub->add_option("--physics", o->physics, "physics of the own simulator (without --host): exact (as rcssserver3d) or fast (screening only, "
                  "flatters gaits: docs/simulator.md)")
      ->check(CLI::IsMember({"exact", "fast"}))
      ->capture_default_str();
  sub->add_option("--telemetry", o->telemetry,
                  "write planned/measured COM, ZMP, swing foot and torso path per cycle (walk_telemetry.csv "
                  "of gaitswarm report, docs/report.md)");
  sub->callback([o, &exit_code] { exit_code = experiment::run_walk(*o); });
}

}  // namespace gaitswarm::cli
