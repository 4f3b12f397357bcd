// gaitswarm: one executable, one subcommand per role. main() only parses arguments.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gaitswarm: distributed PCLPSO gait training for the RoboCup 3D (SimSpark) NAO"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gaitswarm 0.1.0");
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical or off")
      ->capture_default_str();
  app.parse_complete_callback([&] { gaitswarm::set_log_level(log_level); });

  int exit_code = 0;
  namespace c = gaitswarm::cli;
  c::add_probe(app, exit_code);
  c::add_sim(app, exit_code);
  c::add_walk(app, exit_code);
  c::add_eval(app, exit_code);
  c::add_train(app, exit_code);
  c::add_master(app, exit_code);
  c::add_swap(app, exit_code);
  c::add_agent(app, exit_code);
  c::add_compare(app, exit_code);
  c::add_report(app, exit_code);
  c::add_history(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help/--version exit 0; a bad option or value is a configuration error like a bad file.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const gaitswarm::ConfigError& e) {
    std::cerr << "gaitswarm: configuration error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gaitswarm: error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
