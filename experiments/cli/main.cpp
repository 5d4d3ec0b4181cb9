// pdrbench: experiment runner and statistics harness for foot-mounted inertial PDR.
#include <cstdio>
#include <exception>
#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/heap.hpp"

int main(int argc, char** argv) {
  pdr::experiments::keep_freed_heap();  // walk after walk reuses the same memory (heap.hpp)
  CLI::App app{"pdrbench: foot-mounted inertial PDR experiment runner and statistics harness"};
  app.require_subcommand(1);
  int exit_code = 0;
  pdr::cli::add_walk_command(app, exit_code);
  pdr::cli::add_algorithms_command(app, exit_code);
  pdr::cli::add_bench_command(app, exit_code);
  pdr::cli::add_stats_command(app, exit_code);
  pdr::cli::add_run_command(app, exit_code);
  pdr::cli::add_check_command(app, exit_code);
  pdr::cli::add_merge_command(app, exit_code);
  pdr::cli::add_simulate_command(app, exit_code);
  pdr::cli::add_signature_command(app, exit_code);
  pdr::cli::add_datasets_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pdrbench: error: " << e.what() << "\n";
    return 2;
  }
  return exit_code;
}
