#include "experiments/dataset_catalog.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "datasets/csv_text.hpp"
#include "datasets/input_error.hpp"
#include "datasets/loader.hpp"
#include "experiments/format_file.hpp"
#include "experiments/yaml_reader.hpp"

#ifndef PDR_SOURCE_CATALOG
#define PDR_SOURCE_CATALOG ""
#endif

namespace pdr::experiments {

namespace fs = std::filesystem;

namespace {

const char* const kKinds[] = {"trajectory", "footsteps", "closed_loop", "length"};

std::string text_of(const YamlReader& r, const YAML::Node& root, const char* key, bool required = true) {
  const auto& n = root[key];
  if (!n) {
    if (required) r.fail(root, std::string("missing ") + key);
    return "";
  }
  return r.as<std::string>(n, key);
}

std::string where(const YamlReader& r, const YAML::Node& n) {
  return r.file() + ":" + std::to_string(YamlReader::line_of(n));
}

/// `truth:` of the dataset (`file_level` false) or of one file, over `base`.
DeclaredTruth read_truth(const YamlReader& r, const YAML::Node& n, DeclaredTruth t, bool file_level) {
  if (file_level) r.keys(n, "a file's truth", {"closed_loop", "length_m", "source"});
  else r.keys(n, "truth", {"kind", "source", "align_stride", "closed_loop", "length_m"});
  t.from = where(r, n);
  if (n["source"]) t.source = r.as<std::string>(n["source"], "truth.source");
  if (n["closed_loop"]) t.closed_loop = r.as<bool>(n["closed_loop"], "truth.closed_loop (true or false)");
  if (const auto& l = n["length_m"]) {
    t.length_m = r.positive(l, "truth.length_m [m]");
    if (const auto u = r.unit_comment(l); !u.empty() && u != "m") r.fail(l, "truth.length_m is in m, but the comment says " + u);
  }
  if (n["kind"]) {
    t.kind = r.as<std::string>(n["kind"], "truth.kind");
    if (std::none_of(std::begin(kKinds), std::end(kKinds), [&](const char* k) { return t.kind == k; }))
      r.fail(n["kind"], "truth.kind '" + t.kind + "' is not one of trajectory, footsteps, closed_loop, length");
  } else if (t.kind.empty()) {  // a file inherits the dataset's kind
    t.kind = t.length_m ? "length" : t.closed_loop ? "closed_loop" : "";
  }
  if (t.kind == "length" && !t.length_m) r.fail(n, "a length truth needs length_m (m)");
  if (t.kind == "closed_loop" && !t.closed_loop) t.closed_loop = true;
  if (n["align_stride"]) {
    if (t.kind != "footsteps") r.fail(n["align_stride"], "align_stride applies to footsteps only");
    t.align_stride = static_cast<int>(r.count(n["align_stride"], "align_stride"));
    if (t.align_stride < 1) r.fail(n["align_stride"], "align_stride must be at least 1");
  }
  return t;
}

std::string resolve(const std::string& base_dir, const std::string& p) {
  return fs::path(p).is_absolute() || base_dir.empty() ? p : (fs::path(base_dir) / p).lexically_normal().string();
}

bool has_glob(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

}  // namespace

DatasetEntry read_description_node(const YamlReader& r, const YAML::Node& root, const std::string& base_dir,
                                   std::initializer_list<const char*> extra) {
  std::vector<const char*> allowed{"name", "title", "origin", "licence", "citation", "folder", "files", "format",
                                   "imus", "rate", "floor", "truth", "published"};
  allowed.insert(allowed.end(), extra.begin(), extra.end());
  if (!root.IsMap()) r.fail(root, "a dataset description is a map with name, files, format, truth, ...");
  for (const auto& kv : root) {
    const auto key = r.as<std::string>(kv.first, "a dataset description: a key");
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      r.fail(kv.first, "unknown key '" + key + "' in a dataset description (allowed: " + list + ")");
    }
  }
  DatasetEntry e;
  e.file = r.file();
  e.base_dir = base_dir;
  e.name = text_of(r, root, "name", false);
  e.title = text_of(r, root, "title", false);
  e.origin = text_of(r, root, "origin", false);
  e.licence = text_of(r, root, "licence", false);
  e.citation = text_of(r, root, "citation", false);
  e.folder = text_of(r, root, "folder", false);
  if (const auto& f = root["format"]) {
    e.format = r.as<std::string>(f, "format");
    if (!datasets::parse_file_format(e.format)) e.format = resolve(base_dir, e.format);  // a format file
    try {
      datasets::LoadOptions probe;
      select_format(e.format, probe);
    } catch (const std::invalid_argument& x) {
      r.fail(f, x.what());
    } catch (const datasets::InputError& x) {
      r.fail(f, std::string("its format file: ") + x.what());
    }
  } else {
    e.format = "auto";
  }
  if (const auto& t = root["truth"]) e.truth = read_truth(r, t, {}, false);
  const auto& files = root["files"];
  if (!files) r.fail(root, "missing files (one glob, or a list of globs, paths or {path, truth})");
  if (files.IsScalar()) {
    e.files.push_back({files.Scalar(), YamlReader::line_of(files), std::nullopt});
  } else {
    if (!files.IsSequence() || files.size() == 0) r.fail(files, "files must be one glob or a non-empty list");
    for (const auto& f : files) {
      if (f.IsScalar()) {
        e.files.push_back({f.Scalar(), YamlReader::line_of(f), std::nullopt});
        continue;
      }
      r.keys(f, "a file entry", {"path", "truth"});
      if (!f["path"]) r.fail(f, "a file entry needs a path");
      CatalogFile cf{r.as<std::string>(f["path"], "path"), YamlReader::line_of(f), std::nullopt};
      if (f["truth"]) cf.truth = read_truth(r, f["truth"], e.truth, true);
      e.files.push_back(std::move(cf));
    }
  }
  if (const auto& imus = root["imus"]) {
    if (!imus.IsSequence() || imus.size() == 0) r.fail(imus, "imus must be a list such as [1] or [1, 2]");
    e.imus.clear();
    for (const auto& i : imus) {
      const int v = r.as<int>(i, "imus");
      if (v != 1 && v != 2) r.fail(i, "imus: an IMU is 1 or 2, got " + i.Scalar());
      if (std::find(e.imus.begin(), e.imus.end(), v) != e.imus.end()) r.fail(i, "imus: IMU " + i.Scalar() + " listed twice");
      e.imus.push_back(v);
    }
  }
  if (const auto& rate = root["rate"]) {
    e.rate_hz = r.positive(rate, "rate [Hz]");
    if (const auto u = r.unit_comment(rate); !u.empty() && u.rfind("Hz", 0) != 0)
      r.fail(rate, "rate is in Hz, but the comment says " + u);
  }
  if (const auto& fl = root["floor"]) {
    const auto v = r.as<std::string>(fl, "floor");
    if (v != "flat" && v != "uneven") r.fail(fl, "floor is flat or uneven, got " + v);
    e.flat_floor = v == "flat";
  }
  if (const auto& pub = root["published"]) {
    if (!pub.IsSequence()) r.fail(pub, "published must be a list of {metric, value or per_file, method, source}");
    for (const auto& p : pub) {
      r.keys(p, "a published figure", {"metric", "value", "per_file", "method", "source"});
      PublishedFigure f;
      f.metric = text_of(r, p, "metric");
      f.method = text_of(r, p, "method");
      f.source = text_of(r, p, "source");
      if (p["value"]) f.value = r.as<double>(p["value"], "value");
      if (const auto& pf = p["per_file"]) {
        if (!pf.IsMap()) r.fail(pf, "per_file is a map of file name: value");
        for (const auto& kv : pf) f.per_file[r.as<std::string>(kv.first, "a file name")] = r.as<double>(kv.second, "value");
      }
      if (f.value.has_value() == !f.per_file.empty()) r.fail(p, "a published figure has either value or per_file");
      e.published.push_back(std::move(f));
    }
  }
  return e;
}

DatasetEntry parse_catalog_entry(const std::string& text, const std::string& file, const std::string& base_dir) {
  const YamlReader r(file, text);
  const YAML::Node root = r.load(text);
  if (!root.IsMap()) r.fail_line(1, "a dataset description is a map with name, files, format, truth, ...");
  const auto dir = base_dir.empty() ? fs::path(file).parent_path().string() : base_dir;
  auto e = read_description_node(r, root, dir);
  if (e.name.empty()) r.fail(root, "missing name (the dataset's column in the tables)");
  return e;
}

DatasetEntry read_dataset_description(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw datasets::InputError(path, 0, "is a folder; a dataset description is a YAML file (--catalog takes a folder)");
  return parse_catalog_entry(datasets::read_text_file(path), path);
}

namespace {

std::mutex catalog_mutex;
std::vector<std::string> cli_dirs;

/// The installed share/pdrbench/configs/datasets beside bin/pdrbench.
std::string installed_dir() {
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / "share" / "pdrbench" / "configs" / "datasets").string();
}

std::vector<std::string> search_dirs_locked() {
  std::vector<std::string> dirs = cli_dirs;
  if (const char* env = std::getenv("PDR_CATALOG"); env && *env) {
    std::istringstream in(env);
    for (std::string d; std::getline(in, d, ':');)
      if (!d.empty()) dirs.push_back(d);
  }
  std::error_code ec;
  for (const auto& d : std::vector<std::string>{installed_dir(), PDR_SOURCE_CATALOG})
    if (!d.empty() && fs::is_directory(d, ec)) dirs.push_back(d);
  return dirs;
}

}  // namespace

std::vector<std::string> catalog_dirs() {
  const std::lock_guard lock(catalog_mutex);
  return search_dirs_locked();
}

void set_catalog_dirs(const std::vector<std::string>& dirs) {
  const std::lock_guard lock(catalog_mutex);
  cli_dirs = dirs;
}

const std::vector<DatasetEntry>& dataset_catalog() {
  const std::lock_guard lock(catalog_mutex);
  static std::vector<std::string> loaded_from;
  static std::vector<DatasetEntry> catalog;
  static bool loaded = false;
  const auto dirs = search_dirs_locked();
  if (loaded && dirs == loaded_from) return catalog;
  std::vector<DatasetEntry> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    std::error_code ec;
    if (!fs::is_directory(dirs[i], ec)) {
      const bool cli = i < cli_dirs.size();
      throw datasets::InputError(dirs[i], 0, std::string(fs::exists(dirs[i], ec) ? "is not a folder" : "does not exist") +
                                                  (cli ? " (from --catalog)" : " (from PDR_CATALOG)"));
    }
    std::vector<fs::path> files;
    for (const auto& f : fs::directory_iterator(dirs[i], ec))
      if (f.is_regular_file() && (f.path().extension() == ".yaml" || f.path().extension() == ".yml")) files.push_back(f.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      auto e = read_dataset_description(f.string());
      if (names.insert(e.name).second) out.push_back(std::move(e));
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  catalog = std::move(out);
  loaded_from = dirs;
  loaded = true;
  return catalog;
}

const DatasetEntry* find_dataset(const std::string& name) {
  for (const auto& e : dataset_catalog())
    if (e.name == name) return &e;
  return nullptr;
}

std::string resolve_data_root(const std::optional<std::string>& cli) {
  // A root given explicitly that is no folder would list nothing and find no file, silently.
  const auto given = [](const std::string& dir, const std::string& how) {
    std::error_code ec;
    if (!fs::exists(dir, ec)) throw std::invalid_argument("data root " + dir + " (" + how + ") does not exist");
    if (!fs::is_directory(dir, ec))
      throw std::invalid_argument("data root " + dir + " (" + how + ") is not a folder: it holds one folder per dataset");
    return dir;
  };
  if (cli) return given(*cli, "--data-root");
  if (const char* env = std::getenv("PDR_DATA_ROOT"); env && *env) return given(env, "PDR_DATA_ROOT");
  return "../shared/datasets";
}

FoundFiles find_dataset_files(const DatasetEntry& e, const std::string& root) {
  FoundFiles out;
  out.dir = e.folder.empty() ? e.base_dir : (fs::path(root) / e.folder).string();
  std::set<std::string> seen;
  for (const auto& p : e.files) {
    const auto at = [&](std::string text) { out.problems.push_back({p.line, std::move(text)}); };
    const fs::path full = resolve(out.dir, p.pattern);
    const auto truth = p.truth ? *p.truth : e.truth;
    std::error_code ec;
    const auto dir = full.parent_path();
    const auto glob = full.filename().string();
    if (!has_glob(dir.string()) && !has_glob(glob)) {  // a path
      if (fs::is_directory(full, ec)) at(full.string() + " is a folder, not a file");
      else if (!fs::exists(full, ec)) at("file " + full.string() + " does not exist");
      else if (seen.insert(full.string()).second) out.files.push_back({full.string(), truth});
      continue;
    }
    if (has_glob(dir.string())) {
      at("a glob matches file names only, not folders: " + p.pattern);
      continue;
    }
    if (!fs::is_directory(dir, ec)) {
      at("folder " + dir.string() + " does not exist");
      continue;
    }
    std::vector<std::string> names;
    for (const auto& f : fs::directory_iterator(dir, ec))
      if (f.is_regular_file() && fnmatch(glob.c_str(), f.path().filename().c_str(), 0) == 0)
        names.push_back(f.path().string());
    std::sort(names.begin(), names.end());
    if (names.empty()) at("glob '" + glob + "' matches no file in " + dir.string());
    for (auto& n : names)
      if (seen.insert(n).second) out.files.push_back({std::move(n), truth});
  }
  return out;
}

std::optional<DeclaredTruth> truth_for_file(const DatasetEntry& e, const std::string& path) {
  const auto name = fs::path(path).filename().string();
  for (const auto& p : e.files)
    if (fnmatch(fs::path(p.pattern).filename().c_str(), name.c_str(), 0) == 0) return p.truth ? *p.truth : e.truth;
  return std::nullopt;
}

const DatasetEntry* catalog_entry_for(const std::string& path, const std::string& format_name) {
  for (const auto& e : dataset_catalog())
    if (e.format == format_name && truth_for_file(e, path)) return &e;
  return nullptr;
}

void apply_declared_truth(datasets::Recording& rec, const DeclaredTruth& truth) {
  if (truth.length_m) rec.true_length_m = *truth.length_m;
  if (!std::holds_alternative<std::monostate>(rec.truth)) {
    if (auto* l = std::get_if<datasets::LengthTruth>(&rec.truth); l && rec.true_length_m) l->length_m = *rec.true_length_m;
    return;
  }
  if (truth.length_m) rec.truth = datasets::LengthTruth{*truth.length_m, truth.closed_loop};
  else if (truth.closed_loop) rec.truth = datasets::ClosedLoopTruth{};
}

}  // namespace pdr::experiments
