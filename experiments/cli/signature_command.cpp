#include "experiments/cli/commands.hpp"

namespace pdr::cli {
void add_signature_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("signature", "Measure the simulator.md quantities (in progress)");
  sub->callback([&exit_code] { exit_code = 2; });
}
}  // namespace pdr::cli
