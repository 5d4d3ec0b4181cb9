#include "experiments/truth_report.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "experiments/score.hpp"
#include "support/truth_figures.hpp"

using namespace pdr;
using engine::Vec3;
using pdr::test::figure;

namespace {
datasets::Recording recording(std::size_t n, double rate_hz) {
  datasets::Recording r;
  r.samples.resize(n);
  for (std::size_t k = 0; k < n; ++k) r.samples[k].t_s = static_cast<double>(k) / rate_hz;
  return r;
}
}  // namespace

TEST_CASE("Trajectory truth: a mirrored (left-handed) truth is compared after negating its y",
          "[experiments][truth_report]") {
  auto rec = recording(50, 100.0);
  engine::RunResult run;
  datasets::TrajectoryTruth t;
  for (std::size_t k = 0; k < 50; ++k) {
    const double x = 0.05 * static_cast<double>(k), y = 0.3 * std::sin(0.2 * static_cast<double>(k));
    run.n_pos.emplace_back(x, y, 0.0);
    // truth = mirror(R_z(0.5) est + offset): PyShoe's VICON frame (pyshoe-vicon README)
    const double c = std::cos(0.5), s = std::sin(0.5);
    t.pos_m.emplace_back(c * x - s * y + 1.0, -(s * x + c * y + 2.0), 0.1);
    t.t_s.push_back(rec.samples[k].t_s);
  }
  t.per_imu_sample = true;
  t.left_handed = true;
  rec.truth = t;
  const auto f = experiments::score(rec, run).truth;
  CHECK(figure(f, "ate_2d_m") == Approx(0.0).margin(1e-12));
  CHECK(figure(f, "ate_3d_m") == Approx(0.0).margin(1e-12));
  std::get<datasets::TrajectoryTruth>(rec.truth).left_handed = false;  // unmirrored: no rotation fits
  CHECK(figure(experiments::score(rec, run).truth, "ate_2d_m") > 0.05);
}

TEST_CASE("The estimate in the truth's frame: the metrics' own alignment, the mirror applied",
          "[experiments][truth_report]") {
  auto rec = recording(400, 100.0);  // beyond PyShoe's fallback index of 300 samples
  engine::RunResult run;
  datasets::TrajectoryTruth t;
  const double c = std::cos(0.5), s = std::sin(0.5);
  for (std::size_t k = 0; k < 400; ++k) {
    const double x = 0.01 * static_cast<double>(k), y = 0.3 * std::sin(0.02 * static_cast<double>(k));
    run.n_pos.emplace_back(x, y, 0.0);
    // truth = mirror(R_z(0.5) est + offset), PyShoe's VICON frame (pyshoe-vicon README)
    t.pos_m.emplace_back(c * x - s * y + 1.0, -(s * x + c * y + 2.0), 0.1);
    t.t_s.push_back(rec.samples[k].t_s);
  }
  t.per_imu_sample = true;
  t.left_handed = true;
  rec.truth = t;
  const auto ate = experiments::estimate_in_truth_frame(rec, run, experiments::TruthAlignment::kAte);
  REQUIRE(ate.size() == 400);
  for (std::size_t k = 0; k < 400; k += 57) CHECK((ate[k] - t.pos_m[k]).norm() == Approx(0.0).margin(1e-12));
  // PyShoe's alignment fixes the heading at the first sample 0.8 m from the start (docs/methods/pyshoe.md s6): an
  // exact rigid image is mapped onto the truth as well
  const auto pyshoe = experiments::estimate_in_truth_frame(rec, run, experiments::TruthAlignment::kPyshoe);
  for (std::size_t k = 0; k < 400; k += 57) CHECK((pyshoe[k] - t.pos_m[k]).norm() == Approx(0.0).margin(1e-12));
  // Through the mirror no rotation takes an attitude into the truth's frame; without it the yaw
  // applied is the 0.5 rad the truth was turned by, for both alignments.
  std::optional<double> yaw = 1.0;
  experiments::estimate_in_truth_frame(rec, run, experiments::TruthAlignment::kAte, &yaw);
  CHECK_FALSE(yaw);
  for (auto& p : t.pos_m) p.y() = -p.y();
  t.left_handed = false;
  rec.truth = t;
  for (auto how : {experiments::TruthAlignment::kAte, experiments::TruthAlignment::kPyshoe}) {
    yaw.reset();
    experiments::estimate_in_truth_frame(rec, run, how, &yaw);
    REQUIRE(yaw);
    CHECK(*yaw == Approx(0.5).margin(1e-12));
  }
  rec.truth = datasets::ClosedLoopTruth{};
  CHECK_THROWS_WITH(experiments::estimate_in_truth_frame(rec, run, experiments::TruthAlignment::kAte),
                    Catch::Contains("no trajectory truth"));
}

TEST_CASE("Truth at its own rate is interpolated to the estimate's times", "[experiments][truth_report]") {
  auto rec = recording(201, 200.0);  // 1 s at 200 Hz
  engine::RunResult run;
  for (const auto& s : rec.samples) run.n_pos.emplace_back(2.0 * s.t_s, 0.0, 0.0);
  datasets::TrajectoryTruth t;  // 100 Hz truth of the same straight line, shifted by 5 m
  for (int k = 0; k <= 100; ++k) {
    t.t_s.push_back(0.01 * k);
    t.pos_m.emplace_back(5.0 + 0.02 * k, 0.0, 0.0);
  }
  rec.truth = t;
  const auto f = experiments::score(rec, run).truth;
  CHECK(figure(f, "ate_3d_m") == Approx(0.0).margin(1e-12));
  CHECK(figure(f, "max_dist_error_m") == Approx(0.0).margin(1e-12));
}

TEST_CASE("Closed loop, length and no truth", "[experiments][truth_report]") {
  auto rec = recording(3, 100.0);
  engine::RunResult run;
  run.n_pos = {{0, 0, 0}, {3, 0, 0}, {3, 4, 12}};
  rec.truth = datasets::ClosedLoopTruth{};
  auto f = experiments::score(rec, run).truth;
  CHECK(figure(f, "final_displacement_2d_m") == Approx(5.0));
  CHECK(figure(f, "final_displacement_3d_m") == Approx(13.0));
  rec.true_length_m = 10.0;
  rec.truth = datasets::LengthTruth{10.0, true};
  f = experiments::score(rec, run).truth;
  CHECK(figure(f, "EP") == Approx(0.5));
  CHECK(figure(f, "abs_ED") == Approx(0.3));  // walked 7 m of 10
  const auto j = experiments::truth_report(rec, experiments::score(rec, run).truth);
  CHECK(j.at("kind") == "length");
  CHECK(j.at("true_length_m") == 10.0);
  rec.truth = std::monostate{};
  CHECK(experiments::score(rec, run).truth.empty());
  CHECK(experiments::truth_report(rec, experiments::score(rec, run).truth).at("kind") == "none");
}
