#pragma once
// Subcommands of pdrbench. Each adds itself to the app and writes its exit code into `exit_code`:
// 0 success, 1 a check failed, 2 bad input or usage. Errors are thrown (datasets::InputError,
// std::invalid_argument, std::runtime_error) and turned into a message and exit 2 by main.
#include <CLI/CLI.hpp>

namespace pdr::cli {

void add_walk_command(CLI::App& app, int& exit_code);
void add_algorithms_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_stats_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_check_command(CLI::App& app, int& exit_code);
void add_merge_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);
void add_signature_command(CLI::App& app, int& exit_code);
void add_datasets_command(CLI::App& app, int& exit_code);

}  // namespace pdr::cli
