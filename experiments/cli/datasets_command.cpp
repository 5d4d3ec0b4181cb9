#include <iomanip>
#include <iostream>
#include <sstream>

#include "experiments/cli/commands.hpp"
#include "datasets/catalog/dataset_catalog.hpp"

namespace pdr::cli {

namespace {

struct DatasetsOptions {
  std::string root;
  std::vector<std::string> catalogs;
  std::vector<std::string> verify;  ///< names; empty with --verify: every dataset
  std::string checksums;            ///< the dataset whose checksums block to print
  std::vector<std::string> with;    ///< extra globs for --checksums
};

const experiments::DatasetEntry& named(const std::string& name) {
  if (const auto* e = experiments::find_dataset(name)) return *e;
  std::string names;
  for (const auto& e : experiments::dataset_catalog()) names += (names.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument("no dataset named '" + name + "' in the catalog (" + names + ")");
}

void list(const std::string& dir) {
  for (const auto& e : experiments::dataset_catalog()) {
    const auto found = experiments::find_dataset_files(e, dir);
    std::cout << e.name << "\t" << e.format;
    if (e.rate_hz) std::cout << ", " << *e.rate_hz << " Hz";
    std::cout << ", ground truth " << (e.truth.kind.empty() ? "none" : e.truth.kind) << ", " << found.files.size()
              << " files found in " << found.dir << "\n";
    if (!e.title.empty()) std::cout << "    " << e.title << "\n";
    std::cout << "    described in " << e.file << "\n";
    if (!e.origin.empty())
      std::cout << "    origin: " << e.origin << "; licence: " << (e.licence.empty() ? "not stated" : e.licence)
                << "\n";
    if (!e.url.empty()) std::cout << "    url: " << e.url << "\n";
    for (const auto& f : found.files) std::cout << "    " << f.path << "\n";
    for (const auto& p : found.problems)
      std::cout << "    not found: " << e.file << ":" << p.line << ": " << p.text << "\n";
  }
}

/// One line per file, a line per dataset, a summary; 0 only when every listed file is ok.
int verify(const DatasetsOptions& o, const std::string& dir) {
  std::vector<const experiments::DatasetEntry*> entries;
  for (const auto& n : o.verify)
    if (!n.empty()) entries.push_back(&named(n));  // a bare --verify gives CLI11's one empty value
  if (entries.empty())
    for (const auto& e : experiments::dataset_catalog()) entries.push_back(&e);
  std::size_t ok = 0, bad = 0, unlisted = 0, unchecked = 0;
  std::uintmax_t hashed = 0;
  for (const auto* e : entries) {
    const auto check = experiments::verify_dataset_files(*e, dir);
    hashed += check.bytes_hashed;
    if (!check.has_checksums) {
      ++unchecked;
      std::cout << e->name << ": not verified: " << e->file
                << " has no checksums (write them with pdrbench datasets --checksums " << e->name << ")\n";
    }
    std::size_t d_ok = 0, d_bad = 0, d_unlisted = 0;
    for (const auto& f : check.files) {
      const auto state = experiments::to_string(f.state);
      std::cout << "  " << std::left << std::setw(11) << state << " " << e->name << "/" << f.file;
      if (!f.detail.empty()) std::cout << ": " << f.detail;
      if (f.state != experiments::FileState::ok && f.line) std::cout << " (" << e->file << ":" << f.line << ")";
      std::cout << "\n";
      if (f.state == experiments::FileState::ok)
        ++d_ok;
      else if (f.state == experiments::FileState::not_listed)
        ++d_unlisted;
      else
        ++d_bad;
    }
    if (check.has_checksums)
      std::cout << e->name << ": " << (check.ok() ? "ok" : "NOT OK") << ", " << d_ok << " of " << (d_ok + d_bad)
                << " listed files ok" << (d_unlisted ? ", " + std::to_string(d_unlisted) + " found but not listed" : "")
                << " in " << check.dir << "\n";
    ok += d_ok;
    bad += d_bad;
    unlisted += d_unlisted;
  }
  std::ostringstream mb;
  mb << std::fixed << std::setprecision(1) << static_cast<double>(hashed) / 1e6;
  const bool all_ok = bad == 0 && unchecked == 0;
  std::cout << "verify: " << (all_ok ? "ok" : "FAILED") << ": " << entries.size() << " datasets, " << ok
            << " files ok, " << bad << " not ok, " << unlisted << " not listed, " << unchecked << " without checksums; "
            << mb.str() << " MB read\n";
  return all_ok ? 0 : 2;  // a copy that is not the published one is bad input, as elsewhere
}

}  // namespace

void add_datasets_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("datasets",
                                 "List the dataset descriptions (configs/datasets/, --catalog DIR) and the files found "
                                 "on disk; --verify checks a copy against their checksums");
  auto o = std::make_shared<DatasetsOptions>();
  sub->add_option("--data-root", o->root,
                  "Folder holding one folder per dataset (default $PDR_DATA_ROOT, else ../shared/datasets)");
  sub->add_option("--catalog", o->catalogs,
                  "Also read the dataset descriptions (*.yaml) of this folder, before the shipped ones (repeatable; "
                  "also PDR_CATALOG)");
  auto* verify_opt = sub->add_option("--verify", o->verify,
                                     "Check the local copy of these datasets (default: all) against the sizes and "
                                     "SHA-256 of their descriptions' checksums; exit 2 unless every listed file is ok")
                         ->expected(0, -1);
  auto* sums_opt = sub->add_option("--checksums", o->checksums,
                                   "Print the checksums: block (size, SHA-256) of this dataset's files found on disk, "
                                   "to paste into its description");
  sub->add_option("--with", o->with,
                  "With --checksums: also these files (globs relative to the dataset's folder, e.g. the truth files a "
                  "format reads; repeatable)")
      ->needs(sums_opt);
  verify_opt->excludes(sums_opt);
  sub->callback([&exit_code, o, verify_opt, sums_opt] {
    experiments::set_catalog_dirs(o->catalogs);
    const auto dir = experiments::resolve_data_root(o->root.empty() ? std::nullopt : std::optional(o->root));
    if (sums_opt->count() > 0) {
      const auto& e = named(o->checksums);
      std::string how = "bytes and SHA-256 by pdrbench datasets --checksums " + e.name;
      for (const auto& w : o->with) how += " --with '" + w + "'";
      std::cout << experiments::checksums_yaml(experiments::compute_checksums(e, dir, o->with), how);
      exit_code = 0;
      return;
    }
    std::cout << "data root: " << dir << "\ncatalog folders:";
    for (const auto& d : experiments::catalog_dirs()) std::cout << " " << d;
    std::cout << "\n";
    if (verify_opt->count() > 0) {
      exit_code = verify(*o, dir);
      return;
    }
    list(dir);
    exit_code = 0;
  });
}

}  // namespace pdr::cli
