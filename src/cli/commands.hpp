#pragma once
/// Subcommands of the `gaitswarm` executable. Each lives in its own <name>_cmd.cpp and adds
/// itself to the application; its callback stores the process exit code in `exit_code`.
/// Commands throw for configuration errors; main() prints them and exits with status 2.

#include <CLI/CLI.hpp>
#include <string>

namespace gaitswarm::cli {

void add_probe(CLI::App& app, int& exit_code);    ///< connect as one NAO, print what it senses
void add_sim(CLI::App& app, int& exit_code);      ///< embedded rcssserver3d-compatible simulator
void add_walk(CLI::App& app, int& exit_code);     ///< walk one NAO with a parameter file
void add_eval(CLI::App& app, int& exit_code);     ///< test protocols (straight, turn)
void add_train(CLI::App& app, int& exit_code);    ///< whole training topology on this host
void add_master(CLI::App& app, int& exit_code);   ///< PCLPSO master daemon (Algorithm 2)
void add_swap(CLI::App& app, int& exit_code);     ///< swap daemon of one group (Algorithm 3)
void add_agent(CLI::App& app, int& exit_code);    ///< particle agent (Algorithm 4)
void add_compare(CLI::App& app, int& exit_code);  ///< algorithm comparison experiment
void add_report(CLI::App& app, int& exit_code);   ///< HTML report of a run directory
void add_history(CLI::App& app, int& exit_code);  ///< history.csv from the groups' journals

/// --params of the commands that walk a gait (walk, eval): read by fitness::load_gait_file.
inline CLI::Option* add_params_option(CLI::App* sub, std::string& file) {
  return sub->add_option("--params", file,
                         "walk config ({optimised, fixed}), training result best.json ({parameters: {..}}) or "
                         "{name: value}; a result overlays its describe.base, else configs/walk/default.json");
}

}  // namespace gaitswarm::cli
