#include "experiments/walk.hpp"

#include <catch2/catch.hpp>

#include "experiments/algorithm_config.hpp"

using namespace pdr;

namespace {
/// A foot at rest for n samples at 100 Hz (gravity on z), with an optional jump of the clock.
datasets::Recording at_rest(std::size_t n, std::size_t jump_at = 0, double jump_s = 0.0) {
  datasets::Recording r;
  r.id = r.source = "rest.csv";
  for (std::size_t k = 0; k < n; ++k) {
    engine::ImuSample s;
    s.t_s = 0.01 * static_cast<double>(k) + (jump_at > 0 && k >= jump_at ? jump_s : 0.0);
    s.b_f = engine::Vec3(0.0, 0.0, 9.81);
    r.samples.push_back(s);
  }
  return r;
}

double parameter(const engine::Algorithm& a, const std::string& key) {
  for (const auto& p : a.parameters())
    if (p.key == key) return p.value_si / p.to_si;
  FAIL("no parameter " << key);
  return 0.0;
}
}  // namespace

TEST_CASE("walk configuration: the parameter file, then the format's settings, then --set", "[experiments][walk]") {
  datasets::CsvFormat f;
  f.name = "fast";
  f.algorithm_settings = {{"dt", "0.0025"}, {"time.use_timestamps", "true"}};
  auto a = experiments::make_algorithm_or_throw("9IEZ");
  experiments::configure_walk_algorithm(*a, &f, "", {"dt=0.005"});
  CHECK(parameter(*a, "dt") == 0.005);  // the assignment over the format's default
  CHECK(parameter(*a, "time.use_timestamps") == 1.0);
  const std::string params = std::string(PDR_SOURCE_DIR) + "/configs/algorithms.yaml";
  auto b = experiments::make_algorithm_or_throw("9IEZ");
  experiments::configure_walk_algorithm(*b, &f, params, {});
  CHECK(parameter(*b, "dt") == 0.0025);            // the format's step over the file's 0.01 s
  CHECK(parameter(*b, "ekf.sigma_zupt") == 0.01);  // the file's other values stay
  for (const char* id : {"XIO", "PYSHOE"}) {       // common dt 0.01, PYSHOE's own section dt 0.005
    INFO(id);
    auto c = experiments::make_algorithm_or_throw(id);
    experiments::configure_walk_algorithm(*c, &f, params, {});
    CHECK(parameter(*c, "dt") == 0.0025);
    experiments::configure_walk_algorithm(*c, &f, params, {"dt=0.005"});
    CHECK(parameter(*c, "dt") == 0.005);  // --set names this walk: over the format
  }
  CHECK_THROWS_WITH(experiments::configure_walk_algorithm(*b, nullptr, "", {"dt"}), Catch::Contains("key=value"));
}

TEST_CASE("walk record: the metrics walk prints, format null for arrays", "[experiments][walk]") {
  const auto rec = at_rest(600);
  const auto a = experiments::make_algorithm_or_throw("9IEZ");
  const auto w = experiments::run_walk(*a, rec, "rest.csv", "");
  REQUIRE(w.failure.empty());
  const auto& j = w.record;
  CHECK(j["file"] == "rest.csv");
  CHECK(j["format"].is_null());
  CHECK(j["config"].is_null());
  CHECK(j["samples"] == 600);
  CHECK(j["stationary_samples"] == 600);  // at rest throughout
  CHECK(j["EP"].is_null());               // no walk length: none assumed
  auto known = rec;
  known.true_length_m = 22.1;
  const auto k = experiments::run_walk(*a, known, "rest.csv", "").record;
  CHECK(k["EP"].get<double>() == k["displacement_2d_m"].get<double>() / 22.1);  // eq. (30)
  CHECK(j["time_steps"]["steps"] == 599);
  CHECK(experiments::run_walk(*a, rec, "rest.csv", "si").record["format"] == "si");
}

TEST_CASE("walk: a failed run names the file and the algorithm, time gaps warn", "[experiments][walk]") {
  const auto a = experiments::make_algorithm_or_throw("15IEZ+ZARU");
  const auto failed = experiments::run_walk(*a, at_rest(5), "short.csv", "si");
  CHECK_THAT(failed.failure, Catch::StartsWith("short.csv: 15IEZ+ZARU failed: "));
  CHECK(failed.record.is_null());

  auto timed = experiments::make_algorithm_or_throw("9IEZ");
  experiments::set_field_parameter(*timed, "time.use_timestamps", "true");
  const auto gap = experiments::run_walk(*timed, at_rest(600, 300, 0.2), "gap.csv", "si");
  REQUIRE(gap.warnings.size() == 1);
  CHECK_THAT(gap.warnings[0], Catch::StartsWith("gap.csv: 1 time steps longer than 40 ms (longest 210 ms)"));
  CHECK(experiments::run_walk(*a, at_rest(600, 300, 0.2), "gap.csv", "si").warnings.empty());  // fixed step
}

TEST_CASE("walk: time_steps reports the policy the algorithm applies (XIO keeps every row)", "[experiments][walk]") {
  auto rec = at_rest(600);
  rec.samples[200].t_s = rec.samples[199].t_s;  // a duplicated row (x-io's)
  rec.samples[400].t_s = rec.samples[398].t_s;  // a step backwards
  auto timed = experiments::make_algorithm_or_throw("9IEZ");
  experiments::set_field_parameter(*timed, "time.use_timestamps", "true");
  const auto iez = experiments::run_walk(*timed, rec, "rest.csv", "si");
  REQUIRE(iez.failure.empty());
  CHECK(iez.record["time_steps"]["bad_step_policy"] == "drop");  // time_step.hpp's default
  CHECK(iez.record["time_steps"]["zero_steps"] == 1);
  CHECK(iez.record["time_steps"]["negative_steps"] == 1);
  // XIO has no time.* policy: it integrates every recorded step, zero and negative ones included
  // (docs/methods/xio-gait-tracking.md s3), and says so.
  const auto xio = experiments::run_walk(*experiments::make_algorithm_or_throw("XIO"), rec, "rest.csv", "si");
  REQUIRE(xio.failure.empty());
  CHECK(xio.record["time_steps"]["bad_step_policy"] == "keep");
  CHECK(xio.record["time_steps"]["gap_policy"] == "integrate");
  REQUIRE(xio.warnings.size() == 1);
  CHECK_THAT(xio.warnings[0], Catch::EndsWith("1 time steps backwards; policy keep"));
}

TEST_CASE("walk configuration: a setting an algorithm has no parameter for is named, never dropped",
          "[experiments][walk]") {
  const auto xio = datasets::xio_format();  // dt, time.use_timestamps, alignment.seconds, stance.window_s
  auto paper = experiments::make_algorithm_or_throw("15IEZ+ZARU");
  CHECK(experiments::configure_walk_algorithm(*paper, &xio, "", {}).empty());  // declares all four
  auto x = experiments::make_algorithm_or_throw("XIO");
  const auto notes = experiments::configure_walk_algorithm(*x, &xio, "", {});
  CHECK(notes == experiments::SettingNotes{"format xio: alignment.seconds = 2 not applied: XIO has no such parameter",
                                           "format xio: stance.window_s = 0.1 not applied: XIO has no such parameter"});
  const std::string params = std::string(PDR_SOURCE_DIR) + "/configs/algorithms.yaml";
  const auto from_file = experiments::configure_walk_algorithm(*x, nullptr, params, {});
  REQUIRE_FALSE(from_file.empty());  // the file's common keys XIO lacks, each with its line
  for (const auto& n : from_file)
    CHECK_THAT(n, Catch::Contains("configs/algorithms.yaml:") && Catch::Contains("not applied: XIO"));
  // walk's record and warnings carry them
  const auto w = experiments::run_walk(*x, at_rest(600), "rest.csv", "xio", "", notes);
  CHECK(w.record["settings_not_applied"] == nlohmann::json(notes));
  CHECK(std::count(w.warnings.begin(), w.warnings.end(), notes.front()) == 1);
}

namespace {
/// A stand-in for a user's new algorithm: it declares no step, timestamps or alignment key and
/// reports what the harness handed it in RunInput::facts.
struct FactsReader : engine::Algorithm {
  mutable engine::RecordingFacts seen;
  std::string id() const override { return "FACTS"; }
  std::string description() const override { return "records RunInput::facts"; }
  std::vector<engine::ParameterInfo> parameters() const override { return {}; }
  bool set_parameter(std::string_view, double) override { return false; }
  bool set_text_parameter(std::string_view, std::string_view) override { return false; }
  bool reads_recording_facts() const override { return true; }
  engine::RunResult run(const engine::RunInput& in) const override {
    seen = in.facts;
    engine::RunResult r;
    r.n_pos.assign(in.imu.size(), engine::Vec3::Zero());
    r.diag.stance.assign(in.imu.size(), 1);
    return r;
  }
  std::unique_ptr<engine::Algorithm> clone() const override { return std::make_unique<FactsReader>(*this); }
};
}  // namespace

TEST_CASE("walk: a new algorithm gets the recording's step, timestamps and alignment without declaring them",
          "[experiments][walk]") {
  auto f = datasets::xio_format();
  f.algorithm_settings.pop_back();  // stance.window_s: a detector key, not a fact of the recording
  FactsReader a;
  CHECK(experiments::configure_walk_algorithm(a, &f, "", {}).empty());  // facts reach it: nothing to say
  auto rec = at_rest(600);
  rec.facts = datasets::recording_facts(f);
  REQUIRE(experiments::run_walk(a, rec, "rest.csv", "xio").failure.empty());
  CHECK(a.seen.nominal_dt_s == std::optional<double>(0.0025));
  CHECK(a.seen.use_timestamps == std::optional<bool>(true));
  CHECK(a.seen.alignment_seconds == std::optional<double>(2.0));
}
