#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "datasets/loader.hpp"
#include "datasets/signature.hpp"
#include "experiments/algorithm_config.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/format_file.hpp"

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
      const auto loaded = datasets::load_with_format(f, load);
      auto zupt = experiments::make_algorithm_or_throw("9IEZ");
      experiments::apply_format_settings(*zupt, loaded.format);
      const auto& c = loaded.recording.config;
      out.push_back({c ? engine::config_code(*c) : "-", datasets::measure_signature(loaded.recording, *zupt)});
      if (loaded.recording.imu != i) break;  // single-IMU formats
    }
  return out;
}

std::string cell(const datasets::SignatureSummary& s, std::size_t j) {
  if (s.count[j] == 0) return "-";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.4g [%.4g, %.4g]", s.median[j], s.min[j], s.max[j]);
  return buf;
}

nlohmann::json to_json(const datasets::SignatureSummary& s, const std::vector<std::string>& files) {
  nlohmann::json j;
  j["files"] = files;
  const auto& q = datasets::signature_quantities();
  for (std::size_t k = 0; k < q.size(); ++k) {
    auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    j["quantities"][q[k].key] = {{"unit", q[k].unit}, {"median", num(s.median[k])}, {"min", num(s.min[k])},
                                 {"max", num(s.max[k])}, {"recordings", s.count[k]}};
  }
  return j;
}

// Each configuration's medians of the --vs set against the range of FILES (the simulator's
// acceptance: every configuration inside the real walks' range).
nlohmann::json print_by_config(const datasets::SignatureSummary& a, const std::vector<Measured>& vs) {
  std::map<std::string, std::vector<Measured>> groups;
  for (const auto& m : vs) groups[m.config].push_back(m);
  std::map<std::string, datasets::SignatureSummary> by;
  for (const auto& [config, members] : groups) by[config] = datasets::summarize_signatures(values_of(members));
  const auto& q = datasets::signature_quantities();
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

int run_signature(const SignatureOptions& o) {
  const auto set_a = measure_set(o.files, o);
  const auto a = datasets::summarize_signatures(values_of(set_a));
  const bool two = !o.vs.empty();
  std::vector<Measured> set_b;
  datasets::SignatureSummary b;
  if (two) b = datasets::summarize_signatures(values_of(set_b = measure_set(o.vs, o)));
  const auto& q = datasets::signature_quantities();
  std::printf("%-26s %-10s %-32s %s\n", "quantity", "unit", "FILES median [min, max]", two ? "--vs median [min, max]" : "");
  for (std::size_t k = 0; k < q.size(); ++k)
    std::printf("%-26s %-10s %-32s %-32s %s\n", q[k].key.c_str(), q[k].unit.c_str(), cell(a, k).c_str(),
                two ? cell(b, k).c_str() : "", q[k].doc.c_str());
  nlohmann::json by_config;
  if (two && o.by_config) by_config = print_by_config(a, set_b);
  if (!o.json.empty()) {
    nlohmann::json j;
    j["files"] = to_json(a, o.files);
    if (two) j["vs"] = to_json(b, o.vs);
    if (!by_config.is_null()) j["vs_medians_by_config"] = by_config;
    std::ofstream out(o.json);
    out << j.dump(1) << "\n";
    if (!out) throw std::runtime_error("cannot write " + o.json);
  }
  return 0;
}
}  // namespace

void add_signature_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SignatureOptions>();
  auto* sub = app.add_subcommand("signature", "Measure the simulator.md walk quantities on recordings, side by side with another set");
  sub->add_option("FILES", o->files, "Recordings (a CSV in one of the --format layouts)")->required();
  sub->add_option("--vs", o->vs, "Second set of recordings to compare with");
  sub->add_option("--imu", o->imu, "IMU of prototype files (1 or 2; default both)")->check(CLI::Range(1, 2));
  sub->add_option("--format", o->format, "File format of both sets: auto, iez, xio, si, pyshoe-vicon, or a format description (YAML) file");
  sub->add_option("--json", o->json, "Also write the summaries as JSON to this file");
  sub->add_flag("--by-config", o->by_config,
                "Also compare each configuration's medians of the --vs set with the FILES range");
  sub->callback([o, &exit_code] { exit_code = run_signature(*o); });
}

}  // namespace pdr::cli
