#include <iostream>

#include "engine/registry.hpp"
#include "experiments/cli/commands.hpp"

namespace pdr::cli {

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " | ") + x;
  return s;
}
}  // namespace

void add_algorithms_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("algorithms", "List the registered algorithms, one id per line");
  auto verbose = std::make_shared<bool>(false);
  sub->add_flag("--parameters,-p", *verbose, "Also list each algorithm's parameters (field unit, default)");
  sub->callback([&exit_code, verbose] {
    for (auto make : engine::algorithm_factories()) {
      const auto a = make();
      std::cout << a->id() << "\t" << a->description() << "\n";
      if (*verbose) {
        for (const auto& p : a->parameters()) {
          if (p.type == engine::ParameterType::kNumber)
            std::cout << "    " << p.key << " = " << p.value_si / p.to_si << " " << p.unit << "\t" << p.doc << "\n";
          else  // a choice lists its values; a name has none by default
            std::cout << "    " << p.key << " = " << (p.text.empty() ? "(none)" : p.text)
                      << (p.choices.empty() ? "" : "  [" + join(p.choices) + "]") << "\t" << p.doc << "\n";
        }
      }
    }
    exit_code = 0;
  });
}

}  // namespace pdr::cli
