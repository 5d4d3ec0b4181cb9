#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/dataset_catalog.hpp"

namespace pdr::cli {

void add_datasets_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("datasets", "List the dataset descriptions (configs/datasets/, --catalog DIR) and the files found on disk");
  auto root = std::make_shared<std::string>();
  auto catalogs = std::make_shared<std::vector<std::string>>();
  sub->add_option("--data-root", *root, "Folder holding one folder per dataset (default $PDR_DATA_ROOT, else ../shared/datasets)");
  sub->add_option("--catalog", *catalogs, "Also read the dataset descriptions (*.yaml) of this folder, before the shipped ones (repeatable; also PDR_CATALOG)");
  sub->callback([&exit_code, root, catalogs] {
    experiments::set_catalog_dirs(*catalogs);
    const auto dir = experiments::resolve_data_root(root->empty() ? std::nullopt : std::optional(*root));
    std::cout << "data root: " << dir << "\ncatalog folders:";
    for (const auto& d : experiments::catalog_dirs()) std::cout << " " << d;
    std::cout << "\n";
    for (const auto& e : experiments::dataset_catalog()) {
      const auto found = experiments::find_dataset_files(e, dir);
      std::cout << e.name << "\t" << e.format;
      if (e.rate_hz) std::cout << ", " << *e.rate_hz << " Hz";
      std::cout << ", ground truth " << (e.truth.kind.empty() ? "none" : e.truth.kind) << ", " << found.files.size()
                << " files found in " << found.dir << "\n";
      if (!e.title.empty()) std::cout << "    " << e.title << "\n";
      std::cout << "    described in " << e.file << "\n";
      if (!e.origin.empty()) std::cout << "    origin: " << e.origin << "; licence: " << (e.licence.empty() ? "not stated" : e.licence) << "\n";
      for (const auto& f : found.files) std::cout << "    " << f.path << "\n";
      for (const auto& p : found.problems) std::cout << "    not found: " << e.file << ":" << p.line << ": " << p.text << "\n";
    }
    exit_code = 0;
  });
}

}  // namespace pdr::cli
