#include "experiments/config_datasets.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "datasets/catalog/dataset_catalog.hpp"
#include "datasets/catalog/yaml_reader.hpp"
#include "datasets/input_error.hpp"

namespace pdr::experiments {

namespace fs = std::filesystem;
using Reader = YamlReader;

namespace {
std::vector<int> read_imus(const Reader& r, const YAML::Node& n) {
  if (!n) return {1};
  if (!n.IsSequence() || n.size() == 0) r.fail(n, "imus must be a list such as [1] or [1, 2]");
  std::vector<int> imus;
  for (const auto& x : n) {
    const int imu = r.as<int>(x, "imus");
    if (imu != 1 && imu != 2) r.fail(x, "imus: an IMU is 1 or 2, got " + x.Scalar());
    if (std::find(imus.begin(), imus.end(), imu) != imus.end()) r.fail(x, "imus: IMU " + x.Scalar() + " listed twice");
    imus.push_back(imu);
  }
  return imus;
}
}  // namespace

fs::path project_root(const fs::path& config_file) {
  std::error_code ec;
  auto dir = fs::absolute(config_file, ec).parent_path();
  for (auto d = dir; !d.empty(); d = d.parent_path()) {
    if (fs::exists(d / ".git", ec)) return d;
    if (d == d.parent_path()) break;
  }
  return dir;
}

namespace {
/// A described dataset's files, or the first problem of its patterns (at the description's line).
void add_described_files(DatasetSpec& d, const DatasetEntry& e, const std::string& data_root) {
  const auto found = find_dataset_files(e, data_root);
  if (!found.problems.empty()) {
    const auto& p = found.problems.front();
    throw datasets::InputError(
        e.file, p.line,
        p.text +
            (e.folder.empty()
                 ? ""
                 : " (the data root is " + data_root +
                       ": set it with --data-root DIR or PDR_DATA_ROOT; `pdrbench datasets` lists what is found)"));
  }
  for (const auto& f : found.files) d.files.push_back({f.path, f.truth});
}

DatasetSpec described_dataset(const YAML::Node& n, std::shared_ptr<const DatasetEntry> e) {
  DatasetSpec d;
  d.line = Reader::line_of(n);
  d.kind = DatasetKind::kCatalog;
  d.catalog = e->name;
  d.format = e->format;
  d.imus = e->imus;
  d.align_stride = e->truth.align_stride;
  d.entry = std::move(e);
  return d;
}

/// {name: gdin}: a catalog dataset, its files found below the data root.
DatasetSpec read_catalog_dataset(const Reader& r, const YAML::Node& n, const std::string& data_root) {
  r.keys(n, "a catalog dataset", {"name"});
  const auto name = r.as<std::string>(n["name"], "name");
  const auto* e = find_dataset(name);
  if (!e) {
    std::string names;
    for (const auto& x : dataset_catalog()) names += (names.empty() ? "" : ", ") + x.name;
    std::string dirs;
    for (const auto& x : catalog_dirs()) dirs += (dirs.empty() ? "" : ", ") + x;
    r.fail(n["name"], "unknown dataset '" + name + "' (the catalog has " + (names.empty() ? "none" : names) +
                          "; searched " + (dirs.empty() ? "no folder" : dirs) +
                          "; add a folder with --catalog DIR or PDR_CATALOG, or name a file with {description: FILE})");
  }
  auto d = described_dataset(n, std::make_shared<const DatasetEntry>(*e));
  const auto found = find_dataset_files(*e, data_root);
  if (found.files.empty())
    r.fail(n["name"],
           "no files of dataset " + name + " in " + found.dir +
               " (set the data root with --data-root DIR or PDR_DATA_ROOT; `pdrbench datasets` lists what is found)");
  add_described_files(d, *e, data_root);
  return d;
}

/// {description: my-walks.yaml}: a description file, relative to the sweep's folder.
DatasetSpec read_description_dataset(const Reader& r, const YAML::Node& n, const std::string& data_root) {
  r.keys(n, "a described dataset", {"description"});
  auto path = r.as<std::string>(n["description"], "description");
  if (!fs::path(path).is_absolute()) path = (fs::path(r.file()).parent_path() / path).lexically_normal().string();
  std::error_code ec;
  if (fs::is_directory(path, ec))
    r.fail(n["description"], path + " is a folder; description names a dataset description (YAML) file");
  if (!fs::is_regular_file(path, ec)) r.fail(n["description"], "dataset description " + path + " does not exist");
  auto e = std::make_shared<const DatasetEntry>(read_dataset_description(path));
  auto d = described_dataset(n, e);
  add_described_files(d, *e, data_root);
  return d;
}
}  // namespace

DatasetSpec read_dataset(const Reader& r, const YAML::Node& n, const fs::path& root,
                         const std::optional<std::string>& data_dir, const std::string& data_root) {
  if (n.IsMap() && n["name"] && !n["kind"]) return read_catalog_dataset(r, n, data_root);
  if (n.IsMap() && n["description"] && !n["kind"]) return read_description_dataset(r, n, data_root);
  DatasetSpec d;
  d.line = Reader::line_of(n);
  if (!n.IsMap() || !n["kind"])
    r.fail(n,
           "each dataset needs a kind (simulated, real, emulated, files), the name of a catalog dataset or a "
           "description file ({description: FILE})");
  const auto kind = r.as<std::string>(n["kind"], "kind");
  if (kind == "simulated") {
    d.kind = DatasetKind::kSimulated;
    r.keys(n, "a simulated dataset", {"kind", "walks", "seed", "regime", "length", "imus"});
    if (n["walks"]) {
      const auto w = r.as<long long>(n["walks"], "walks");
      if (w < 1) r.fail(n["walks"], "walks must be at least 1, got " + n["walks"].Scalar());
      d.walks = static_cast<std::size_t>(w);
    }
    if (n["seed"]) d.seed = r.as<std::uint64_t>(n["seed"], "seed");
    if (n["regime"]) {
      d.regime = r.as<std::string>(n["regime"], "regime");
      if (d.regime != "seed" && d.regime != "normal") r.fail(n["regime"], "regime is seed or normal, got " + d.regime);
    }
    if (n["length"]) d.length_m = r.positive(n["length"], "length [m]");
  } else if (kind == "real" || kind == "emulated") {
    d.kind = kind == "real" ? DatasetKind::kReal : DatasetKind::kEmulated;
    r.keys(n, "a " + kind + " dataset", {"kind", "path", "imus", "true_length"});
    std::string path = "../shared/datasets/iez";
    if (n["path"]) path = r.as<std::string>(n["path"], "path");
    if (data_dir) {
      d.path = *data_dir;
    } else {
      d.path = fs::path(path).is_absolute() ? path : (root / path).lexically_normal().string();
    }
    std::error_code ec;
    if (!fs::is_directory(d.path, ec))
      r.fail(n["path"] ? n["path"] : n, "data folder " + d.path + " does not exist" +
                                            (data_dir ? " (from --data)" : " (use --data DIR to point elsewhere)"));
    if (n["true_length"]) d.true_length_m = r.positive(n["true_length"], "true_length [m]");
    // The prototype's walks: the course of the paper's own description (configs/datasets/iez.yaml).
    else if (const auto* iez = find_dataset("iez"))
      d.true_length_m = iez->truth.length_m;
  } else if (kind == "files") {
    // The keys of a dataset description (dataset_catalog.hpp), relative to the project root, plus
    // `config`: the configuration column its walks appear in; without, a column of its own.
    auto e = read_description_node(r, n, root.string(), {"kind", "config"});
    if (!n["config"] && e.name.empty())
      r.fail(n, "a files dataset without config forms a column of its own: give it a name");
    if (e.name.empty()) e.name = "files";
    if (data_dir)  // --data: the listed files' names, in that folder
      for (auto& f : e.files) f.pattern = (fs::path(*data_dir) / fs::path(f.pattern).filename()).string();
    auto entry = std::make_shared<const DatasetEntry>(std::move(e));
    d = described_dataset(n, entry);
    add_described_files(d, *entry, data_root);
    if (n["config"]) {
      d.kind = DatasetKind::kFiles;
      const auto code = engine::parse_config_code(r.as<std::string>(n["config"], "config"));
      if (!code) r.fail(n["config"], "config is C<a><g> with range indices 0..3, got " + n["config"].Scalar());
      d.config = *code;
    }
    return d;
  } else {
    r.fail(n["kind"], "unknown dataset kind '" + kind + "' (simulated, real, emulated, files)");
  }
  d.imus = read_imus(r, n["imus"]);
  return d;
}

}  // namespace pdr::experiments
