#include <iostream>

#include "engine/registry.hpp"
#include "experiments/cli/commands.hpp"

namespace pdr::cli {

void add_algorithms_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("algorithms", "List the registered algorithms, one id per line");
  auto verbose = std::make_shared<bool>(false);
  sub->add_flag("--parameters,-p", *verbose, "Also list each algorithm's parameters (field unit, default)");
  sub->callback([&exit_code, verbose] {
    for (auto make : engine::algorithm_factories()) {
      const auto a = make();
      std::cout << a->id() << "\t" << a->description() << "\n";
      if (*verbose)
        for (const auto& p : a->parameters())
          std::cout << "    " << p.key << " = " << p.value_si / p.to_si << " " << p.unit << "\t" << p.doc << "\n";
    }
    exit_code = 0;
  });
}

}  // namespace pdr::cli
