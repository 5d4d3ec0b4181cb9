#include "datasets/catalog/dataset_catalog.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "datasets/formats/csv_text.hpp"
#include "datasets/file_digest.hpp"
#include "datasets/input_error.hpp"
#include "datasets/formats/loader.hpp"
#include "datasets/catalog/format_file.hpp"
#include "datasets/catalog/yaml_reader.hpp"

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

/// `truth.file`: where each recording's truth file is and how to read it, units converted to SI
/// factors here (the one place).
datasets::TruthFileSpec read_truth_file_spec(const YamlReader& r, const YAML::Node& n, bool footsteps) {
  r.keys(n, "truth.file",
         {"path", "columns", "time_unit", "time_offset", "position_unit", "delimiter", "skip_lines", "header", "frame",
          "left_handed", "z_up"});
  datasets::TruthFileSpec s;
  s.kind = footsteps ? datasets::TruthFileKind::kFootsteps : datasets::TruthFileKind::kTrajectory;
  s.pattern = text_of(r, n, "path");
  if (s.pattern.empty() || s.pattern.find('/') != std::string::npos)
    r.fail(n["path"], "truth.file.path is a file name beside each recording, e.g. \"{name}_gt.csv\"");
  const auto& c = n["columns"];
  if (!c)
    r.fail(n, footsteps ? "truth.file needs columns: {stride, x, y[, z]}" : "truth.file needs columns: {[t,] x, y, z}");
  if (footsteps)
    r.keys(c, "truth.file.columns", {"stride", "x", "y", "z"});
  else
    r.keys(c, "truth.file.columns", {"t", "x", "y", "z"});
  for (const char* axis : {"x", "y"})
    if (!c[axis]) r.fail(c, std::string("truth.file.columns needs ") + axis);
  if (!footsteps && !c["z"]) r.fail(c, "truth.file.columns needs z");
  if (footsteps && !c["stride"]) r.fail(c, "truth.file.columns needs stride (the stride number)");
  if (footsteps) s.stride = read_column(r, c["stride"], "truth.file.columns.stride");
  if (c["t"]) s.time = read_column(r, c["t"], "truth.file.columns.t");
  s.position[0] = read_column(r, c["x"], "truth.file.columns.x");
  s.position[1] = read_column(r, c["y"], "truth.file.columns.y");
  if (c["z"]) s.position[2] = read_column(r, c["z"], "truth.file.columns.z");
  if (const auto& u = n["time_unit"]) {
    if (!s.time) r.fail(u, "truth.file.time_unit without a time column (columns.t)");
    const auto unit = r.as<std::string>(u, "truth.file.time_unit");
    if (unit == "s")
      s.time_scale_s = 1.0;
    else if (unit == "ms")
      s.time_scale_s = 1e-3;
    else if (unit == "us")
      s.time_scale_s = 1e-6;
    else
      r.fail(u, "truth.file.time_unit: unknown unit '" + unit + "' (s, ms, us)");
  }
  if (const auto& o = n["time_offset"]) {
    if (!s.time) r.fail(o, "truth.file.time_offset without a time column (columns.t)");
    s.time_offset_s = r.as<double>(o, "truth.file.time_offset [s]");
    if (!std::isfinite(s.time_offset_s)) r.fail(o, "truth.file.time_offset must be a finite number of s");
    if (const auto u = r.unit_comment(o); !u.empty() && u != "s")
      r.fail(o, "truth.file.time_offset is in s, but the comment says " + u);
  }
  if (const auto& u = n["position_unit"]) {
    const auto unit = r.as<std::string>(u, "truth.file.position_unit");
    if (unit == "m")
      s.position_scale_m = 1.0;
    else if (unit == "cm")
      s.position_scale_m = 1e-2;
    else if (unit == "mm")
      s.position_scale_m = 1e-3;
    else
      r.fail(u, "truth.file.position_unit: unknown unit '" + unit + "' (m, cm, mm)");
  }
  if (const auto& d = n["delimiter"]) s.delimiter = read_delimiter(r, d, "truth.file.delimiter");
  if (n["skip_lines"]) s.skip_lines = r.count(n["skip_lines"], "truth.file.skip_lines");
  if (n["header"]) s.header = r.as<bool>(n["header"], "truth.file.header (true or false)");
  if (!s.header)
    for (const auto* col : {&s.stride, &s.position[0], &s.position[1], &s.position[2]})
      if (!col->name.empty()) r.fail(c, "truth.file: a column named '" + col->name + "' needs header: true");
  if (n["frame"]) s.frame = r.as<std::string>(n["frame"], "truth.file.frame");
  if (n["left_handed"]) s.left_handed = r.as<bool>(n["left_handed"], "truth.file.left_handed (true or false)");
  if (n["z_up"]) s.z_up = r.as<bool>(n["z_up"], "truth.file.z_up (true or false)");
  if (!s.z_up) r.fail(n["z_up"], "truth.file.z_up: false is not supported: give the truth in a z-up frame");
  return s;
}

/// `truth:` of the dataset (`file_level` false) or of one file, over `base`.
DeclaredTruth read_truth(const YamlReader& r, const YAML::Node& n, DeclaredTruth t, bool file_level) {
  if (file_level)
    r.keys(n, "a file's truth", {"closed_loop", "length_m", "source"});
  else
    r.keys(n, "truth", {"kind", "source", "align_stride", "closed_loop", "length_m", "file"});
  t.from = where(r, n);
  if (n["source"]) t.source = r.as<std::string>(n["source"], "truth.source");
  if (n["closed_loop"]) t.closed_loop = r.as<bool>(n["closed_loop"], "truth.closed_loop (true or false)");
  if (const auto& l = n["length_m"]) {
    t.length_m = r.positive(l, "truth.length_m [m]");
    if (const auto u = r.unit_comment(l); !u.empty() && u != "m")
      r.fail(l, "truth.length_m is in m, but the comment says " + u);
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
  if (const auto& f = n["file"]) {
    if (t.kind != "trajectory" && t.kind != "footsteps")
      r.fail(f, "truth.file needs kind: trajectory or kind: footsteps");
    t.file = read_truth_file_spec(r, f, t.kind == "footsteps");
  }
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

/// The first pattern of `files:` matching `path`'s file name, or nullptr.
const CatalogFile* pattern_for(const DatasetEntry& e, const std::string& path) {
  const auto name = fs::path(path).filename().string();
  for (const auto& p : e.files)
    if (fnmatch(fs::path(p.pattern).filename().c_str(), name.c_str(), 0) == 0) return &p;
  return nullptr;
}

/// `checksums:`: each file once, relative to the folder, with its size and a 64-digit SHA-256.
std::vector<FileChecksum> read_checksums(const YamlReader& r, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() == 0)
    r.fail(
        n,
        "checksums must be a non-empty list of {file, bytes, sha256} (pdrbench datasets --checksums NAME writes it)");
  std::vector<FileChecksum> out;
  std::map<std::string, std::size_t> first_line;
  for (const auto& c : n) {
    r.keys(c, "a checksum entry", {"file", "bytes", "sha256"});
    for (const char* k : {"file", "bytes", "sha256"})
      if (!c[k]) r.fail(c, std::string("a checksum entry needs ") + k + " (it has file, bytes, sha256)");
    FileChecksum f;
    f.line = YamlReader::line_of(c);
    f.file = r.as<std::string>(c["file"], "checksums.file");
    const fs::path p(f.file);
    if (f.file.empty() || p.is_absolute() || has_glob(f.file) ||
        std::any_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; }))
      r.fail(c["file"],
             "checksums.file '" + f.file + "' must be a path relative to the dataset's folder (no glob, no ..)");
    f.file = p.lexically_normal().string();
    f.bytes = r.count(c["bytes"], "checksums.bytes (the file's size in bytes)");
    f.sha256 = r.as<std::string>(c["sha256"], "checksums.sha256");
    if (!datasets::is_sha256_hex(f.sha256))
      r.fail(c["sha256"], "checksums.sha256 of " + f.file + " must be 64 hex digits, got " +
                              std::to_string(f.sha256.size()) + " characters");
    std::transform(f.sha256.begin(), f.sha256.end(), f.sha256.begin(),
                   [](char ch) { return static_cast<char>(std::tolower(static_cast<unsigned char>(ch))); });
    if (const auto [it, fresh] = first_line.emplace(f.file, f.line); !fresh)
      r.fail(c, "checksums list " + f.file + " twice (first at line " + std::to_string(it->second) + ")");
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace

DatasetEntry read_description_node(const YamlReader& r, const YAML::Node& root, const std::string& base_dir,
                                   std::initializer_list<const char*> extra) {
  std::vector<const char*> allowed{"name",   "title", "origin", "url",   "licence", "citation",  "folder",   "files",
                                   "format", "imus",  "rate",   "floor", "truth",   "published", "checksums"};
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
  e.url = text_of(r, root, "url", false);
  if (!e.url.empty() && e.url.rfind("https://", 0) != 0 && e.url.rfind("http://", 0) != 0)
    r.fail(root["url"], "url must be an address a user can fetch (https://...), got '" + e.url + "'");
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
      if (std::find(e.imus.begin(), e.imus.end(), v) != e.imus.end())
        r.fail(i, "imus: IMU " + i.Scalar() + " listed twice");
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
        for (const auto& kv : pf)
          f.per_file[r.as<std::string>(kv.first, "a file name")] = r.as<double>(kv.second, "value");
      }
      if (f.value.has_value() == !f.per_file.empty()) r.fail(p, "a published figure has either value or per_file");
      e.published.push_back(std::move(f));
    }
  }
  if (const auto& c = root["checksums"]) e.checksums = read_checksums(r, c);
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
      throw datasets::InputError(dirs[i], 0,
                                 std::string(fs::exists(dirs[i], ec) ? "is not a folder" : "does not exist") +
                                     (cli ? " (from --catalog)" : " (from PDR_CATALOG)"));
    }
    std::vector<fs::path> files;
    for (const auto& f : fs::directory_iterator(dirs[i], ec))
      if (f.is_regular_file() && (f.path().extension() == ".yaml" || f.path().extension() == ".yml"))
        files.push_back(f.path());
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
      throw std::invalid_argument("data root " + dir + " (" + how +
                                  ") is not a folder: it holds one folder per dataset");
    return dir;
  };
  if (cli) return given(*cli, "--data-root");
  if (const char* env = std::getenv("PDR_DATA_ROOT"); env && *env) return given(env, "PDR_DATA_ROOT");
  return "../shared/datasets";
}

std::string dataset_dir(const DatasetEntry& e, const std::string& root) {
  return e.folder.empty() ? e.base_dir : (fs::path(root) / e.folder).string();
}

FoundFiles find_dataset_files(const DatasetEntry& e, const std::string& root) {
  FoundFiles out;
  out.dir = dataset_dir(e, root);
  std::set<std::string> seen;
  for (const auto& p : e.files) {
    const auto at = [&](std::string text) { out.problems.push_back({p.line, std::move(text)}); };
    const fs::path full = resolve(out.dir, p.pattern);
    const auto truth = p.truth ? *p.truth : e.truth;
    std::error_code ec;
    const auto dir = full.parent_path();
    const auto glob = full.filename().string();
    if (!has_glob(dir.string()) && !has_glob(glob)) {  // a path
      if (fs::is_directory(full, ec))
        at(full.string() + " is a folder, not a file");
      else if (!fs::exists(full, ec))
        at("file " + full.string() + " does not exist");
      else if (seen.insert(full.string()).second)
        out.files.push_back({full.string(), truth});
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

const char* to_string(FileState s) {
  switch (s) {
    case FileState::ok:
      return "ok";
    case FileState::missing:
      return "missing";
    case FileState::truncated:
      return "truncated";
    case FileState::changed:
      return "changed";
    case FileState::unreadable:
      return "unreadable";
    case FileState::not_a_file:
      return "not a file";
    case FileState::not_listed:
      return "not listed";
  }
  return "?";
}

bool DatasetCheck::ok() const {
  return has_checksums && std::all_of(files.begin(), files.end(), [](const FileCheck& f) {
           return f.state == FileState::ok || f.state == FileState::not_listed;
         });
}

namespace {

/// `path` relative to `dir` (both as find_dataset_files builds them).
std::string relative_to(const std::string& path, const std::string& dir) {
  return fs::path(path).lexically_normal().lexically_relative(fs::path(dir).lexically_normal()).string();
}

FileCheck check_file(const std::string& dir, const FileChecksum& c, std::uintmax_t& hashed) {
  FileCheck out{c.file, FileState::ok, {}, c.line};
  const auto path = (fs::path(dir) / c.file).string();
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec && st.type() != fs::file_type::not_found) {  // e.g. a folder on the way without permission
    out.state = FileState::unreadable;
    out.detail = ec.message();
    return out;
  }
  if (!fs::exists(st)) {
    out.state = FileState::missing;
    out.detail = "listed with " + std::to_string(c.bytes) + " bytes";
    return out;
  }
  if (!fs::is_regular_file(st)) {
    out.state = FileState::not_a_file;
    out.detail = std::string(fs::is_directory(st) ? "a folder" : "not a regular file") + " is where the file is listed";
    return out;
  }
  const auto size = fs::file_size(path, ec);
  if (!ec && size < c.bytes) {  // no need to read it: it cannot be the listed file
    out.state = FileState::truncated;
    out.detail = std::to_string(size) + " of " + std::to_string(c.bytes) + " bytes";
    return out;
  }
  if (!ec && size > c.bytes) {
    out.state = FileState::changed;
    out.detail = std::to_string(size) + " bytes, listed " + std::to_string(c.bytes);
    return out;
  }
  try {
    const auto d = datasets::sha256_file(path);
    hashed += d.bytes;
    if (d.bytes != c.bytes) {  // it changed while read
      out.state = d.bytes < c.bytes ? FileState::truncated : FileState::changed;
      out.detail = std::to_string(d.bytes) + " bytes read, listed " + std::to_string(c.bytes);
    } else if (d.sha256 != c.sha256) {
      out.state = FileState::changed;
      out.detail = "same size, sha256 " + d.sha256 + ", listed " + c.sha256;
    } else {
      out.detail = std::to_string(d.bytes) + " bytes";
    }
  } catch (const datasets::InputError& x) {
    out.state = FileState::unreadable;
    out.detail = x.problem();
  }
  return out;
}

}  // namespace

DatasetCheck verify_dataset_files(const DatasetEntry& e, const std::string& root) {
  DatasetCheck out;
  out.dir = dataset_dir(e, root);
  out.has_checksums = !e.checksums.empty();
  std::set<std::string> listed;
  for (const auto& c : e.checksums) {
    listed.insert(c.file);
    out.files.push_back(check_file(out.dir, c, out.bytes_hashed));
  }
  const auto found = find_dataset_files(e, root);
  for (const auto& f : found.files) {
    const auto rel = relative_to(f.path, out.dir);
    if (listed.count(rel)) continue;
    const auto* p = pattern_for(e, rel);
    out.files.push_back({rel, FileState::not_listed, "found by files:, not in checksums", p ? p->line : 0});
  }
  return out;
}

std::vector<FileChecksum> compute_checksums(const DatasetEntry& e, const std::string& root,
                                            const std::vector<std::string>& extra) {
  DatasetEntry patterns = e;  // the extra globs go through the same search as `files:`
  for (const auto& x : extra) patterns.files.push_back({x, 0, std::nullopt});
  const auto found = find_dataset_files(patterns, root);
  for (const auto& p : found.problems)
    throw datasets::InputError(p.line ? e.file : std::string("--with"), p.line, p.text);
  std::set<std::string> names;
  for (const auto& f : found.files) names.insert(relative_to(f.path, found.dir));
  for (const auto& c : e.checksums) names.insert(c.file);
  std::vector<FileChecksum> out;
  for (const auto& n : names) {
    const auto d = datasets::sha256_file((fs::path(found.dir) / n).string());
    out.push_back({n, d.bytes, d.sha256, 0});
  }
  return out;
}

std::string checksums_yaml(const std::vector<FileChecksum>& sums, const std::string& comment) {
  std::string out = "checksums:" + (comment.empty() ? "" : "  # " + comment) + "\n";
  for (const auto& s : sums) {
    // A name with a character YAML's flow style reads as syntax is quoted.
    const bool plain = s.file.find_first_of(":#{}[],'\"") == std::string::npos;
    out += "  - {file: " + (plain ? s.file : "\"" + s.file + "\"") + ", bytes: " + std::to_string(s.bytes) +
           ", sha256: " + s.sha256 + "}\n";
  }
  return out;
}

std::optional<DeclaredTruth> truth_for_file(const DatasetEntry& e, const std::string& path) {
  if (const auto* p = pattern_for(e, path)) return p->truth ? *p->truth : e.truth;
  return std::nullopt;
}

const DatasetEntry* catalog_entry_for(const std::string& path, const std::string& format_name) {
  for (const auto& e : dataset_catalog())
    if (e.format == format_name && truth_for_file(e, path)) return &e;
  return nullptr;
}

void apply_declared_truth(datasets::Recording& rec, const DeclaredTruth& truth) {
  if (truth.length_m) rec.true_length_m = *truth.length_m;
  if (truth.file) {  // the description names it: over whatever the format loaded
    rec.truth = datasets::read_truth_file(datasets::truth_file_path(*truth.file, rec.source, rec.imu), *truth.file,
                                          rec.samples.size());
    return;
  }
  if (!std::holds_alternative<std::monostate>(rec.truth)) {
    if (auto* l = std::get_if<datasets::LengthTruth>(&rec.truth); l && rec.true_length_m)
      l->length_m = *rec.true_length_m;
    return;
  }
  if (truth.length_m)
    rec.truth = datasets::LengthTruth{*truth.length_m, truth.closed_loop};
  else if (truth.closed_loop)
    rec.truth = datasets::ClosedLoopTruth{};
}

}  // namespace pdr::experiments
