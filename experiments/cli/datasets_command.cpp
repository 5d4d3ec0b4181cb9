#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/dataset_catalog.hpp"

namespace pdr::cli {

void add_datasets_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("datasets", "List the dataset catalog (configs/datasets/) and the files found on disk");
  auto root = std::make_shared<std::string>();
  sub->add_option("--data-root", *root, "Folder holding one folder per dataset (default $PDR_DATA_ROOT, else ../shared/datasets)");
  sub->callback([&exit_code, root] {
    const auto dir = experiments::resolve_data_root(root->empty() ? std::nullopt : std::optional(*root));
    std::cout << "data root: " << dir << "\n";
    for (const auto& e : experiments::dataset_catalog()) {
      const auto found = experiments::find_dataset_files(e, dir);
      std::cout << e.name << "\t" << e.format << ", " << e.rate_hz << " Hz, ground truth " << e.truth_kind << ", "
                << found.size() << " files found in " << dir << "/" << e.folder << "\n"
                << "    " << e.title << "\n    origin: " << e.origin << "; licence: " << e.licence << "\n";
      for (const auto& f : found) std::cout << "    " << f.path << "\n";
    }
    exit_code = 0;
  });
}

}  // namespace pdr::cli
