#include "experiments/score.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "experiments/pyshoe_truth.hpp"
#include "support/truth_figures.hpp"

using namespace pdr;
using pdr::test::figure;

namespace {
datasets::Recording recording(std::size_t n) {
  datasets::Recording r;
  r.id = r.source = "score.csv";
  for (std::size_t k = 0; k < n; ++k) {
    engine::ImuSample s;
    s.t_s = 0.01 * static_cast<double>(k);
    r.samples.push_back(s);
  }
  return r;
}
}  // namespace

TEST_CASE("score: a length truth gives eqs. (30)-(31), the stance share and the same figures", "[experiments][score]") {
  auto rec = recording(3);
  rec.true_length_m = 10.0;
  rec.truth = datasets::LengthTruth{10.0, true};
  engine::RunResult run;
  run.n_pos = {{0, 0, 0}, {3, 0, 0}, {3, 4, 12}};
  run.diag.stance = {1, 0, 1};
  run.diag.stance_samples = 2;
  const auto s = experiments::score(rec, run);
  REQUIRE(s.walk.EP);
  CHECK(*s.walk.EP == Approx(0.5));  // 5 m from the start of a 10 m course
  CHECK(*s.walk.ED == Approx(0.3));  // (D_T - D_E) / D_T, eq. (31): 7 m walked horizontally of 10
  CHECK(s.stance_fraction == Approx(2.0 / 3.0));
  CHECK(figure(s.truth, "EP") == *s.walk.EP);
  CHECK_FALSE(s.pyshoe);  // no per-sample trajectory
}

TEST_CASE("score: PyShoe's ARMSE is computed once and is the truth figures' own", "[experiments][score]") {
  auto rec = recording(400);  // beyond PyShoe's fallback alignment index of 300 samples
  engine::RunResult run;
  datasets::TrajectoryTruth t;
  for (std::size_t k = 0; k < 400; ++k) {
    const double x = 0.01 * static_cast<double>(k), y = 0.2 * std::sin(0.03 * static_cast<double>(k));
    run.n_pos.emplace_back(x, y, 0.0);
    t.pos_m.emplace_back(x + 0.05 * std::sin(0.1 * static_cast<double>(k)), y + 1.0, 0.0);  // an estimate off the truth
    t.t_s.push_back(rec.samples[k].t_s);
  }
  t.per_imu_sample = true;
  rec.truth = t;
  run.diag.stance.assign(400, 0);
  const auto s = experiments::score(rec, run);
  REQUIRE(s.pyshoe);
  const auto alone = experiments::pyshoe_truth_score(rec, run);
  CHECK(s.pyshoe->armse_2d_m == alone->armse_2d_m);
  CHECK(s.pyshoe->armse_2d_m > 0.0);
  CHECK(figure(s.truth, "armse_2d_m") == s.pyshoe->armse_2d_m);
}
