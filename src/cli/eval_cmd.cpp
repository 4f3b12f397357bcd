// `gaitswarm eval`: options -> experiment::run_eval (src/experiment/eval.cpp), the paper's test
// protocols (Tao et al. 2021 Tables 2 and 3) for one gait.
#include <memory>

#include "cli/commands.hpp"
#include "gaitswarm/experiment/eval.hpp"

namespace gaitswarm::cli {

void add_eval(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<experiment::EvalOptions>();
  auto* sub = app.add_subcommand("eval", "test protocols of the paper: straight 15 m (Table 2), turns (Table 3)");
  add_params_option(sub, o->params_file);
  sub->add_option("--straight-params", o->straight_params_file,
                  "second parameter set, used while walking straight; --params is then used while turning, "
                  "switched while walking (layered learning: stage 1 here, stage 2 in --params)");
  auto* rate = sub->add_option("--switch-turn-rate", o->switch_turn_rate,
                  "turn request (rad/s) above which the --params set is used, below half of it the straight set "
                  "(default: the switch --params was trained with, else this)")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  auto* blend = sub->add_option("--switch-blend", o->switch_blend_s,
                                "seconds of blending at a parameter-set switch (default as --switch-turn-rate)")
      ->check(CLI::Range(0.0, 5.0))->capture_default_str();
  sub->add_option("--table", o->table_file, "optimised parameters' table (default configs/walk/parameters.json)");
  sub->add_option("--fitness-config", o->fitness_file, "episode/fitness config (default configs/fitness/f1.json)");
  sub->add_option("--physics", o->physics, "physics of the own simulator (without --host): exact (as rcssserver3d) or fast (screening only, "
                  "flatters gaits: docs/simulator.md)")
      ->check(CLI::IsMember({"exact", "fast"}))
      ->capture_default_str();
  sub->add_option("--protocol", o->protocol, "straight or turn")->check(CLI::IsMember({"straight", "turn"}))->capture_default_str();
  sub->add_option("--trials", o->trials, "trials (per angle)")->check(CLI::Range(1, 100000))->capture_default_str();
  sub->add_option("--angles", o->angles_deg, "turn angles, degrees")->delimiter(',')->check(CLI::Range(-180.0, 180.0));
  sub->add_option("--distance", o->distance, "straight distance / turn target distance, m")->check(CLI::Range(0.5, 25.0))->capture_default_str();
  sub->add_option("--time-limit", o->time_limit, "s per trial")->check(CLI::Range(1.0, 600.0))->capture_default_str();
  sub->add_option("--seed", o->seed, "seed of the trial seeds")->capture_default_str();
  sub->add_option("--host", o->host, "simulator host; without it a gaitswarm sim is started");
  sub->add_option("--port", o->port, "agent port")->check(CLI::Range(1, 65535))->capture_default_str();
  sub->add_option("--monitor-port", o->monitor_port, "monitor/trainer port")->check(CLI::Range(1, 65535))->capture_default_str();
  sub->add_option("--json", o->json_file, "write the summary as JSON");
  sub->add_option("--csv", o->csv_file, "write one line per trial");
  sub->callback([o, rate, blend, &exit_code] {
    o->rate_given = rate->count() > 0;
    o->blend_given = blend->count() > 0;
    exit_code = experiment::run_eval(*o);
  });
}

}  // namespace gaitswarm::cli
