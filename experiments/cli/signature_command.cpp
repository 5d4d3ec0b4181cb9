#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "datasets/formats/loader.hpp"
#include "experiments/signature.hpp"
#include "experiments/algorithm_config.hpp"
#include "experiments/cli/commands.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "datasets/catalog/format_file.hpp"
#include "reports/atomic_file.hpp"

namespace pdr::cli {

namespace {
struct SignatureOptions {
  std::vector<std::string> files, vs;
  int imu = 0;  // 0: both
  std::string format = "auto", json;
  bool by_config = false;
};

struct Measured {
  std::string config;          ///< C<a><g>, or "-" when the format does not say
  std::vector<double> values;  ///< one per signature quantity
};

std::vector<std::vector<double>> values_of(const std::vector<Measured>& m) {
  std::vector<std::vector<double>> out;
  for (const auto& x : m) out.push_back(x.values);
  return out;
}

// The ZUPT solution is 9IEZ with the file format's defaults (an x-io file's 400 Hz timing).
std::vector<Measured> measure_set(const std::vector<std::string>& files, const SignatureOptions& o) {
  std::vector<Measured> out;
  for (const auto& f : files)
    for (int i = 1; i <= 2; ++i) {
      if (o.imu != 0 && o.imu != i) continue;
      datasets::LoadOptions load;
      load.imu = i;
      experiments::select_format(o.format, load);
      auto loaded = datasets::load_with_format(f, load);
      if (const auto* e = experiments::catalog_entry_for(f, loaded.format.name))  // the walk's length (iez: the course)
        experiments::apply_declared_truth(loaded.recording, *experiments::truth_for_file(*e, f));
      auto zupt = experiments::make_algorithm_or_throw("9IEZ");
      experiments::apply_format_settings(*zupt, loaded.format);
      const auto& c = loaded.recording.config;
      out.push_back({c ? engine::config_code(*c) : "-", experiments::measure_signature(loaded.recording, *zupt)});
      // A file of one IMU (or a description that picks its IMU) has no IMU 2 to ask for.
      if (load.csv_format || loaded.format.imu != i) break;
    }
  return out;
}

std::string cell(const experiments::SignatureSummary& s, std::size_t j) {
  if (s.count[j] == 0) return "-";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.4g [%.4g, %.4g]", s.median[j], s.min[j], s.max[j]);
  return buf;
}

nlohmann::json to_json(const experiments::SignatureSummary& s, const std::vector<std::string>& files) {
  nlohmann::json j;
  j["files"] = files;
  const auto& q = experiments::signature_quantities();
  for (std::size_t k = 0; k < q.size(); ++k) {
    auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    j["quantities"][q[k].key] = {{"unit", q[k].unit},
                                 {"median", num(s.median[k])},
                                 {"min", num(s.min[k])},
                                 {"max", num(s.max[k])},
                                 {"recordings", s.count[k]}};
  }
  return j;
}

// Each configuration's medians of the --vs set against the range of FILES (the simulator's
// acceptance: every configuration inside the real walks' range).
nlohmann::json print_by_config(const experiments::SignatureSummary& a, const std::vector<Measured>& vs) {
  std::map<std::string, std::vector<Measured>> groups;
  for (const auto& m : vs) groups[m.config].push_back(m);
  std::map<std::string, experiments::SignatureSummary> by;
  for (const auto& [config, members] : groups) by[config] = experiments::summarize_signatures(values_of(members));
  const auto& q = experiments::signature_quantities();
  std::printf("\n%-26s %-24s %-24s %s\n", "quantity", "FILES [min, max]", "--vs medians by config", "outside");
  std::size_t outside = 0, compared = 0;
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t k = 0; k < q.size(); ++k) {
    double lo = INFINITY, hi = -INFINITY;
    std::string out;
    for (const auto& [config, s] : by) {
      if (s.count[k] == 0) continue;
      const double m = s.median[k];
      lo = std::min(lo, m), hi = std::max(hi, m);
      j[config][q[k].key] = m;
      if (a.count[k] == 0) continue;
      ++compared;
      if (m < a.min[k] || m > a.max[k]) ++outside, out += (out.empty() ? "" : " ") + config;
    }
    char range[64], medians[64];
    std::snprintf(range, sizeof range, "[%.4g, %.4g]", a.min[k], a.max[k]);
    std::snprintf(medians, sizeof medians, "%.4g .. %.4g", lo, hi);
    std::printf("%-26s %-24s %-24s %s\n", q[k].key.c_str(), range, medians, out.empty() ? "-" : out.c_str());
  }
  std::printf("%zu of %zu configuration medians outside the FILES range (%zu configurations)\n", outside, compared,
              by.size());
  return j;
}

// Neither range clips a walk: accel +-4 g or more and gyro +-500 deg/s or more (docs/methods/simulator.md s1:
// no clipped samples at +-500 deg/s and +-4 g).
bool unclipped(const std::string& config) {
  const auto c = engine::parse_config_code(config);
  return c && c->accel >= 1 && c->gyro >= 1;
}

// Signed ED of the ZUPT path per configuration, both sets, and whether each unclipped
// configuration's --vs median lies inside the unclipped FILES range (docs/results/simulator.md: the simulator's
// path length must not have the opposite sign of the real walks').
nlohmann::json print_signed_ed(const std::vector<Measured>& files, const std::vector<Measured>& vs) {
  const auto& q = experiments::signature_quantities();
  const auto k = static_cast<std::size_t>(
      std::find_if(q.begin(), q.end(), [](const auto& x) { return x.key == "signed_ed"; }) - q.begin());
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> by;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& m : files) {
    by[m.config].first.push_back(m.values[k]);
    if (unclipped(m.config) && !std::isnan(m.values[k])) lo = std::min(lo, m.values[k]), hi = std::max(hi, m.values[k]);
  }
  for (const auto& m : vs) by[m.config].second.push_back(m.values[k]);
  // One quantity's median [min, max] over a set, through the same summary as the tables.
  auto summary = [k](const std::vector<double>& v) {
    std::vector<std::vector<double>> rows(v.size(), std::vector<double>(k + 1, NAN));
    for (std::size_t i = 0; i < v.size(); ++i) rows[i][k] = v[i];
    return experiments::summarize_signatures(rows);
  };
  std::printf("\nsigned ED of the ZUPT path by configuration (unclipped: accel >= +-4 g, gyro >= +-500 deg/s)\n");
  std::printf("%-8s %-10s %-30s %-30s %s\n", "config", "clipping", "FILES median [min, max]", "--vs median [min, max]",
              "--vs median against the unclipped FILES");
  nlohmann::json j = nlohmann::json::object();
  std::size_t inside = 0, judged = 0;
  for (const auto& [config, v] : by) {
    const auto a = summary(v.first), b = summary(v.second);
    std::string verdict = "-";
    if (unclipped(config) && b.count[k] > 0 && lo <= hi) {
      const bool in = b.median[k] >= lo && b.median[k] <= hi;
      verdict = in ? "inside the real range" : "OUTSIDE the real range";
      ++judged, inside += in;
      j[config]["inside_real_range"] = in;
    }
    if (b.count[k] > 0) j[config]["vs_median"] = b.median[k];
    std::printf("%-8s %-10s %-30s %-30s %s\n", config.c_str(), unclipped(config) ? "unclipped" : "clipped",
                cell(a, k).c_str(), cell(b, k).c_str(), verdict.c_str());
  }
  std::printf("real range over the unclipped FILES: [%.4g, %.4g]; %zu of %zu unclipped --vs configurations inside\n",
              lo, hi, inside, judged);
  if (lo <= hi) j["real_range_unclipped"] = {lo, hi};
  return j;
}

int run_signature(const SignatureOptions& o) {
  const auto set_a = measure_set(o.files, o);
  const auto a = experiments::summarize_signatures(values_of(set_a));
  const bool two = !o.vs.empty();
  std::vector<Measured> set_b;
  experiments::SignatureSummary b;
  if (two) b = experiments::summarize_signatures(values_of(set_b = measure_set(o.vs, o)));
  const auto& q = experiments::signature_quantities();
  std::printf("%-26s %-10s %-32s %s\n", "quantity", "unit", "FILES median [min, max]",
              two ? "--vs median [min, max]" : "");
  for (std::size_t k = 0; k < q.size(); ++k)
    std::printf("%-26s %-10s %-32s %-32s %s\n", q[k].key.c_str(), q[k].unit.c_str(), cell(a, k).c_str(),
                two ? cell(b, k).c_str() : "", q[k].doc.c_str());
  nlohmann::json by_config;
  if (two && o.by_config) by_config = print_by_config(a, set_b);
  const nlohmann::json signed_ed = two ? print_signed_ed(set_a, set_b) : nlohmann::json();
  if (!o.json.empty()) {
    nlohmann::json j;
    j["files"] = to_json(a, o.files);
    if (two) j["vs"] = to_json(b, o.vs);
    if (!by_config.is_null()) j["vs_medians_by_config"] = by_config;
    if (!signed_ed.is_null()) j["signed_ed_by_config"] = signed_ed;
    reports::write_file_atomic(o.json, j.dump(1) + "\n");
  }
  return 0;
}
}  // namespace

void add_signature_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SignatureOptions>();
  auto* sub = app.add_subcommand(
      "signature",
      "Measure the real walks' quantities (docs/methods/simulator.md s1) on recordings, side by side with another set");
  sub->add_option("FILES", o->files, "Recordings (a CSV in one of the --format layouts)")->required();
  sub->add_option("--vs", o->vs, "Second set of recordings to compare with");
  sub->add_option("--imu", o->imu, "IMU of prototype files (1 or 2; default both)")->check(CLI::Range(1, 2));
  sub->add_option("--format", o->format,
                  "File format of both sets: auto, iez, xio, si, pyshoe-vicon, or a format description (YAML) file");
  sub->add_option("--json", o->json, "Also write the summaries as JSON to this file");
  sub->add_flag("--by-config", o->by_config,
                "Also compare each configuration's medians of the --vs set with the FILES range");
  sub->callback([o, &exit_code] { exit_code = run_signature(*o); });
}

}  // namespace pdr::cli
