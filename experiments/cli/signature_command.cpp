#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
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
};

// The ZUPT solution is 9IEZ with the file format's defaults (an x-io file's 400 Hz timing).
std::vector<std::vector<double>> measure_set(const std::vector<std::string>& files, const SignatureOptions& o) {
  std::vector<std::vector<double>> out;
  for (const auto& f : files)
    for (int i = 1; i <= 2; ++i) {
      if (o.imu != 0 && o.imu != i) continue;
      datasets::LoadOptions load;
      load.imu = i;
      experiments::select_format(o.format, load);
      const auto loaded = datasets::load_with_format(f, load);
      auto zupt = experiments::make_algorithm_or_throw("9IEZ");
      experiments::apply_format_settings(*zupt, loaded.format);
      out.push_back(datasets::measure_signature(loaded.recording, *zupt));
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

int run_signature(const SignatureOptions& o) {
  const auto a = datasets::summarize_signatures(measure_set(o.files, o));
  const bool two = !o.vs.empty();
  datasets::SignatureSummary b;
  if (two) b = datasets::summarize_signatures(measure_set(o.vs, o));
  const auto& q = datasets::signature_quantities();
  std::printf("%-26s %-10s %-32s %s\n", "quantity", "unit", "FILES median [min, max]", two ? "--vs median [min, max]" : "");
  for (std::size_t k = 0; k < q.size(); ++k)
    std::printf("%-26s %-10s %-32s %-32s %s\n", q[k].key.c_str(), q[k].unit.c_str(), cell(a, k).c_str(),
                two ? cell(b, k).c_str() : "", q[k].doc.c_str());
  if (!o.json.empty()) {
    nlohmann::json j;
    j["files"] = to_json(a, o.files);
    if (two) j["vs"] = to_json(b, o.vs);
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
  sub->add_option("--format", o->format, "File format of both sets: auto, iez, xio, si, or a format description (YAML) file");
  sub->add_option("--json", o->json, "Also write the summaries as JSON to this file");
  sub->callback([o, &exit_code] { exit_code = run_signature(*o); });
}

}  // namespace pdr::cli
